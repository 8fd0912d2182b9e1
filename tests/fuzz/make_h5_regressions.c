/* make_h5_regressions DIR: writes the malformed PART.h5 files that the
 * HDF5 reader once mishandled (tests/fuzz/RESULTS.md), made with the HDF5
 * API at test time so that no binary file is committed. fuzz_replay h5
 * then reads them:
 *   attr_array.h5  a snapshot whose "time" attribute holds 64 values:
 *                  H5Aread wrote them all into one double
 *   dims_huge.h5   a density dataset that declares 2^40 rows and stores
 *                  none: the reader allocated 2^40 rows before reading */
#include <hdf5.h>
#include <stdio.h>
#include <string.h>

static int fail(const char *what)
{
    fprintf(stderr, "make_h5_regressions: cannot %s\n", what);
    return 1;
}

static void attr(hid_t loc, const char *name, hid_t type, int n, const void *v)
{
    hsize_t dims[1] = {(hsize_t)n};
    hid_t sp = n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, dims, NULL);
    hid_t a = H5Acreate2(loc, name, type, sp, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, type, v);
    H5Aclose(a);
    H5Sclose(sp);
}

/* a dataset of rows x ncomp values of type; data NULL: allocated late,
 * so nothing is stored */
static void dataset(hid_t g, const char *name, hsize_t rows, int ncomp, hid_t type,
                    const void *data)
{
    hsize_t dims[2] = {rows, (hsize_t)ncomp};
    hid_t sp = H5Screate_simple(ncomp > 1 ? 2 : 1, dims, NULL);
    hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_alloc_time(dcpl, H5D_ALLOC_TIME_LATE);
    hid_t d = H5Dcreate2(g, name, type, sp, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    if (data)
        H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
    H5Dclose(d);
    H5Pclose(dcpl);
    H5Sclose(sp);
}

/* one snapshot of 3 particles; time_n values in its time attribute,
 * `rows` declared rows of density */
static int file(const char *dir, const char *name, int time_n, hsize_t rows)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    hid_t f = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (f < 0)
        return fail(path);
    const int np = 3, nb = 2, nbf = 1;
    attr(f, "np", H5T_NATIVE_INT, 1, &np);
    attr(f, "nb", H5T_NATIVE_INT, 1, &nb);
    attr(f, "nbf", H5T_NATIVE_INT, 1, &nbf);
    hid_t g = H5Gcreate2(f, "snapshot_0001", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    double times[64] = {0.02};
    const double dt = 1e-4;
    const long long step = 120;
    attr(g, "time", H5T_NATIVE_DOUBLE, time_n, times);
    attr(g, "dt", H5T_NATIVE_DOUBLE, 1, &dt);
    attr(g, "step", H5T_NATIVE_LLONG, 1, &step);
    const double two[6] = {0, 0, 1, 0, 2, 1}, one[3] = {1000, 1000, 1000};
    const signed char kind[3] = {0, 1, 2};
    const unsigned char out[3] = {0, 0, 0};
    dataset(g, "position", 3, 2, H5T_NATIVE_DOUBLE, two);
    dataset(g, "velocity", 3, 2, H5T_NATIVE_DOUBLE, two);
    dataset(g, "density", rows, 1, H5T_NATIVE_DOUBLE, rows == 3 ? one : NULL);
    dataset(g, "pressure", 3, 1, H5T_NATIVE_DOUBLE, one);
    dataset(g, "mass", 3, 1, H5T_NATIVE_DOUBLE, one);
    dataset(g, "kind", 3, 1, H5T_NATIVE_SCHAR, kind);
    dataset(g, "out_of_domain", 3, 1, H5T_NATIVE_UCHAR, out);
    H5Gclose(g);
    return H5Fclose(f) < 0 ? fail(path) : 0;
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: make_h5_regressions DIR\n");
        return 2;
    }
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    int bad = file(argv[1], "attr_array.h5", 64, 3);
    bad |= file(argv[1], "dims_huge.h5", 1, (hsize_t)1 << 40);
    return bad;
}
