/* The files sphgen writes, assembled in memory and committed together:
 * obstacle, wavemaker, gate, Tsunami_Landslide.txt, Floating_Bodies.txt,
 * INDAT, NORMALS.init (repulsive boundaries), IPART, matlabin, RESTART
 * (new run with checkpoints) and sph_options.h. */
#ifndef SPH_GEN_OUTPUT_H
#define SPH_GEN_OUTPUT_H

#include "fileio.h"
#include "gen.h"
#include "io_indat.h"

void gen_indat(const struct gen *g, struct sph_indat *d);
enum sph_status gen_outputs(const struct gen *g, struct outset *set, struct sph_err *err);

#endif
