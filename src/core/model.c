#include "vsx/model.h"

void vsx_model_from_params(const vsx_params *p, vsx_model *m)
{
	vsx_topology t = p->topology;
	int in = t == VSX_SIPEA || t == VSX_SIOPEA;
	int out = t == VSX_SOPEA || t == VSX_SIOPEA;

	m->G = p->gravity ? p->m_o * p->g * p->l : 0.0;
	if (t == VSX_PEA) {
		m->kind = VSX_MODEL_SINGLE;
		m->I_o = p->input_inertia ? p->I_i + p->I_o : p->I_o;
		m->I_i = 0;
		m->k_s = m->k_pi = 0;
		m->k_po = p->k_p;
		m->d_s = m->d_pi = 0;
		m->d_po = p->d_p;
		return;
	}
	m->kind = p->input_inertia ? VSX_MODEL_TWO_INERTIA : VSX_MODEL_POS_SOURCE;
	m->I_o = p->I_o;
	m->I_i = p->input_inertia ? p->I_i : 0;
	m->k_s = p->k_s;
	m->d_s = p->d_s;
	m->k_pi = in ? p->k_pi : 0;
	m->d_pi = in ? p->d_pi : 0;
	m->k_po = out ? p->k_po : 0;
	m->d_po = out ? p->d_po : 0;
}
