/* The output trajectory q_o(t) as a Fourier series over one period:
 * sine, a list of harmonics, or one period read from a CSV file. */
#ifndef VSX_TRAJ_H
#define VSX_TRAJ_H

#include <stddef.h>

#include "vsx/params.h"

#define VSX_TRAJ_HMAX 512   /* highest harmonic kept from a CSV period */
#define VSX_TRAJ_MIN_SAMPLES 8
#define VSX_TRAJ_MAX_SAMPLES 1000000
#define VSX_TRAJ_MAX_BYTES (64 << 20)
#define VSX_TRAJ_NOISE_FACTOR 10

/* What reading a file kept and dropped (zero for sine and harmonics). */
typedef struct {
	int samples;       /* data lines */
	int repeated_end;  /* 1: the last sample repeated the first, dropped */
	int available;     /* harmonics the samples resolve */
	int kept;          /* harmonics in the series */
	double resolution; /* deg, of the values (src/core/csv.h) */
	double floor;      /* deg, amplitude below which harmonics were dropped */
	double period_s;   /* period the time column spans, NAN without one */
	int fixed;         /* 1: trajectory_harmonics chose the band */
} vsx_traj_info;

typedef struct {
	double c0;                   /* mean, rad */
	int nh;
	double a[VSX_TRAJ_HMAX];     /* cos coefficient of harmonic k+1, rad */
	double b[VSX_TRAJ_HMAX];     /* sin coefficient of harmonic k+1, rad */
	vsx_traj_info info;
} vsx_traj;

/* Builds the series from p (reads p->trajectory_file for "file"). */
int vsx_traj_init(vsx_traj *tr, const vsx_params *p, vsx_err *e);
/* A series built from p on the heap (vsx_traj_init's errors, or VSX_ENOMEM);
 * *out is NULL on error. vsx_traj_free releases it. */
int vsx_traj_alloc(const vsx_params *p, vsx_traj **out, vsx_err *e);
void vsx_traj_free(vsx_traj *tr);
/* 1 when a and b are the same series (c0 and the nh harmonics) */
int vsx_traj_same(const vsx_traj *a, const vsx_traj *b);

/* Reads one period of q_o in degrees (src/core/csv.h has the format):
 * uniform samples; a last sample equal to the first is dropped as the
 * period's end repeated; ends that do not join are refused. The series
 * keeps harmonics 1..highest, or with highest = 0 every harmonic whose
 * amplitude exceeds the noise floor: the larger of the values'
 * resolution (the most rounding can put into one harmonic) and
 * VSX_TRAJ_NOISE_FACTOR times the noise's RMS amplitude per harmonic
 * estimated from the spectrum's upper half. */
int vsx_traj_read_csv(vsx_traj *tr, const char *path, int highest, vsx_err *e);

/* One line on what a file trajectory kept and dropped (brief: a short
 * one, for a status line); "" otherwise. */
void vsx_traj_describe(const vsx_traj *tr, const char *path, double freq_hz, int brief,
		       char *buf, size_t len);

/* Reads p's trajectory file, if it has one: its error, or in note what
 * vsx_traj_describe says ("" for sine and harmonics). */
int vsx_traj_check(const vsx_params *p, int brief, char *note, size_t len, vsx_err *e);

/* Peak |q_o| in rad, sampled finely. */
double vsx_traj_peak(const vsx_traj *tr);

#endif
