/* The linear, undamped-or-damped mechanical model a parameter set
 * stands for, after topology and the gravity/input-inertia switches. */
#ifndef VSX_MODEL_H
#define VSX_MODEL_H

#include "vsx/params.h"

typedef enum {
	VSX_MODEL_TWO_INERTIA, /* series topology with input inertia: 4th order */
	VSX_MODEL_POS_SOURCE,  /* series topology, ideal position source at the input */
	VSX_MODEL_SINGLE       /* pea: one inertia, one spring */
} vsx_model_kind;

typedef struct {
	vsx_model_kind kind;
	double I_o, I_i;        /* pea: I_o holds the single inertia, I_i = 0 */
	double k_s, k_pi, k_po; /* unused springs are 0; pea: k_po holds k_p */
	double d_s, d_pi, d_po; /* pea: d_po holds d_p */
	double G;               /* m_o g l, 0 with gravity off */
} vsx_model;

void vsx_model_from_params(const vsx_params *p, vsx_model *m);

#endif
