#include "options.h"

#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "options_table.h"

#define SPH_OPTION_MEMBERS(AXIS, field, indat, what, LIST)                                        \
    static const struct sph_axis_member members_##field[] = {LIST(SPH_AXIS_MEMBER, _)};
SPH_SOLVER_AXES(SPH_OPTION_MEMBERS)
#undef SPH_OPTION_MEMBERS

const struct sph_option_axis sph_option_axes[SPH_OPTION_NAXES] = {
#define SPH_OPTION_ROW(AXIS, field, indat, what, LIST)                                            \
    {#indat,                                                                                      \
     "SPH_" #AXIS,                                                                                \
     what,                                                                                        \
     members_##field,                                                                             \
     sizeof members_##field / sizeof members_##field[0],                                          \
     offsetof(struct sph_indat, indat),                                                           \
     offsetof(struct sph_options, field)},
    SPH_SOLVER_AXES(SPH_OPTION_ROW)
#undef SPH_OPTION_ROW
};

const struct sph_axis_member *sph_option_member(enum sph_option_axis_id a, int value)
{
    const struct sph_option_axis *x = &sph_option_axes[a];
    for (size_t i = 0; i < x->n; i++)
        if (x->members[i].value == value)
            return &x->members[i];
    return NULL;
}

const char *sph_option_text(enum sph_option_axis_id a, int value)
{
    const struct sph_axis_member *m = sph_option_member(a, value);
    return m ? m->text : "?";
}

void sph_option_expected(enum sph_option_axis_id a, char *buf, size_t size)
{
    const struct sph_option_axis *x = &sph_option_axes[a];
    size_t used = 0, n = 0, shown = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < x->n; i++)
        n += x->members[i].solver != 0;
    for (size_t i = 0; i < x->n && used < size; i++) {
        const struct sph_axis_member *m = &x->members[i];
        if (!m->solver)
            continue;
        shown++;
        const char *sep = shown == 1 ? "" : shown == n ? " or " : ", ";
        int w = snprintf(buf + used, size - used, "%s%d (%s)", sep, m->value, m->text);
        if (w < 0)
            break;
        used += (size_t)w;
    }
}
