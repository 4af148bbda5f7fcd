/* Large arrays written once from start to end (map results, output
 * buffers): on transparent huge pages where the system has them, since
 * first-touch faults on 4 kB pages cost about as much as filling them. */
#ifndef VSX_MEM_H
#define VSX_MEM_H

#include <stddef.h>

void *vsx_mem_alloc_large(size_t bytes);
void vsx_mem_free_large(void *p);

#endif
