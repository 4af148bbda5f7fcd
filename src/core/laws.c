#include <math.h>

#include "vsx/laws.h"

static double positive(double k)
{
	return (isfinite(k) && k > 0) ? k : NAN;
}

void vsx_laws_at(const vsx_model *m, double f_hz, vsx_laws *out)
{
	double w2 = pow(2 * M_PI * f_hz, 2);
	out->k_s_antiresonance = out->k_s_natural = out->k_p_natural = NAN;
	switch (m->kind) {
	case VSX_MODEL_SINGLE:
		/* (I_i + I_o) w^2 = k_p + G */
		out->k_p_natural = positive(m->I_o * w2 - m->G);
		break;
	case VSX_MODEL_POS_SOURCE:
		out->k_s_natural = positive(m->I_o * w2 - m->G - m->k_po);
		break;
	case VSX_MODEL_TWO_INERTIA: {
		/* antiresonance: I_o w^2 = k_s + k_po + G */
		out->k_s_antiresonance = positive(m->I_o * w2 - m->G - m->k_po);
		/* det(K_lin - w^2 M) = (k_s + A)(k_s + B) - k_s^2 = k_s (A + B) + A B */
		double A = m->k_po + m->G - m->I_o * w2;
		double B = m->k_pi - m->I_i * w2;
		out->k_s_natural = positive(-A * B / (A + B));
		break;
	}
	}
}
