#include "sph_array.h"

#include <stdlib.h>
#include <string.h>

void *sph_array_push(void *v_addr, size_t *n, size_t *cap, size_t elem_size)
{
    char *v;
    memcpy(&v, v_addr, sizeof v);
    if (*n == *cap) {
        size_t ncap = *cap ? 2 * *cap : 8;
        char *p = realloc(v, ncap * elem_size);
        if (!p)
            return NULL;
        v = p;
        *cap = ncap;
        memcpy(v_addr, &v, sizeof v);
    }
    char *e = v + (*n)++ * elem_size;
    memset(e, 0, elem_size);
    return e;
}

int sph_array_resize(void *v_addr, size_t cap, size_t elem_size)
{
    char *v;
    memcpy(&v, v_addr, sizeof v);
    char *p = realloc(v, (cap ? cap : 1) * elem_size);
    if (!p)
        return -1;
    memcpy(v_addr, &p, sizeof p);
    return 0;
}
