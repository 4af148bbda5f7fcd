/* The pictures of vsx: Bode, mode shapes, power, power map, laws and
 * the drive, each rendered into a character grid. The explorer's panes and
 * `vsx plot` are these; nothing here knows of terminals. */
#ifndef VSX_VIEWS_H
#define VSX_VIEWS_H

#include "vsx/canvas.h"
#include "vsx/map.h"
#include "vsx/metric.h"
#include "vsx/optim.h"
#include "vsx/plot.h"
#include "vsx/report.h"

typedef struct {
	const vsx_params *p;
	const vsx_report *r;              /* vsx_report_compute(p) */
	int braille, color;
	const vsx_param_info *stiffness;  /* varied by the power and laws views */
	double phase;                     /* animation phase of the modes view, rad */
	int paused;                       /* modes view: 1 paused, 0 running, -1 still picture */
	vsx_metric metric;                /* drawn by the power and map views */
	/* (Added.) A pinned state to compare with: its curves drawn as
	 * ghosts (vsx_view_ghost) beside the live ones; NULL: none. */
	const vsx_params *pin_p;
	const vsx_report *pin_r;          /* vsx_report_compute(pin_p) */
	/* (Added.) A cursor on the x axis, drawn as a line at x = cursor */
	int cursor_on;
	double cursor;
	/* (Added.) The power view's trajectory work, kept from one call to
	 * the next (vsx_view_prepared_alloc); NULL: done again each call. */
	struct vsx_view_prepared *prepared;
} vsx_view;

/* What vsx_power_prepare made of the trajectory at each frequency of the
 * power view's sweep: most of the view's cost, and the same for every
 * stiffness and the current frequency, so a caller that draws the view
 * again and again (the explorer, at each key) keeps it. It holds one
 * trajectory's (the last one drawn), and is left out where that would
 * take more than some 12 MB. */
typedef struct vsx_view_prepared vsx_view_prepared;
vsx_view_prepared *vsx_view_prepared_alloc(void); /* NULL: out of memory */
void vsx_view_prepared_free(vsx_view_prepared *k);

/* Whether the power and map views can draw metric k: one that depends
 * on the springs (vsx_metric_table[k].stiff). */
int vsx_view_metric_ok(vsx_metric k);
/* The direct drive's name in a view of metric k: P_dd for P_avg (the
 * paper's), else dd. */
const char *vsx_view_dd_name(vsx_metric k);

/* The stiffness a view varies by default: k_p for the pea, else k_s. */
const vsx_param_info *vsx_view_default_stiffness(const vsx_params *p);

void vsx_view_bode(const vsx_view *v, vsx_grid *g);
void vsx_view_modes(const vsx_view *v, vsx_grid *g);
void vsx_view_power(const vsx_view *v, vsx_grid *g);
/* The laws view: f_n1, f_n2, f_a over the stiffness, the laws where
 * they meet f, and the optimal stiffness at the frequencies of over
 * (opt[over->n], vsx_view_laws_optimum; NULL: note, if not NULL, in its
 * legend entry instead). */
void vsx_view_laws(const vsx_view *v, const vsx_axis *over, const vsx_optim_result *opt,
		   const char *note, vsx_grid *g);
/* The laws view's optimal curve: the stiffness over its slider's range
 * (ax), one optimum of it per frequency of over (VSX_VIEW_LAWS_NOPT
 * values over the freq_hz slider's range), the other keys held. */
#define VSX_VIEW_LAWS_NOPT 35
void vsx_view_laws_optimum_of(const vsx_param_info *stiffness, vsx_optim_axis *ax,
			      vsx_axis *over);
int vsx_view_laws_optimum(const vsx_params *p, const vsx_optim_axis *ax, const vsx_axis *over,
			  vsx_metric k, const atomic_int *cancel, vsx_optim_result *out,
			  vsx_err *e);
/* The motor's torque over its speed through one period, with the
 * springs and for the direct drive through the same drive, against
 * the limits that are set (drive.h). */
void vsx_view_drive(const vsx_view *v, vsx_grid *g);
/* The motion over one period (vsx/motion.h, vsx/drive.h): q_o and
 * q_i, tau_i, the power P(t) with its negative part shaded, the motor's
 * current and voltage, the direct drive's torque, power, current and
 * voltage beside them; as many of these stacked plots as the height
 * holds (power first, then torque, angles, current, voltage). */
void vsx_view_time(const vsx_view *v, vsx_grid *g);
/* harmonic amplitudes of q_o (one panel) and of tau_o and tau_i (one
 * below) as stems over frequency: those of vsx_power_spectrum with
 * VSX_SPECTRUM_NH harmonics */
#define VSX_SPECTRUM_NH 24
void vsx_view_spectrum(const vsx_view *v, vsx_grid *g);

/* The power map for the topology (Figs. 6-8): frequency x k_s (k_p)
 * for the sea (pea), k_s x k_po for the sopea, k_s x k_pi for the
 * sipea and the siopea (a slice at the current k_po). Fills the axes
 * for a grid of cols x rows cells and the parameters to compute it for
 * (the shown point does not change the map). */
void vsx_view_map_grid(const vsx_view *v, int cols, int rows, vsx_axis ax[2], vsx_params *base);
/* The optimum of the map's plane: the map's metric over its two axes'
 * ranges, base's other values held; on a plane with a frequency axis
 * (the SEA's, the PEA's) over the stiffness only, at p's frequency, the
 * motion's (what the explorer's O sets). The result is over the plane's
 * two axes either way (cancel: vsx_optim_cancel_on). */
int vsx_view_map_optimum(const vsx_params *p, const vsx_params *base, const vsx_axis ax[2],
			 vsx_metric k, const atomic_int *cancel, vsx_optim_result *r, vsx_err *e);
/* The same in two steps, for a caller that runs the optimiser itself:
 * the parameters q and axes oa it takes (returns their number), then
 * its result r over them as one over the plane's axes */
int vsx_view_map_optimum_request(const vsx_params *p, const vsx_params *base,
				 const vsx_axis ax[2], vsx_params *q, vsx_optim_axis oa[2]);
void vsx_view_map_optimum_place(const vsx_params *q, const vsx_axis ax[2],
				const vsx_optim_result *r, vsx_optim_result *out);
/* m NULL: the status text is shown instead of the map. opt: the
 * optimum of its plane, marked O (its ties as well, a flat direction as
 * a line); NULL: status, if not NULL, in its legend entry instead. */
void vsx_view_map(const vsx_view *v, const vsx_map *m, const vsx_optim_result *opt,
		  const char *status, vsx_grid *g);

/* A curve of the pinned state: the live curve's colour, dotted
 * (VSX_LINE_DOTTED; the direct drive is dashed), labelled "pin LABEL", so that
 * it has a glyph and a legend entry of its own also in monochrome and
 * ASCII. */
void vsx_view_ghost(vsx_plot *pl, int n, const double *x, const double *y, int color,
		    const char *label);
/* The cursor's line, when v has one on */
void vsx_view_cursor(const vsx_view *v, vsx_plot *pl);

#endif
