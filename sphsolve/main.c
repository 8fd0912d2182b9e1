/* sphsolve: placeholder until the solver lands; it already checks that a
 * case directory holds a readable INDAT and IPART. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fileio.h"
#include "io_indat.h"
#include "io_part.h"
#include "sph_version.h"

int main(int argc, char **argv)
{
    const char *dir = ".";
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--version")) {
            printf("sphsolve (sphysics-c) %s\n", SPH_VERSION_STRING);
            return 0;
        }
        if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
            printf("usage: sphsolve [DIR]\n");
            return 0;
        }
        dir = argv[i];
    }
    struct sph_err err = {{0}};
    char *path = sph_path_join(dir, "INDAT"), *text = NULL;
    size_t len = 0;
    struct sph_indat d;
    enum sph_status st = sph_read_file(path, &text, &len, &err);
    if (!st)
        st = io_indat_read(text, len, path, &d, &err);
    free(text);
    free(path);
    if (!st) {
        path = sph_path_join(dir, "IPART");
        st = sph_read_file(path, &text, &len, &err);
        struct io_part p;
        if (!st)
            st = io_part_read(text, len, path, d.np, 0x7c, &p, &err);
        if (!st)
            io_part_free(&p);
        free(text);
        free(path);
    }
    if (st) {
        fprintf(stderr, "sphsolve: %s\n", err.msg);
        return st;
    }
    fprintf(stderr, "sphsolve: %d particles read; the time integration is not implemented yet\n",
            d.np);
    return 1;
}
