#include <math.h>
#include <string.h>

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

int vsx_laws_candidates(const vsx_model *m, const char *key, double f_hz, double *out, int max)
{
	double w2 = pow(2 * M_PI * f_hz, 2), c[2] = { NAN, NAN };
	int n = 0;
	vsx_laws l;
	vsx_laws_at(m, f_hz, &l);
	if (m->kind == VSX_MODEL_SINGLE) {
		if (!strcmp(key, "k_p"))
			c[n++] = l.k_p_natural;
	} else if (!strcmp(key, "k_s")) {
		c[n++] = l.k_s_antiresonance;
		c[n++] = l.k_s_natural;
	} else if (m->kind == VSX_MODEL_POS_SOURCE) {
		if (!strcmp(key, "k_po"))
			c[n++] = positive(m->I_o * w2 - m->G - m->k_s);
	} else if (!strcmp(key, "k_pi")) {
		/* (k11 - I_o w^2)(k_s + k_pi - I_i w^2) = k_s^2 */
		double k11 = m->k_s + m->k_po + m->G;
		c[n++] = positive(m->k_s * m->k_s / (k11 - m->I_o * w2) - m->k_s + m->I_i * w2);
	} else if (!strcmp(key, "k_po")) {
		double k22 = m->k_s + m->k_pi;
		c[n++] = positive(m->I_o * w2 - m->G - m->k_s);
		c[n++] = positive(m->k_s * m->k_s / (k22 - m->I_i * w2) - m->k_s - m->G + m->I_o * w2);
	}
	if (n > max)
		n = max;
	for (int i = 0; i < n; i++)
		out[i] = c[i];
	return n;
}
