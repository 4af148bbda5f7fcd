#include <float.h>
#include <math.h>
#include <string.h>

#include "vsx/modes.h"
#include "vsx/tf.h"

static const double TAU = 2 * M_PI;

static double complex horner(int deg, const double complex *c, double complex z)
{
	double complex v = c[deg];
	for (int k = deg - 1; k >= 0; k--)
		v = v * z + c[k];
	return v;
}

/* Aberth-Ehrlich iteration; polynomials here have degree <= 4 and
 * roots in the closed left half plane. */
int vsx_poly_roots(int deg, const double *c, double complex *roots)
{
	int zeros = 0;
	while (zeros < deg && c[zeros] == 0)
		roots[zeros++] = 0;
	int n = deg - zeros;
	if (n <= 0)
		return deg;
	const double *a = c + zeros;
	double complex p[5], dp[4];
	for (int k = 0; k <= n; k++)
		p[k] = a[k] / a[n];
	for (int k = 1; k <= n; k++)
		dp[k - 1] = (double)k * p[k];
	if (n == 1) {
		roots[zeros] = -p[0];
		return deg;
	}
	if (n == 2) {
		double B = creal(p[1]), C = creal(p[0]);
		double disc = B * B - 4 * C;
		double complex *r = roots + zeros;
		if (disc >= 0) {
			double q = -0.5 * (B + copysign(sqrt(disc), B));
			r[0] = q;
			r[1] = (q != 0) ? C / q : 0;
		} else {
			double im = 0.5 * sqrt(-disc);
			r[0] = -0.5 * B + I * im;
			r[1] = -0.5 * B - I * im;
		}
		return deg;
	}
	double complex *z = roots + zeros;
	double r = pow(fabs(creal(p[0])), 1.0 / n);
	if (r == 0)
		r = 1;
	for (int i = 0; i < n; i++)
		z[i] = r * cexp(I * (TAU * i / n + 0.4));
	for (int it = 0; it < 500; it++) {
		double worst = 0;
		for (int i = 0; i < n; i++) {
			double complex pv = horner(n, p, z[i]);
			if (pv == 0)
				continue;
			double complex ratio = pv / horner(n - 1, dp, z[i]);
			double complex sum = 0;
			for (int j = 0; j < n; j++)
				if (j != i)
					sum += 1.0 / (z[i] - z[j]);
			double complex w = ratio / (1.0 - ratio * sum);
			z[i] -= w;
			double rel = cabs(w) / (cabs(z[i]) + DBL_MIN);
			if (rel > worst)
				worst = rel;
		}
		if (worst < 4 * DBL_EPSILON)
			break;
	}
	return deg;
}

static void set_poly_roots(vsx_tf *tf)
{
	/* coefficients of the polynomial in f (Hz): s = 2 pi f */
	double cn[3], cd[5], sc = 1;
	for (int k = 0; k <= tf->deg_num; k++, sc *= TAU)
		cn[k] = tf->num[k] * sc;
	sc = 1;
	for (int k = 0; k <= tf->deg_den; k++, sc *= TAU)
		cd[k] = tf->den[k] * sc;
	tf->n_zeros = vsx_poly_roots(tf->deg_num, cn, tf->zeros);
	tf->n_poles = vsx_poly_roots(tf->deg_den, cd, tf->poles);
	tf->gain = cn[tf->deg_num] / cd[tf->deg_den];
	if (tf->deg_den == 2 && tf->den[1] == 0) {
		/* undamped: the same expression as vsx_modes, so that f_n1 from
		 * a report lands exactly on the pole */
		double fn = sqrt(tf->den[0] / tf->den[2]) / TAU;
		tf->poles[0] = I * fn;
		tf->poles[1] = -I * fn;
	}
}

/* undamped: exact imaginary-axis roots from the eigenvalues */
static void set_undamped_roots(vsx_tf *tf, const vsx_model *m)
{
	vsx_eig2 e;
	vsx_modes_eig2(m, &e);
	double f1 = sqrt(e.lam1) / TAU, f2 = sqrt(e.lam2) / TAU;
	tf->n_poles = 4;
	tf->poles[0] = I * f1;
	tf->poles[1] = -I * f1;
	tf->poles[2] = I * f2;
	tf->poles[3] = -I * f2;
	double cd4 = tf->den[4] * pow(TAU, 4);
	if (tf->deg_num == 2) {
		double fa = sqrt(tf->num[0] / tf->num[2]) / TAU;
		tf->n_zeros = 2;
		tf->zeros[0] = I * fa;
		tf->zeros[1] = -I * fa;
		tf->gain = tf->num[2] * TAU * TAU / cd4;
	} else {
		tf->n_zeros = 0;
		tf->gain = tf->num[0] / cd4;
	}
}

int vsx_tf_init(vsx_tf *tf, const vsx_model *m, vsx_tf_which which)
{
	memset(tf, 0, sizeof *tf);
	double k11 = m->k_s + m->k_po + m->G, k22 = m->k_s + m->k_pi;
	double d11 = m->d_s + m->d_po;

	if (m->kind != VSX_MODEL_TWO_INERTIA) {
		if (which == VSX_TF_QI)
			return VSX_EINVAL;
		tf->deg_den = 2;
		tf->den[0] = k11;
		tf->den[1] = d11;
		tf->den[2] = m->I_o;
		if (m->kind == VSX_MODEL_SINGLE) {
			tf->num[0] = 1;
			tf->deg_num = 0;
		} else {
			tf->num[0] = m->k_s;
			tf->num[1] = m->d_s;
			tf->deg_num = m->d_s != 0;
		}
		set_poly_roots(tf);
		return VSX_OK;
	}

	/* det(M s^2 + D s + K_lin), expanded so that no k_s^2, d_s^2 cancel */
	tf->deg_den = 4;
	tf->den[4] = m->I_o * m->I_i;
	tf->den[3] = m->I_o * (m->d_s + m->d_pi) + m->I_i * d11;
	tf->den[2] = m->I_o * k22 + m->I_i * k11 + m->d_s * (m->d_pi + m->d_po) +
		     m->d_po * m->d_pi;
	tf->den[1] = m->d_s * (m->k_pi + m->k_po + m->G) + m->d_po * k22 + m->d_pi * k11;
	tf->den[0] = m->k_s * (m->k_pi + m->k_po + m->G) + m->k_pi * (m->k_po + m->G);
	if (which == VSX_TF_QO) {
		tf->num[0] = m->k_s;
		tf->num[1] = m->d_s;
		tf->deg_num = m->d_s != 0;
	} else {
		tf->num[0] = k11;
		tf->num[1] = d11;
		tf->num[2] = m->I_o;
		tf->deg_num = 2;
	}
	if (tf->den[1] == 0 && tf->den[3] == 0 && tf->num[1] == 0)
		set_undamped_roots(tf, m);
	else
		set_poly_roots(tf);
	return VSX_OK;
}

/* arg(j f - r) in degrees, a root on the imaginary axis taken as the
 * limit of vanishing damping */
static double root_arg(double f, double complex r)
{
	double re = creal(r), im = cimag(r);
	if (re >= -1e-13 * cabs(r)) {
		if (f > im)
			return 90;
		return f < im ? -90 : 0;
	}
	return atan2(f - im, -re) * (180 / M_PI);
}

void vsx_tf_response(const vsx_tf *tf, double f_hz, double *mag_db, double *phase_deg)
{
	double logmag = log10(fabs(tf->gain)), phase = tf->gain < 0 ? 180 : 0;
	int zero = 0, pole = 0;
	for (int k = 0; k < tf->n_zeros; k++) {
		double a = cabs(I * f_hz - tf->zeros[k]);
		if (a == 0)
			zero = 1;
		else
			logmag += log10(a);
		phase += root_arg(f_hz, tf->zeros[k]);
	}
	for (int k = 0; k < tf->n_poles; k++) {
		double a = cabs(I * f_hz - tf->poles[k]);
		if (a == 0)
			pole = 1;
		else
			logmag -= log10(a);
		phase -= root_arg(f_hz, tf->poles[k]);
	}
	if (zero && !pole)
		*mag_db = -INFINITY;
	else if (pole && !zero)
		*mag_db = INFINITY;
	else
		*mag_db = 20 * logmag;
	*phase_deg = phase;
}
