#include "vsx/views.h"

const vsx_param_info *vsx_view_default_stiffness(const vsx_params *p)
{
	return vsx_param_find(p->topology == VSX_PEA ? "k_p" : "k_s");
}
