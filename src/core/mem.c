#include <stdlib.h>
#include <sys/mman.h>

#include "vsx/mem.h"

void *vsx_mem_alloc_large(size_t bytes)
{
#ifdef MADV_HUGEPAGE
	const size_t huge = (size_t)2 << 20;
	if (bytes >= huge) {
		size_t len = (bytes + huge - 1) / huge * huge;
		void *p;
		if (posix_memalign(&p, huge, len))
			return NULL;
		madvise(p, len, MADV_HUGEPAGE); /* a hint: failure is harmless */
		return p;
	}
#endif
	return malloc(bytes);
}

void vsx_mem_free_large(void *p)
{
	free(p);
}
