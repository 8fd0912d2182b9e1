/* Moving objects: the boundary particles whose motion is prescribed (the
 * gate, the wavemaker paddles, the sliding wedge) or, later, computed
 * (floating bodies). A run holds a list of them; each kind is a row of
 * SPH_OBJECT_KINDS with its own motion function <name>_move, so the
 * integrators move every object with one call (objects_move) and a new
 * kind adds a row and a file, touching no integrator. Each kind has
 *   <name>_move(run, o)            its motion, after a step
 *   <name>_free(o)                 frees what the object owns
 *   <name>_grid_xmin(o, xmin)      the left edge of the cell grid it needs
 *   <name>_state(o)                the state it carries between steps */
#ifndef SPH_OBJECTS_H
#define SPH_OBJECTS_H

#include "../run.h"

/* X(KIND, name, "words") */
#define SPH_OBJECT_KINDS(X)                                                                       \
    X(GATE, gate, "moving gate") X(PADDLE, paddle, "wavemaker paddle") X(WEDGE, wedge, "sliding wedge")

enum sph_object_kind {
#define SPH_OBJECT_ENUM(KIND, name, words) OBJECT_##KIND,
    SPH_OBJECT_KINDS(SPH_OBJECT_ENUM)
#undef SPH_OBJECT_ENUM
    OBJECT_KINDS
};

/* Appends an object to the run's list (copied); SPH_EFAIL when out of
 * memory. */
enum sph_status objects_add(struct sph_run *run, const struct sph_object *o, struct sph_err *err);
void objects_free(struct sph_run *run);
/* the cell grid's left edge, widened where an object's motion needs */
sph_real objects_grid_xmin(const struct sph_run *run, sph_real xmin);
/* Moves every object after a step, in list order (the order of the
 * legacy's calls: the case's files in the order it reads them). */
void objects_move(struct sph_run *run);
/* what object o carries between steps (for the resume snapshot) */
struct sph_object_state objects_state(struct sph_object *o);
/* "moving gate" */
const char *objects_kind_words(enum sph_object_kind kind);

#endif
