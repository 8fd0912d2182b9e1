#include "case.h"

#include <stdlib.h>
#include <string.h>

void case_init(struct sph_case *c)
{
    memset(c, 0, sizeof *c);
    strcpy(c->source, "case");
}

void case_free(struct sph_case *c)
{
    for (size_t i = 0; i < c->wavemakers.n; i++)
        free(c->wavemakers.v[i].freq);
    free(c->walls.v);
    free(c->obstacles.v);
    free(c->wavemakers.v);
    free(c->gates.v);
    free(c->bodies.v);
    free(c->fills.v);
    free(c->set_particles.v);
    memset(c, 0, sizeof *c);
}

void *case_array_push(void *v_addr, size_t *n, size_t *cap, size_t elem_size)
{
    char *v;
    memcpy(&v, v_addr, sizeof v);
    if (*n == *cap) {
        size_t ncap = *cap ? 2 * *cap : 4;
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

int case_effective_filter(const struct sph_case *c)
{
    return c->riemann > 0 ? 0 : c->density_filter;
}
