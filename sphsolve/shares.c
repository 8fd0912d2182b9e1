#include "shares.h"

#include <string.h>

void sph_shares_init(struct sph_shares *s, int nthr)
{
    memset(s, 0, sizeof *s);
    if (nthr < 1 || nthr > SPH_SHARES_MAX)
        return; /* equal static parts */
    s->nthr = nthr;
    for (int t = 0; t <= nthr; t++)
        s->cut[t] = (double)t / nthr;
}

void sph_shares_balance(struct sph_shares *s)
{
    const int nt = s->nthr;
    if (nt < 2)
        return;
    double rate[SPH_SHARES_MAX], total = 0;
    for (int t = 0; t < nt; t++) {
        /* no measurement yet from some thread: keep the cuts */
        if (!(s->acct[t].busy > 0 && s->acct[t].work > 0))
            goto clear;
        rate[t] = s->acct[t].work / s->acct[t].busy;
        total += rate[t];
    }
    /* halfway (the parts still add up to 1), and no thread below a fifth
     * of an equal part, so that one slow measurement cannot starve a
     * thread: those below are raised to it, the others make room */
    const double least = 0.2 / nt;
    double part[SPH_SHARES_MAX], raised = 0, rest = 0;
    for (int t = 0; t < nt; t++) {
        part[t] = 0.5 * (s->cut[t + 1] - s->cut[t]) + 0.5 * rate[t] / total;
        if (part[t] < least)
            raised += least;
        else
            rest += part[t];
    }
    for (int t = 0; t < nt; t++)
        s->cut[t + 1] = s->cut[t] + (part[t] < least ? least : part[t] * (1 - raised) / rest);
    s->cut[nt] = 1;
clear:
    for (int t = 0; t < nt; t++)
        s->acct[t].busy = s->acct[t].work = 0;
}
