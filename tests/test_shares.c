/* The threads' shares (shares.h): equal cuts to start with; after a
 * measurement the cuts move halfway to the parts that would have taken
 * the threads equally long, no thread falls below a fifth of an equal
 * part, the parts tile the range, and a team the cuts are not for gets
 * the static split.
 *  - Two threads, thread 0 at 1000 particles/s, thread 1 at 500: equal
 *    time takes parts 2/3 and 1/3; halfway from 1/2 that is 7/12.
 *  - Again with the same speeds: halfway from 7/12 to 2/3 is 5/8.
 *  - Thread 1 a thousand times slower: its part would be about 0.001;
 *    halfway gives 0.25, above the floor; twice more it reaches the
 *    floor, 0.1 of the range (a fifth of 1/2), and stays there. */
#include "check.h"
#include "shares.h"

static void measure(struct sph_shares *s, double rate0, double rate1)
{
    s->acct[0].work = 1000;
    s->acct[0].busy = 1000 / rate0;
    s->acct[1].work = 1000;
    s->acct[1].busy = 1000 / rate1;
    sph_shares_balance(s);
}

int main(void)
{
    static struct sph_shares s;
    sph_shares_init(&s, 2);
    CHECK_NEAR(s.cut[1], 0.5, 1e-15);
    measure(&s, 1000, 500);
    CHECK_NEAR(s.cut[1], 7.0 / 12, 1e-12);
    CHECK(s.acct[0].busy == 0 && s.acct[1].work == 0); /* the accounts cleared */
    measure(&s, 1000, 500);
    CHECK_NEAR(s.cut[1], 5.0 / 8, 1e-12);
    /* no measurement from one thread: the cuts stay */
    s.acct[0].work = 10;
    s.acct[0].busy = 1;
    sph_shares_balance(&s);
    CHECK_NEAR(s.cut[1], 5.0 / 8, 1e-12);
    sph_shares_init(&s, 2);
    for (int k = 0; k < 5; k++)
        measure(&s, 1000, 1);
    CHECK_NEAR(s.cut[1], 0.9, 1e-12);
    CHECK_NEAR(s.cut[2], 1.0, 0);

    /* the parts of 1001 particles from slot 7 in a team of two: they
     * tile [7, 1008) at the cut (0.9: slot 7 + 900) */
    size_t a[2] = {0, 0}, b[2] = {0, 0};
    int team = 1;
#pragma omp parallel num_threads(2)
    {
        const int t = sph_thread_num();
        if (sph_thread_count() == 2)
            sph_share(&s, 7, 1008, &a[t], &b[t]);
#pragma omp single
        team = sph_thread_count();
    }
    if (team == 2) {
        CHECK_INT(a[0], 7);
        CHECK_INT(b[0], 907);
        CHECK_INT(a[1], 907);
        CHECK_INT(b[1], 1008);
    }
    /* outside a region (a team of one): the whole range */
    size_t a1, b1;
    sph_share(&s, 7, 1008, &a1, &b1);
    CHECK_INT(a1, 7);
    CHECK_INT(b1, 1008);
    /* cuts for a team of three, used by a team of two: the static split */
    sph_shares_init(&s, 3);
#pragma omp parallel num_threads(2)
    {
        const int t = sph_thread_num();
        if (sph_thread_count() == 2)
            sph_share(&s, 0, 11, &a[t], &b[t]);
    }
    if (team == 2) {
        CHECK_INT(b[0], 6);
        CHECK_INT(a[1], 6);
        CHECK_INT(b[1], 11);
    }
    return check_failures;
}
