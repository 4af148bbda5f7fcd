/* The topology as a chain: ground, k_pi, I_i, k_s, I_o, k_po, ground
 * (Fig. 1 of the paper); the pea is one inertia on k_p. */
#include <string.h>

#include "tui.h"

static void put(char *line, char *label, int *col, const char *piece, const char *name)
{
	size_t n = strlen(piece);
	if (name) {
		size_t ln = strlen(name);
		int at = *col + (int)(n - ln) / 2;
		memcpy(label + (at < 0 ? 0 : at), name, ln);
	}
	memcpy(line + *col, piece, n);
	*col += (int)n;
}

int diagram_draw(vsx_grid *g, int col, int row, vsx_topology t, int utf8)
{
	char line[64], label[64], below[64];
	const char *spring = "-/\\/\\-";
	int c = 0;
	memset(line, ' ', sizeof line);
	memset(label, ' ', sizeof label);
	memset(below, ' ', sizeof below);
	(void)utf8;
	if (t == VSX_PEA) {
		put(line, label, &c, "|", NULL);
		put(line, label, &c, spring, "k_p");
		put(line, label, &c, "[I_i+I_o]", NULL);
		memcpy(below + 1, "tau_i, q_o", 10);
	} else {
		int in = t == VSX_SIPEA || t == VSX_SIOPEA, out = t == VSX_SOPEA || t == VSX_SIOPEA;
		if (in) {
			put(line, label, &c, "|", NULL);
			put(line, label, &c, spring, "k_pi");
		} else {
			put(line, label, &c, " ", NULL);
		}
		int ci = c;
		put(line, label, &c, "[I_i]", NULL);
		put(line, label, &c, spring, "k_s");
		int co = c;
		put(line, label, &c, "[I_o]", NULL);
		if (out) {
			put(line, label, &c, spring, "k_po");
			put(line, label, &c, "|", NULL);
		}
		memcpy(below + ci, "tau_i", 5);
		memcpy(below + co + 1, "q_o", 3);
	}
	line[c] = label[c] = '\0';
	below[c + 4 < (int)sizeof below ? c + 4 : (int)sizeof below - 1] = '\0';
	for (char *s = below + strlen(below); s > below && s[-1] == ' ';)
		*--s = '\0';
	vsx_grid_text(g, col, row, label, VSX_COL_DEFAULT, VSX_ATTR_DIM);
	vsx_grid_text(g, col, row + 1, line, VSX_COL_CYAN, 0);
	vsx_grid_text(g, col, row + 2, below, VSX_COL_DEFAULT, VSX_ATTR_DIM);
	return 3;
}
