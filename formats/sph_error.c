#include "sph_error.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

enum sph_status sph_fail(struct sph_err *err, enum sph_status status, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->msg, sizeof err->msg, fmt, ap);
        va_end(ap);
    }
    return status;
}

void sph_err_prefix(struct sph_err *err, const char *fmt, ...)
{
    if (!err)
        return;
    char old[sizeof err->msg];
    memcpy(old, err->msg, sizeof old);
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(err->msg, sizeof err->msg, fmt, ap);
    va_end(ap);
    if (n < 0 || (size_t)n + 2 >= sizeof err->msg)
        return;
    /* append ": old", cut to fit */
    size_t at = (size_t)n, room = sizeof err->msg - at - 1;
    const char *sep = ": ";
    for (size_t i = 0; sep[i] && room; i++, room--)
        err->msg[at++] = sep[i];
    size_t len = strlen(old);
    if (len > room)
        len = room;
    memcpy(err->msg + at, old, len);
    err->msg[at + len] = '\0';
}
