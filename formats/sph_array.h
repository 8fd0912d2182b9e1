/* Growable arrays: push one zeroed element. Used by the readers of files
 * with repeated blocks and by the case model. */
#ifndef SPH_ARRAY_H
#define SPH_ARRAY_H

#include <stddef.h>

/* *v_addr is a T* holding *n elements of elem_size bytes in *cap slots.
 * Returns the new element, or NULL when out of memory (nothing changed). */
void *sph_array_push(void *v_addr, size_t *n, size_t *cap, size_t elem_size);

#define SPH_PUSH(ptr, n, cap) sph_array_push(&(ptr), &(n), &(cap), sizeof *(ptr))

#endif
