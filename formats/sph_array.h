/* Growable arrays: push one zeroed element, or resize. Used by the readers
 * of files with repeated blocks and by the case model. */
#ifndef SPH_ARRAY_H
#define SPH_ARRAY_H

#include <stddef.h>

/* *v_addr is a T* holding *n elements of elem_size bytes in *cap slots.
 * Returns the new element, or NULL when out of memory (nothing changed). */
void *sph_array_push(void *v_addr, size_t *n, size_t *cap, size_t elem_size);

#define SPH_PUSH(ptr, n, cap) sph_array_push(&(ptr), &(n), &(cap), sizeof *(ptr))

/* Resizes *v_addr (a T*) to cap elements of elem_size bytes: 0, or -1
 * when out of memory (*v_addr is then unchanged). */
int sph_array_resize(void *v_addr, size_t cap, size_t elem_size);

#define SPH_RESIZE(ptr, cap) sph_array_resize(&(ptr), (cap), sizeof *(ptr))

#endif
