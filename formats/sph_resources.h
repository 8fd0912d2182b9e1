/* What the machine has, for refusing runs that cannot fit before they
 * start: memory available now (the smaller of the kernel's MemAvailable and
 * the cgroup's limit), free disk space, and sizes in words. */
#ifndef SPH_RESOURCES_H
#define SPH_RESOURCES_H

#include <stddef.h>

/* Bytes of memory a new allocation can get (the budget SPH_MEMORY_LIMIT
 * sets, if smaller); INFINITY when unknown. */
double sph_memory_available(void);
/* Free bytes on the file system of dir, or of its nearest existing parent
 * (an output directory not made yet); INFINITY when unknown. */
double sph_disk_free(const char *dir);
/* "1.23 GB", "512 kB", ... into buf. */
const char *sph_bytes(char *buf, size_t cap, double bytes);

#endif
