#include "objects.h"

#include <stdlib.h>

#include "gate.h"
#include "paddle.h"
#include "wedge.h"

enum sph_status objects_add(struct sph_run *run, const struct sph_object *o, struct sph_err *err)
{
    struct sph_objects *l = &run->objects;
    if (l->n == l->cap) {
        size_t cap = l->cap ? 2 * l->cap : 4;
        struct sph_object *v = realloc(l->v, cap * sizeof *v);
        if (!v)
            return sph_fail(err, SPH_EFAIL, "out of memory for %zu moving objects", cap);
        l->v = v;
        l->cap = cap;
    }
    l->v[l->n++] = *o;
    run->moving_objects = 1;
    return SPH_OK;
}

void objects_free(struct sph_run *run)
{
    for (size_t k = 0; k < run->objects.n; k++) {
        struct sph_object *o = &run->objects.v[k];
        switch (o->kind) {
#define SPH_OBJECT_FREE(KIND, name, words)                                                        \
    case OBJECT_##KIND:                                                                           \
        name##_free(o);                                                                           \
        break;
            SPH_OBJECT_KINDS(SPH_OBJECT_FREE)
#undef SPH_OBJECT_FREE
        }
    }
    free(run->objects.v);
    run->objects = (struct sph_objects){0};
}

void objects_move(struct sph_run *run)
{
    for (size_t k = 0; k < run->objects.n; k++) {
        struct sph_object *o = &run->objects.v[k];
        switch (o->kind) {
#define SPH_OBJECT_MOVE(KIND, name, words)                                                        \
    case OBJECT_##KIND:                                                                           \
        name##_move(run, o);                                                                      \
        break;
            SPH_OBJECT_KINDS(SPH_OBJECT_MOVE)
#undef SPH_OBJECT_MOVE
        }
    }
}

sph_real objects_grid_xmin(const struct sph_run *run, sph_real xmin)
{
    for (size_t k = 0; k < run->objects.n; k++) {
        const struct sph_object *o = &run->objects.v[k];
        switch (o->kind) {
#define SPH_OBJECT_XMIN(KIND, name, words)                                                        \
    case OBJECT_##KIND:                                                                           \
        xmin = name##_grid_xmin(o, xmin);                                                         \
        break;
            SPH_OBJECT_KINDS(SPH_OBJECT_XMIN)
#undef SPH_OBJECT_XMIN
        }
    }
    return xmin;
}

struct sph_object_state objects_state(struct sph_object *o)
{
    switch (o->kind) {
#define SPH_OBJECT_STATE(KIND, name, words)                                                       \
    case OBJECT_##KIND:                                                                           \
        return name##_state(o);
        SPH_OBJECT_KINDS(SPH_OBJECT_STATE)
#undef SPH_OBJECT_STATE
    }
    return (struct sph_object_state){0};
}

const char *objects_kind_words(enum sph_object_kind kind)
{
    switch (kind) {
#define SPH_OBJECT_WORDS(KIND, name, words)                                                       \
    case OBJECT_##KIND:                                                                           \
        return words;
        SPH_OBJECT_KINDS(SPH_OBJECT_WORDS)
#undef SPH_OBJECT_WORDS
    default:
        return "?";
    }
}
