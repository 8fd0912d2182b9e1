#include "sph_resources.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/statvfs.h>
#include <unistd.h>

/* the first number after `key` in a text file, or -1 */
static double number_in(const char *path, const char *key)
{
    FILE *fp = fopen(path, "r");
    if (!fp)
        return -1;
    char line[256];
    double v = -1;
    size_t k = strlen(key);
    while (fgets(line, sizeof line, fp))
        if (!strncmp(line, key, k)) {
            char *end;
            double x = strtod(line + k, &end);
            if (end != line + k)
                v = x;
            break;
        }
    fclose(fp);
    return v;
}

/* SPH_MEMORY_LIMIT: a budget in bytes (suffix k, M, G or T allowed), to
 * leave room for other jobs on a shared node, or for tests */
static double env_limit(void)
{
    const char *s = getenv("SPH_MEMORY_LIMIT");
    if (!s || !*s)
        return INFINITY;
    char *end;
    double v = strtod(s, &end);
    switch (*end) {
    case 'k': case 'K': v *= 1e3; end++; break;
    case 'M': v *= 1e6; end++; break;
    case 'G': v *= 1e9; end++; break;
    case 'T': v *= 1e12; end++; break;
    default: break;
    }
    return end != s && *end == '\0' && v >= 0 ? v : INFINITY;
}

double sph_memory_available(void)
{
    double avail = env_limit();
    double kb = number_in("/proc/meminfo", "MemAvailable:");
    if (kb >= 0) {
        if (kb * 1024 < avail)
            avail = kb * 1024;
    } else {
        long pages = sysconf(_SC_AVPHYS_PAGES), size = sysconf(_SC_PAGESIZE);
        if (pages > 0 && size > 0 && (double)pages * (double)size < avail)
            avail = (double)pages * (double)size;
    }
    /* a container's limit (cgroup v2): "max" reads as no number */
    double limit = number_in("/sys/fs/cgroup/memory.max", "");
    double used = number_in("/sys/fs/cgroup/memory.current", "");
    if (limit > 0 && used >= 0 && limit - used < avail)
        avail = limit - used > 0 ? limit - used : 0;
    return avail;
}

double sph_disk_free(const char *dir)
{
    char *p = strdup(dir && *dir ? dir : ".");
    double free_bytes = INFINITY;
    while (p) {
        struct statvfs v;
        if (statvfs(p, &v) == 0) {
            free_bytes = (double)v.f_bavail * (double)v.f_frsize;
            break;
        }
        char *slash = strrchr(p, '/');
        if (!slash || slash == p) {
            if (statvfs(slash ? "/" : ".", &v) == 0)
                free_bytes = (double)v.f_bavail * (double)v.f_frsize;
            break;
        }
        *slash = '\0';
    }
    free(p);
    return free_bytes;
}

const char *sph_bytes(char *buf, size_t cap, double b)
{
    static const char *const unit[] = {"bytes", "kB", "MB", "GB", "TB", "PB", "EB"};
    int u = 0;
    while (b >= 1000 && u < 6) {
        b /= 1000;
        u++;
    }
    snprintf(buf, cap, u ? "%.3g %s" : "%.0f %s", b, unit[u]);
    return buf;
}
