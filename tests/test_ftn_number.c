/* Fortran number formatting and parsing against gfortran's own output
 * (examples from GENERATOR_SPEC.md §6.2 and SOLVER_SPEC.md §8.1). */
#include <float.h>
#include <stdint.h>

#include "check.h"
#include "ftn_number.h"

static struct strbuf sb;

static const char *lr4(float v)
{
    sb_clear(&sb);
    ftn_lr4(&sb, v);
    return sb.data;
}

static const char *lr8(double v)
{
    sb_clear(&sb);
    ftn_lr8(&sb, v);
    return sb.data;
}

static const char *e(double v, int w, int d)
{
    sb_clear(&sb);
    ftn_e(&sb, v, w, d);
    return sb.data;
}

static const char *es(double v, int w, int d)
{
    sb_clear(&sb);
    ftn_es(&sb, v, w, d);
    return sb.data;
}

static const char *li(long v)
{
    sb_clear(&sb);
    ftn_li(&sb, v);
    return sb.data;
}

static float parse32(const char *s)
{
    float f = -12345;
    CHECK(ftn_parse_f32(s, strlen(s), &f) == 0);
    return f;
}

static uint32_t bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}

int main(void)
{
    sb_init(&sb);

    /* list-directed REAL(4): 17 characters */
    CHECK_STR(lr4(2.0f), "   2.00000000    ");
    CHECK_STR(lr4(0.5f), "  0.500000000    ");
    CHECK_STR(lr4(280285.71875f), "   280285.719    ");
    CHECK_STR(lr4(-1.0f), "  -1.00000000    ");
    CHECK_STR(lr4(0.0390322953f), "   3.90322953E-02");
    CHECK_STR(lr4(-9.99999975E-06f), "  -9.99999975E-06");
    CHECK_STR(lr4(1.0e9f), "   1.00000000E+09");
    CHECK_STR(lr4(999999936.0f), "   999999936.    ");
    CHECK_STR(lr4(123456792.0f), "   123456792.    ");
    CHECK_STR(lr4(262144.0625f), "   262144.062    ");
    CHECK_STR(lr4(0.0f), "   0.00000000    ");
    CHECK_STR(lr4(-0.0f), "  -0.00000000    ");
    CHECK_STR(lr4(0.300000012f), "  0.300000012    ");
    CHECK_STR(lr4(1.99999996E-02f), "   1.99999996E-02");
    CHECK_STR(lr4(0.1f), "  0.100000001    ");
    CHECK_STR(lr4(INFINITY), "         Infinity");
    CHECK_STR(lr4(-INFINITY), "        -Infinity");
    CHECK_STR(lr4(NAN), "              NaN");
    CHECK_INT(strlen(lr4(-3.4e38f)), 17);
    CHECK_INT(strlen(lr4(1.4e-45f)), 17);

    /* list-directed REAL(8): 26 characters */
    CHECK_STR(lr8(1.0), "   1.0000000000000000     ");
    CHECK_STR(lr8(0.3), "  0.29999999999999999     ");
    CHECK_STR(lr8(0.03), "   2.9999999999999999E-002");
    CHECK_STR(lr8(0.0), "   0.0000000000000000     ");
    CHECK_STR(lr8(2.0), "   2.0000000000000000     ");

    /* list-directed INTEGER and CHARACTER */
    CHECK_STR(li(5), "           5");
    CHECK_STR(li(-801), "        -801");
    sb_clear(&sb);
    ftn_lc(&sb, "noPaddleFileName", 40);
    CHECK_STR(sb.data, " noPaddleFileName                        ");

    /* Ew.d */
    CHECK_STR(e(3.795, 16, 8), "  0.37950000E+01");
    CHECK_STR(e(-0.015, 16, 8), " -0.15000000E-01");
    CHECK_STR(e(-0.0, 16, 8), " -0.00000000E+00");
    CHECK_STR(e(0.0, 16, 8), "  0.00000000E+00");
    CHECK_STR(e(1000.03125, 16, 8), "  0.10000312E+04");
    CHECK_STR(e(1009.6416f, 16, 8), "  0.10096416E+04");
    CHECK_STR(e(1e200, 16, 8), "  0.10000000+201");
    CHECK_STR(e(8.0, 18, 10), "  0.8000000000E+01");
    CHECK_STR(e(NAN, 16, 8), "             NaN");
    CHECK_STR(e(INFINITY, 16, 8), "        Infinity");
    CHECK_STR(e(0.99999999999, 16, 8), "  0.10000000E+01");

    /* ESw.d: a negative value does not fit ES13.7 */
    CHECK_STR(es(0.03, 13, 7), "3.0000000E-02");
    CHECK_STR(es(0.0, 13, 7), "0.0000000E+00");
    CHECK_STR(es(-0.03, 13, 7), "*************");
    CHECK_STR(es(-0.0, 13, 7), "*************");
    CHECK_STR(es(1e100, 13, 7), "1.0000000+100");

    /* Iw */
    sb_clear(&sb);
    ftn_i(&sb, 18211, 8);
    CHECK_STR(sb.data, "   18211");
    sb_clear(&sb);
    ftn_i(&sb, 1234567, 6);
    CHECK_STR(sb.data, "******");

    /* parsing what Fortran writes and reads */
    CHECK(parse32("3.0000000E-02") == 0.03f);
    CHECK(parse32("280285.719") == 280285.71875f);
    CHECK(parse32("1.99999996E-02") == 0.02f);
    CHECK(parse32(".5") == 0.5f);
    CHECK(parse32("1.") == 1.0f);
    CHECK(parse32("1.0d-6") == 1.0e-6f);
    CHECK(parse32("1.0D+3") == 1000.0f);
    CHECK(parse32("2.5q1") == 25.0f);
    CHECK(parse32("1.0+3") == 1000.0f);
    CHECK(parse32("-0.10000000E+01") == -1.0f);
    CHECK(parse32("+7") == 7.0f);
    CHECK(isinf(parse32("Infinity")));
    CHECK(isnan(parse32("NaN")));
    /* decimal -> float rounds once (not via double): 1.00000005960464477539062500000001
     * is just above the midpoint between 1 and the next float */
    CHECK(bits(parse32("1.00000005960464477539062500000001")) == bits(1.00000012f));
    float f;
    double d;
    int i;
    CHECK(ftn_parse_f32("X", 1, &f) != 0);
    CHECK(ftn_parse_f32("1.5e", 4, &f) != 0);
    CHECK(ftn_parse_f32("e5", 2, &f) != 0);
    CHECK(ftn_parse_f32("0.02X", 5, &f) != 0);
    CHECK(ftn_parse_f32("", 0, &f) != 0);
    CHECK(ftn_parse_f32(".", 1, &f) != 0);
    CHECK(ftn_parse_f64("2.9999999999999999E-002", 23, &d) == 0 && d == 0.03);
    CHECK(ftn_parse_int("15", 2, &i) == 0 && i == 15);
    CHECK(ftn_parse_int("  ", 0, &i) != 0);
    CHECK(ftn_parse_int("3.0", 3, &i) != 0);
    CHECK(ftn_parse_int("3kernel", 7, &i) != 0);
    CHECK(ftn_parse_int("-4", 2, &i) == 0 && i == -4);
    CHECK(ftn_parse_int("99999999999", 11, &i) != 0);

    /* list-directed REAL(4) has 9 digits: every float survives a round trip */
    uint32_t state = 12345;
    int bad = 0;
    for (int k = 0; k < 200000; k++) {
        state = state * 1664525u + 1013904223u;
        float v;
        memcpy(&v, &state, sizeof v);
        if (!isfinite(v))
            continue;
        const char *s = lr4(v);
        while (*s == ' ')
            s++;
        size_t n = strlen(s);
        while (n && s[n - 1] == ' ')
            n--;
        float back;
        if (ftn_parse_f32(s, n, &back) || bits(back) != bits(v))
            bad++;
    }
    CHECK_INT(bad, 0);

    sb_free(&sb);
    return check_summary("test_ftn_number");
}
