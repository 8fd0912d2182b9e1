/* Fortran list-directed input rules (GENERATOR_SPEC.md §2), each checked
 * with the line numbers messages report. */
#include "check.h"
#include "ld_reader.h"

static struct ld_reader r;
static struct sph_err err;

static void open_text(const char *text) { ld_init(&r, "t.txt", text, strlen(text)); }

int main(void)
{
    int a = -1, b = -1, c = -1;
    float x = -1, y = -1;
    double dx = -1;
    char name[41];

    /* comment after the values is dropped with the rest of the record */
    open_text("5  Kernel: 1=gaussian\n1 algorithm\n");
    ld_begin(&r);
    CHECK(ld_int(&r, "k", &a, &err) == SPH_OK && a == 5);
    ld_end(&r);
    ld_begin(&r);
    CHECK(ld_int(&r, "alg", &b, &err) == SPH_OK && b == 1);
    ld_end(&r);
    CHECK(ld_at_eof(&r));

    /* values run on to the next non-blank line; comma, blank and tab separate */
    open_text("2.0,\n\n   \n1.0  LX\n0.02\t0.03\r\n");
    ld_begin(&r);
    CHECK(ld_f32(&r, "lx", &x, &err) == SPH_OK && x == 2.0f);
    CHECK(ld_f32(&r, "lz", &y, &err) == SPH_OK && y == 1.0f);
    CHECK_INT(r.read_line, 1);
    ld_end(&r);
    ld_begin(&r);
    CHECK(ld_f32(&r, "dx", &x, &err) == SPH_OK && x == 0.02f);
    CHECK(ld_f64(&r, "dz", &dx, &err) == SPH_OK && dx == 0.03);
    CHECK_INT(r.item_line, 5);
    ld_end(&r);

    /* repeat counts, null values and slash */
    open_text("3*0 periodic\n2*\n0,,7\n4 / 9\n, 8\n");
    ld_begin(&r);
    CHECK(ld_int(&r, "a", &a, &err) == SPH_OK && a == 0);
    CHECK(ld_int(&r, "b", &b, &err) == SPH_OK && b == 0);
    CHECK(ld_int(&r, "c", &c, &err) == SPH_OK && c == 0);
    ld_end(&r);
    a = 11;
    b = 12;
    ld_begin(&r);
    CHECK(ld_int(&r, "a", &a, &err) == SPH_OK && a == 11);
    CHECK(ld_int(&r, "b", &b, &err) == SPH_OK && b == 12);
    CHECK_INT(r.kept, 2);
    ld_end(&r);
    ld_begin(&r);
    CHECK(ld_int(&r, "a", &a, &err) == SPH_OK && a == 0);
    CHECK(ld_int(&r, "b", &b, &err) == SPH_OK && b == 12);
    CHECK(ld_int(&r, "c", &c, &err) == SPH_OK && c == 7);
    ld_end(&r);
    ld_begin(&r);
    CHECK(ld_int(&r, "a", &a, &err) == SPH_OK && a == 4);
    CHECK(ld_int(&r, "b", &b, &err) == SPH_OK && b == 12); /* after '/' */
    ld_end(&r);
    ld_begin(&r);
    CHECK(ld_int(&r, "a", &a, &err) == SPH_OK && a == 4); /* leading comma: null */
    CHECK(ld_int(&r, "b", &b, &err) == SPH_OK && b == 8);
    ld_end(&r);

    /* exponents with d, integers written as reals are refused */
    open_text("1.0d-6\n3.0 kernel\n3kernel\n");
    ld_begin(&r);
    CHECK(ld_f32(&r, "nu", &x, &err) == SPH_OK && x == 1.0e-6f);
    ld_end(&r);
    ld_begin(&r);
    CHECK(ld_int(&r, "kernel", &a, &err) == SPH_EINPUT);
    CHECK_STR(err.msg, "t.txt:2: kernel: expected an integer, got '3.0'");
    ld_end(&r);
    ld_begin(&r);
    CHECK(ld_int(&r, "kernel", &a, &err) == SPH_EINPUT);
    CHECK_STR(err.msg, "t.txt:3: kernel: expected an integer, got '3kernel'");

    /* a comment word reached before all values are read is a value */
    open_text("0.02 X only one value\n0.5\n");
    ld_begin(&r);
    CHECK(ld_f32(&r, "XMin", &x, &err) == SPH_OK);
    CHECK(ld_f32(&r, "XMax", &y, &err) == SPH_EINPUT);
    CHECK_STR(err.msg, "t.txt:1: XMax: expected a real number, got 'X'");

    /* end of file: the message names the line that is missing */
    open_text("0  wall");
    ld_begin(&r);
    CHECK(ld_int(&r, "wall", &a, &err) == SPH_OK && a == 0);
    ld_end(&r);
    ld_begin(&r);
    CHECK(ld_int(&r, "obstacle", &a, &err) == SPH_EINPUT);
    CHECK_STR(err.msg, "t.txt:2: obstacle: expected an integer, got end of file");
    open_text("1\n2\n");
    ld_begin(&r);
    CHECK(ld_int(&r, "a", &a, &err) == SPH_OK);
    CHECK(ld_int(&r, "b", &b, &err) == SPH_OK && b == 2);
    CHECK(ld_int(&r, "c", &c, &err) == SPH_EINPUT);
    CHECK_STR(err.msg, "t.txt:3: c: expected an integer, got end of file");

    /* character values: quoted or up to a blank */
    open_text("FocusWavePaddle.dat   paddle file\n'with blank.dat' x\n");
    ld_begin(&r);
    CHECK(ld_char(&r, "file", name, sizeof name, &err) == SPH_OK);
    CHECK_STR(name, "FocusWavePaddle.dat");
    ld_end(&r);
    ld_begin(&r);
    CHECK(ld_char(&r, "file", name, sizeof name, &err) == SPH_OK);
    CHECK_STR(name, "with blank.dat");
    ld_end(&r);

    return check_summary("test_ld_reader");
}
