/* Reader of YAML case files. libyaml's event parser builds a small tree
 * (scalars, mappings, lists, each with its 1-based line and column); the
 * schema is then read from the tree in the legacy order, so that the checks
 * that depend on earlier answers (case_check.h) see them. Unknown keys,
 * duplicate keys and keys that do not apply to the case are errors, like
 * wrong types and refused values: a case file says what it means or is
 * refused. So are the YAML features a case file has no use for (aliases,
 * tags, a second document, deep nesting) and numbers that do not fit their
 * type (1e999, an integer beyond int). */
#include "case_yaml.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <yaml.h>

#include "case_check.h"
#include "case_physics.h"
#include "ftn_number.h"
#include "sph_quote.h"

#define TRY SPH_TRY

/* ------------------------------------------------------------------ */
/* names of the enumerated values                                      */

static const struct case_name starts[] = {{"new", 0},
                                          {"restart", 1},
                                          {"new_with_checkpoints", 2},
                                          {"restart_with_checkpoints", 3},
                                          {NULL, 0}};
static const struct case_name kernels[] = {
    {"gaussian", 1}, {"quadratic", 2}, {"cubic_spline", 3}, {"wendland", 5}, {NULL, 0}};
static const struct case_name integrators[] = {{"predictor_corrector", 1},
                                               {"verlet", 2},
                                               {"symplectic", 3},
                                               {"beeman", 4},
                                               {NULL, 0}};
static const struct case_name filters[] = {{"none", 0}, {"shepard", 1}, {"mls", 2}, {NULL, 0}};
static const struct case_name corrections[] = {
    {"none", 0}, {"kernel", 1}, {"gradient", 2}, {NULL, 0}};
static const struct case_name viscosities[] = {
    {"artificial", 1}, {"laminar", 2}, {"laminar_sps", 3}, {NULL, 0}};
static const struct case_name eoses[] = {
    {"tait", 1}, {"ideal_gas", 2}, {"morris", 3}, {NULL, 0}};
static const struct case_name boundaries[] = {{"repulsive", 1}, {"dynamic", 2}, {NULL, 0}};
static const struct case_name riemanns[] = {
    {"none", 0}, {"conservative", 1}, {"non_conservative", 2}, {NULL, 0}};
static const struct case_name precisions[] = {{"single", 1}, {"double", 2}, {NULL, 0}};
static const struct case_name geometries[] = {
    {"box", 1}, {"beach", 2}, {"external", 3}, {NULL, 0}};
static const struct case_name lattices[] = {{"simple_cubic", 1},
                                            {"body_centred_cubic", 2},
                                            {"sc", 1},
                                            {"bcc", 2},
                                            {"body_centered_cubic", 2},
                                            {NULL, 0}};
static const struct case_name shapes[] = {{"rectangle", 1}, {"trapezoid", 2}, {NULL, 0}};
static const struct case_name kinds[] = {{"solid", 1}, {"hollow", 2}, {NULL, 0}};
static const struct case_name paddles[] = {
    {"piston", 1}, {"piston_flap", 2}, {"piston_from_file", 3}, {NULL, 0}};
static const struct case_name bodies[] = {{"square", 1}, {"antifer", 2}, {NULL, 0}};
static const struct case_name initials[] = {{"set", 1}, {"fill", 2}, {"drop", 3}, {NULL, 0}};

const struct case_name *case_enum_names(enum case_enum e)
{
    switch (e) {
    case CE_START: return starts;
    case CE_KERNEL: return kernels;
    case CE_INTEGRATOR: return integrators;
    case CE_FILTER: return filters;
    case CE_KERNEL_CORRECTION: return corrections;
    case CE_VISCOSITY: return viscosities;
    case CE_EOS: return eoses;
    case CE_BOUNDARY: return boundaries;
    case CE_RIEMANN: return riemanns;
    case CE_PRECISION: return precisions;
    case CE_GEOMETRY: return geometries;
    case CE_LATTICE: return lattices;
    case CE_SHAPE: return shapes;
    case CE_KIND: return kinds;
    case CE_PADDLE: return paddles;
    case CE_BODY: return bodies;
    case CE_INITIAL: return initials;
    }
    return starts;
}

const char *case_enum_name(enum case_enum e, int v)
{
    for (const struct case_name *n = case_enum_names(e); n->name; n++)
        if (n->value == v)
            return n->name;
    return NULL;
}

int case_is_yaml_name(const char *name)
{
    size_t n = strlen(name);
    return (n > 5 && strcasecmp(name + n - 5, ".yaml") == 0) ||
           (n > 4 && strcasecmp(name + n - 4, ".yml") == 0);
}

/* ------------------------------------------------------------------ */
/* the tree                                                            */

enum ykind { Y_SCALAR, Y_MAP, Y_SEQ };

struct ynode {
    enum ykind kind;
    int line, col; /* 1-based */
    int plain;     /* scalar without quotes or tag: it may be a number */
    int used;      /* mapping key: read by the schema */
    char *text;    /* scalar */
    size_t n, cap; /* children; a mapping holds key, value, key, value, ... */
    struct ynode **kid;
};

static void node_free(struct ynode *n)
{
    if (!n)
        return;
    for (size_t i = 0; i < n->n; i++)
        node_free(n->kid[i]);
    free(n->kid);
    free(n->text);
    free(n);
}

/* Appends a zeroed child; NULL when out of memory. */
static struct ynode *node_add(struct ynode *parent)
{
    struct ynode *k = calloc(1, sizeof *k);
    if (!k)
        return NULL;
    struct ynode **slot = SPH_PUSH(parent->kid, parent->n, parent->cap);
    if (!slot) {
        free(k);
        return NULL;
    }
    *slot = k;
    return k;
}

struct ybuild {
    yaml_parser_t p;
    const char *name, *text;
    size_t len;
    struct sph_err *err;
};

/* Deep nesting cannot be a case file; the limit keeps the recursion small. */
#define YMAX_DEPTH 32

/* The byte at 1-based line and column (libyaml counts columns in
 * characters), or -1 past the end. */
static int byte_at(const struct ybuild *b, size_t line, size_t col)
{
    size_t i = 0;
    for (size_t l = 1; l < line && i < b->len; i++)
        if (b->text[i] == '\n')
            l++;
    for (size_t c = 1; c < col && i < b->len; c++) {
        if (b->text[i] == '\n')
            return -1;
        i++;
        while (i < b->len && ((unsigned char)b->text[i] & 0xC0) == 0x80)
            i++; /* the rest of a UTF-8 character */
    }
    return i < b->len ? (unsigned char)b->text[i] : -1;
}

static enum sph_status syntax_error(struct ybuild *b)
{
    const yaml_parser_t *p = &b->p;
    if (p->error == YAML_MEMORY_ERROR)
        return sph_fail(b->err, SPH_EFAIL, "%s: out of memory", b->name);
    size_t line = p->problem_mark.line + 1, col = p->problem_mark.column + 1;
    const char *hint = "";
    if (p->error == YAML_SCANNER_ERROR && byte_at(b, line, col) == '\t')
        hint = ": a tab (YAML indents with spaces only)";
    else if (p->error == YAML_SCANNER_ERROR && p->context &&
             strstr(p->context, "simple key") &&
             p->problem_mark.index > p->context_mark.index + 1000)
        return sph_fail(b->err, SPH_EINPUT,
                        "%s:%zu:%zu: YAML syntax error: expected a key of at most 1024 "
                        "characters, got a longer one (%s at %zu:%zu)",
                        b->name, p->context_mark.line + 1, p->context_mark.column + 1, p->problem,
                        line, col);
    /* a quote, bracket or brace that is never closed: where it starts */
    if (p->context && p->error != YAML_READER_ERROR && p->problem &&
        strstr(p->problem, "end of stream"))
        return sph_fail(b->err, SPH_EINPUT,
                        "%s:%zu:%zu: YAML syntax error: %s at %zu:%zu (%s that starts here)",
                        b->name, p->context_mark.line + 1, p->context_mark.column + 1, p->problem,
                        line, col, p->context);
    if (p->error == YAML_READER_ERROR) {
        /* the reader (encoding) reports a byte offset, not a mark */
        line = 1;
        col = 1;
        for (size_t i = 0; i < p->problem_offset && i < b->len; i++) {
            if (b->text[i] == '\n') {
                line++;
                col = 1;
            } else if (((unsigned char)b->text[i] & 0xC0) != 0x80) {
                col++; /* in characters, as libyaml counts */
            }
        }
    }
    const char *problem = p->problem ? p->problem : "not valid YAML";
    if (p->context && p->error != YAML_READER_ERROR)
        return sph_fail(b->err, SPH_EINPUT,
                        "%s:%zu:%zu: YAML syntax error: %s%s (%s at %zu:%zu)", b->name, line, col,
                        problem, hint, p->context, p->context_mark.line + 1,
                        p->context_mark.column + 1);
    return sph_fail(b->err, SPH_EINPUT, "%s:%zu:%zu: YAML syntax error: %s%s", b->name, line, col,
                    problem, hint);
}

static enum sph_status next_event(struct ybuild *b, yaml_event_t *ev)
{
    return yaml_parser_parse(&b->p, ev) ? SPH_OK : syntax_error(b);
}

static enum sph_status oom(struct ybuild *b)
{
    return sph_fail(b->err, SPH_EFAIL, "%s: out of memory", b->name);
}

/* Fills n from the event ev (which it deletes) and, for a mapping or a
 * list, from the events up to its end. */
static enum sph_status build(struct ybuild *b, yaml_event_t *ev, int depth, struct ynode *n)
{
    n->line = (int)ev->start_mark.line + 1;
    n->col = (int)ev->start_mark.column + 1;
    enum sph_status st = SPH_OK;
    const yaml_char_t *tag = ev->type == YAML_SCALAR_EVENT           ? ev->data.scalar.tag
                             : ev->type == YAML_MAPPING_START_EVENT  ? ev->data.mapping_start.tag
                             : ev->type == YAML_SEQUENCE_START_EVENT ? ev->data.sequence_start.tag
                                                                     : NULL;
    if (tag) {
        /* "!!float 0.03" would be read as the string '0.03'; a tag's %XX
         * escapes can give any byte */
        char q[SPH_QUOTE_CAP];
        st = sph_fail(b->err, SPH_EINPUT,
                      "%s:%d:%d: expected a value without a tag, got the tag '%s' (tags are "
                      "not supported in case files)",
                      b->name, n->line, n->col, sph_quote_str(q, sizeof q, (const char *)tag));
        yaml_event_delete(ev);
        return st;
    }
    if (ev->type == YAML_SCALAR_EVENT) {
        n->kind = Y_SCALAR;
        n->plain = ev->data.scalar.style == YAML_PLAIN_SCALAR_STYLE;
        size_t len = ev->data.scalar.length;
        if (memchr(ev->data.scalar.value, '\0', len)) {
            st = sph_fail(b->err, SPH_EINPUT,
                          "%s:%d:%d: expected text, got a string with a NUL character ('\\0')",
                          b->name, n->line, n->col);
            yaml_event_delete(ev);
            return st;
        }
        n->text = malloc(len + 1);
        if (n->text) {
            memcpy(n->text, ev->data.scalar.value, len);
            n->text[len] = '\0';
        } else {
            st = oom(b);
        }
        yaml_event_delete(ev);
        return st;
    }
    if (ev->type == YAML_ALIAS_EVENT) {
        char q[SPH_QUOTE_CAP];
        st = sph_fail(b->err, SPH_EINPUT,
                      "%s:%d:%d: expected a value, got the alias '*%s' (anchors and aliases "
                      "are not supported in case files: write the value out)",
                      b->name, n->line, n->col,
                      sph_quote_str(q, sizeof q, (const char *)ev->data.alias.anchor));
        yaml_event_delete(ev);
        return st;
    }
    int map = ev->type == YAML_MAPPING_START_EVENT;
    if (!map && ev->type != YAML_SEQUENCE_START_EVENT) {
        int type = (int)ev->type;
        yaml_event_delete(ev);
        return sph_fail(b->err, SPH_EINPUT,
                        "%s:%d:%d: expected a value, got a YAML event of type %d", b->name,
                        n->line, n->col, type);
    }
    yaml_event_type_t end = map ? YAML_MAPPING_END_EVENT : YAML_SEQUENCE_END_EVENT;
    n->kind = map ? Y_MAP : Y_SEQ;
    yaml_event_delete(ev);
    if (depth >= YMAX_DEPTH)
        return sph_fail(b->err, SPH_EINPUT,
                        "%s:%d:%d: expected at most %d levels of nesting, got more", b->name,
                        n->line, n->col, YMAX_DEPTH);
    for (;;) {
        yaml_event_t e;
        TRY(next_event(b, &e));
        if (e.type == end) {
            yaml_event_delete(&e);
            return SPH_OK;
        }
        struct ynode *k = node_add(n);
        if (!k) {
            yaml_event_delete(&e);
            return oom(b);
        }
        TRY(build(b, &e, depth + 1, k));
        if (!map)
            continue;
        if (k->kind != Y_SCALAR)
            return sph_fail(b->err, SPH_EINPUT, "%s:%d:%d: expected a key name, got %s", b->name,
                            k->line, k->col, k->kind == Y_MAP ? "a mapping" : "a list");
        struct ynode *v = node_add(n);
        if (!v)
            return oom(b);
        TRY(next_event(b, &e));
        TRY(build(b, &e, depth + 1, v));
    }
}

/* The one document of the stream, into *root (freed by the caller). */
static enum sph_status parse_tree(struct ybuild *b, struct ynode **root)
{
    yaml_event_t ev;
    TRY(next_event(b, &ev)); /* stream start */
    yaml_event_delete(&ev);
    TRY(next_event(b, &ev));
    if (ev.type == YAML_STREAM_END_EVENT) {
        yaml_event_delete(&ev);
        return sph_fail(b->err, SPH_EINPUT,
                        "%s:1:1: expected a mapping of case keys (options, domain, ...), got an "
                        "empty file",
                        b->name);
    }
    yaml_event_delete(&ev); /* document start */
    *root = calloc(1, sizeof **root);
    if (!*root)
        return oom(b);
    TRY(next_event(b, &ev));
    TRY(build(b, &ev, 0, *root));
    TRY(next_event(b, &ev)); /* document end */
    yaml_event_delete(&ev);
    TRY(next_event(b, &ev));
    int line = (int)ev.start_mark.line + 1, col = (int)ev.start_mark.column + 1;
    int more = ev.type != YAML_STREAM_END_EVENT;
    yaml_event_delete(&ev);
    if (more)
        return sph_fail(b->err, SPH_EINPUT,
                        "%s:%d:%d: expected one YAML document, got a second one", b->name, line,
                        col);
    return SPH_OK;
}

/* ------------------------------------------------------------------ */
/* reading values                                                      */

#define YPATH 128

struct yr {
    const char *name;
    struct sph_case *c;
    FILE *notes, *warnings;
    struct sph_err *err;
};

/* A mapping being read and its key path ("fluid.regions[2]") for messages;
 * n is NULL when an optional mapping is absent. */
struct ymap {
    struct ynode *n;
    int line, col;
    char path[YPATH];
};

/* A value read: v is NULL when the key was absent and a default applies;
 * line and col are then those of the enclosing mapping. */
struct yat {
    struct ynode *v;
    int line, col;
    char path[YPATH];
};

enum { OPT = 0, REQ = 1 };

/* Appends s, cut to fit (never inside a UTF-8 character). */
static void path_cat(char *out, size_t *n, const char *s)
{
    while (*s) {
        unsigned c = (unsigned char)*s;
        size_t k = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 1;
        if (*n + k >= YPATH)
            break;
        for (size_t i = 0; i < k && *s; i++)
            out[(*n)++] = *s++;
    }
    out[*n] = '\0';
}

static void path_key(char *out, const char *base, const char *key)
{
    size_t n = 0;
    out[0] = '\0';
    path_cat(out, &n, base);
    if (n)
        path_cat(out, &n, ".");
    path_cat(out, &n, key);
}

/* Items are counted from 1 in messages, as people count walls and gates. */
static void path_item(char *out, const char *base, size_t i)
{
    char idx[32];
    snprintf(idx, sizeof idx, "[%zu]", i + 1);
    size_t n = 0;
    out[0] = '\0';
    path_cat(out, &n, base);
    path_cat(out, &n, idx);
}

/* Room for pre and 'text' as quoted() writes them. */
#define YQUOTE (SPH_QUOTE_CAP + 16)

/* pre'text': the text made printable and cut after 40 characters with
 * "..." (sph_quote.h); escapes in quoted YAML strings can give any byte. */
static const char *quoted(const char *pre, const char *text, char *buf, size_t cap)
{
    char q[SPH_QUOTE_CAP];
    snprintf(buf, cap, "%s'%s'", pre, sph_quote_str(q, sizeof q, text));
    return buf;
}

/* What a value is, for "got ...". */
static const char *got(const struct ynode *v, char *buf, size_t cap)
{
    if (!v)
        return "nothing";
    if (v->kind == Y_MAP)
        return "a mapping";
    if (v->kind == Y_SEQ)
        return v->n ? "a list" : "an empty list";
    if (!v->text[0] && v->plain)
        return "nothing";
    return quoted(v->plain ? "" : "the string ", v->text, buf, cap);
}

static enum sph_status bad_tail(struct yr *y, const struct yat *a, const char *what,
                                const char *tail)
{
    char buf[YQUOTE];
    return sph_fail(y->err, SPH_EINPUT, "%s:%d:%d: %s: expected %s, got %s%s", y->name, a->line,
                    a->col, a->path, what, got(a->v, buf, sizeof buf), tail);
}

static enum sph_status bad(struct yr *y, const struct yat *a, const char *what)
{
    return bad_tail(y, a, what, "");
}

/* A shared check that returned what was expected refuses the value. */
static enum sph_status refuse(struct yr *y, const struct yat *a, const char *what)
{
    return what ? bad(y, a, what) : SPH_OK;
}

static void say(struct yr *y, FILE *fp, const struct yat *a, const char *kind, const char *text)
{
    if (fp && text)
        fprintf(fp, "%s:%d:%d: %s: %s\n", y->name, a->line, a->col, kind, text);
}

static void warn_at(struct yr *y, const struct yat *a, const char *text)
{
    say(y, y->warnings, a, "warning", text);
}

/* The index of key among m's children, or -1. */
static long find(const struct ymap *m, const char *key)
{
    if (!m->n)
        return -1;
    for (size_t i = 0; i + 1 < m->n->n; i += 2)
        if (strcmp(m->n->kid[i]->text, key) == 0)
            return (long)i;
    return -1;
}

/* The value of key in m, marked as read. */
static void key_at(const struct ymap *m, const char *key, struct yat *a)
{
    long i = find(m, key);
    path_key(a->path, m->path, key);
    a->v = NULL;
    a->line = m->line;
    a->col = m->col;
    if (i >= 0) {
        m->n->kid[i]->used = 1;
        a->v = m->n->kid[i + 1];
        a->line = a->v->line;
        a->col = a->v->col;
    }
}

/* Missing keys are reported where the mapping starts. */
static enum sph_status missing(struct yr *y, const struct yat *a, const char *what)
{
    return sph_fail(y->err, SPH_EINPUT, "%s:%d:%d: %s: expected %s (a required key), got nothing",
                    y->name, a->line, a->col, a->path, what);
}

/* Every key of a mapping is known, and given once. */
static enum sph_status keys(struct yr *y, const struct ymap *m, const char *const *allowed)
{
    if (!m->n)
        return SPH_OK;
    for (size_t i = 0; i + 1 < m->n->n; i += 2) {
        const struct ynode *k = m->n->kid[i];
        char path[YPATH];
        path_key(path, m->path, k->text);
        int known = 0;
        for (const char *const *a = allowed; *a && !known; a++)
            known = strcmp(*a, k->text) == 0;
        if (!known) {
            char list[512];
            size_t n = 0;
            list[0] = '\0';
            for (const char *const *a = allowed; *a; a++) {
                if (n)
                    n += (size_t)snprintf(list + n, sizeof list - n, ", ");
                if (n < sizeof list)
                    n += (size_t)snprintf(list + n, sizeof list - n, "%s", *a);
                if (n >= sizeof list)
                    break;
            }
            char buf[YQUOTE], qk[SPH_QUOTE_CAP];
            quoted("", k->text, buf, sizeof buf);
            /* the path names the unknown key too: printable */
            path_key(path, m->path, sph_quote_str(qk, sizeof qk, k->text));
            if (m->path[0])
                return sph_fail(y->err, SPH_EINPUT,
                                "%s:%d:%d: %s: expected a key of '%s' (%s), got %s", y->name,
                                k->line, k->col, path, m->path, list, buf);
            return sph_fail(y->err, SPH_EINPUT,
                            "%s:%d:%d: %s: expected a top-level key (%s), got %s", y->name,
                            k->line, k->col, path, list, buf);
        }
        for (size_t j = 0; j < i; j += 2) {
            const struct ynode *first = m->n->kid[j];
            char buf[YQUOTE];
            if (strcmp(first->text, k->text) == 0)
                return sph_fail(y->err, SPH_EINPUT,
                                "%s:%d:%d: %s: expected each key once, got %s a second time "
                                "(first at %d:%d)",
                                y->name, k->line, k->col, path,
                                quoted("", k->text, buf, sizeof buf), first->line, first->col);
        }
    }
    return SPH_OK;
}

/* A key that does not apply to this case ("with integrator verlet"). */
static enum sph_status absent(struct yr *y, const struct ymap *m, const char *key, const char *when)
{
    if (find(m, key) < 0)
        return SPH_OK;
    struct yat a;
    key_at(m, key, &a);
    char what[200]; /* "it only " and a `when` of up to 160 */
    snprintf(what, sizeof what, "it only %s", when);
    return bad(y, &a, what);
}

/* A key of a known name that was never read does not apply to the case. */
static enum sph_status finish(struct yr *y, const struct ymap *m)
{
    if (!m->n)
        return SPH_OK;
    for (size_t i = 0; i + 1 < m->n->n; i += 2)
        if (!m->n->kid[i]->used) {
            struct yat a;
            key_at(m, m->n->kid[i]->text, &a);
            return bad(y, &a, "no such key in this case (it applies to other choices)");
        }
    return SPH_OK;
}

static int plain_scalar(const struct ynode *v) { return v && v->kind == Y_SCALAR && v->plain; }

/* Digits with an optional sign: an integer, whatever its size. */
static int integer_text(const char *s)
{
    s += *s == '+' || *s == '-';
    if (!*s)
        return 0;
    while (*s >= '0' && *s <= '9')
        s++;
    return !*s;
}

static enum sph_status as_int(struct yr *y, const struct yat *a, int *out)
{
    const struct ynode *v = a->v;
    if (!plain_scalar(v) || ftn_parse_int(v->text, strlen(v->text), out))
        return bad(y, a,
                   plain_scalar(v) && integer_text(v->text)
                       ? "an integer from -2147483648 to 2147483647"
                       : "an integer");
    return SPH_OK;
}

/* YAML spells infinity and not-a-number .inf and .nan; the rest is read as
 * the Case-file reader reads reals, so both give the same bits. */
static const char *real_text(const char *s)
{
    if (!strcasecmp(s, ".inf") || !strcasecmp(s, "+.inf"))
        return "Infinity";
    if (!strcasecmp(s, "-.inf"))
        return "-Infinity";
    if (!strcasecmp(s, ".nan"))
        return "NaN";
    return s;
}

/* The reals the Fortran reader takes, at most this long. */
#define YREAL_MAX 100

/* A number too large for its type reads as infinity in the Case file, as
 * in gfortran; in YAML infinity is written .inf, so 1e999 is refused. */
static enum sph_status as_real(struct yr *y, const struct yat *a, int single, void *out)
{
    const struct ynode *v = a->v;
    const char *s = plain_scalar(v) ? real_text(v->text) : NULL;
    if (s && strlen(s) > YREAL_MAX)
        return bad(y, a, "a real number of at most 100 characters");
    double d;
    float f;
    if (!s || (single ? ftn_parse_f32(s, strlen(s), &f) : ftn_parse_f64(s, strlen(s), &d)))
        return bad(y, a, "a real number");
    if (single)
        d = f;
    if (isinf(d) && !strpbrk(v->text, "iI")) /* not .inf, inf or Infinity */
        return bad(y, a,
                   single ? "a real number that fits a float (at most about 3.4e38 in size; "
                            "infinity is .inf)"
                          : "a real number that fits a double (at most about 1.8e308 in size; "
                            "infinity is .inf)");
    if (single)
        *(float *)out = f;
    else
        *(double *)out = d;
    return SPH_OK;
}

static enum sph_status as_f32(struct yr *y, const struct yat *a, float *out)
{
    return as_real(y, a, 1, out);
}

static enum sph_status as_f64(struct yr *y, const struct yat *a, double *out)
{
    return as_real(y, a, 0, out);
}

/* yes/no answers: true or false, or the legacy's integer (kept as given,
 * since some go into INDAT as they are). */
static enum sph_status as_flag(struct yr *y, const struct yat *a, int *out)
{
    const struct ynode *v = a->v;
    static const char *const yes[] = {"true", "yes", "on"}, *const no[] = {"false", "no", "off"};
    if (plain_scalar(v)) {
        for (int k = 0; k < 3; k++) {
            if (!strcasecmp(v->text, yes[k])) {
                *out = 1;
                return SPH_OK;
            }
            if (!strcasecmp(v->text, no[k])) {
                *out = 0;
                return SPH_OK;
            }
        }
        if (!ftn_parse_int(v->text, strlen(v->text), out))
            return SPH_OK;
    }
    return bad(y, a, "true or false");
}

/* "one of gaussian, quadratic, ... (or the legacy number)" */
static const char *enum_what(enum case_enum e, char *what, size_t cap)
{
    size_t n = (size_t)snprintf(what, cap, "one of");
    const char *sep = " ";
    for (const struct case_name *k = case_enum_names(e); k->name && n < cap; k++) {
        if (case_enum_name(e, k->value) != k->name)
            continue; /* an alias */
        n += (size_t)snprintf(what + n, cap - n, "%s%s", sep, k->name);
        sep = ", ";
    }
    if (n < cap)
        snprintf(what + n, cap - n, " (or the legacy number)");
    return what;
}

static enum sph_status as_enum(struct yr *y, const struct yat *a, enum case_enum e, int *out)
{
    const struct ynode *v = a->v;
    if (v && v->kind == Y_SCALAR) {
        for (const struct case_name *n = case_enum_names(e); n->name; n++)
            if (!strcasecmp(v->text, n->name)) {
                *out = n->value;
                return SPH_OK;
            }
        if (v->plain && !ftn_parse_int(v->text, strlen(v->text), out))
            return SPH_OK;
    }
    char what[256];
    return bad(y, a, enum_what(e, what, sizeof what));
}

/* Typed keys of a mapping: a required key that is absent is an error, an
 * optional one leaves *out as the caller set it (its default). */
static enum sph_status get_int(struct yr *y, const struct ymap *m, const char *key, int need,
                               int *out, struct yat *a)
{
    key_at(m, key, a);
    if (!a->v)
        return need ? missing(y, a, "an integer") : SPH_OK;
    return as_int(y, a, out);
}

static enum sph_status get_f32(struct yr *y, const struct ymap *m, const char *key, int need,
                               float *out, struct yat *a)
{
    key_at(m, key, a);
    if (!a->v)
        return need ? missing(y, a, "a real number") : SPH_OK;
    return as_f32(y, a, out);
}

static enum sph_status get_f64(struct yr *y, const struct ymap *m, const char *key, int need,
                               double *out, struct yat *a)
{
    key_at(m, key, a);
    if (!a->v)
        return need ? missing(y, a, "a real number") : SPH_OK;
    return as_f64(y, a, out);
}

static enum sph_status get_flag(struct yr *y, const struct ymap *m, const char *key, int need,
                                int *out, struct yat *a)
{
    key_at(m, key, a);
    if (!a->v)
        return need ? missing(y, a, "true or false") : SPH_OK;
    return as_flag(y, a, out);
}

static enum sph_status get_enum(struct yr *y, const struct ymap *m, const char *key, int need,
                                enum case_enum e, int *out, struct yat *a)
{
    key_at(m, key, a);
    if (!a->v) {
        if (!need)
            return SPH_OK;
        char what[256];
        return missing(y, a, enum_what(e, what, sizeof what));
    }
    return as_enum(y, a, e, out);
}

/* A string of at most cap - 1 characters (the legacy's CHARACTER*40). */
static enum sph_status get_str(struct yr *y, const struct ymap *m, const char *key, int need,
                               char *out, size_t cap, struct yat *a)
{
    char what[64];
    snprintf(what, sizeof what, "a file name of 1 to %zu characters", cap - 1);
    key_at(m, key, a);
    if (!a->v)
        return need ? missing(y, a, what) : SPH_OK;
    const struct ynode *v = a->v;
    if (v->kind != Y_SCALAR || !v->text[0] || strlen(v->text) >= cap)
        return bad(y, a, what);
    memcpy(out, v->text, strlen(v->text) + 1);
    return SPH_OK;
}

/* [a, b]: two reals, float or double; el[k] locate each for checks. */
static enum sph_status get_pair(struct yr *y, const struct ymap *m, const char *key, int dbl,
                                void *v0, void *v1, const char *label, struct yat el[2])
{
    struct yat a;
    char what[96];
    snprintf(what, sizeof what, "a list %s of two real numbers", label);
    key_at(m, key, &a);
    if (!a.v)
        return missing(y, &a, what);
    if (a.v->kind != Y_SEQ || a.v->n != 2)
        return bad(y, &a, what);
    for (int k = 0; k < 2; k++) {
        el[k].v = a.v->kid[k];
        el[k].line = el[k].v->line;
        el[k].col = el[k].v->col;
        path_item(el[k].path, a.path, (size_t)k);
        void *out = k ? v1 : v0;
        TRY(dbl ? as_f64(y, &el[k], out) : as_f32(y, &el[k], out));
    }
    return SPH_OK;
}

static enum sph_status get_map(struct yr *y, const struct ymap *m, const char *key, int need,
                               const char *const *allowed, struct ymap *out)
{
    struct yat a;
    key_at(m, key, &a);
    out->n = NULL;
    out->line = a.line;
    out->col = a.col;
    memcpy(out->path, a.path, sizeof out->path);
    if (!a.v)
        return need ? missing(y, &a, "a mapping of keys") : SPH_OK;
    if (a.v->kind != Y_MAP)
        return bad(y, &a, "a mapping (indented 'key: value' lines)");
    out->n = a.v;
    return keys(y, out, allowed);
}

static enum sph_status get_list(struct yr *y, const struct ymap *m, const char *key, int need,
                                struct yat *a)
{
    key_at(m, key, a);
    if (!a->v)
        return need ? missing(y, a, "a list") : SPH_OK;
    if (a->v->kind != Y_SEQ)
        return bad(y, a, "a list ('- ' items, or [] for none)");
    return SPH_OK;
}

static size_t list_len(const struct yat *list) { return list->v ? list->v->n : 0; }

/* Item i of a list, a mapping with the given keys. */
static enum sph_status list_map(struct yr *y, const struct yat *list, size_t i,
                                const char *const *allowed, struct ymap *out)
{
    struct ynode *v = list->v->kid[i];
    path_item(out->path, list->path, i);
    out->line = v->line;
    out->col = v->col;
    out->n = NULL;
    if (v->kind != Y_MAP) {
        struct yat a = {.v = v, .line = v->line, .col = v->col};
        memcpy(a.path, out->path, sizeof a.path);
        return bad(y, &a, "a mapping (indented 'key: value' lines)");
    }
    out->n = v;
    return keys(y, out, allowed);
}

#define OOM(y) sph_fail((y)->err, SPH_EFAIL, "out of memory")

/* ------------------------------------------------------------------ */
/* the schema                                                          */

static enum sph_status read_options(struct yr *y, const struct ymap *root)
{
    static const char *const allowed[] = {
        "start",          "kernel",     "integrator",      "verlet_period",   "density_filter",
        "filter_period",  "kernel_correction", "viscosity", "viscosity_value", "vorticity",
        "eos",            "h_swl",      "sound_coef",      "thermal_energy",  "boundary",
        "wall_viscosity", "dbc_period", "h_coefficient",   "riemann",         "tvd",
        "beta_lim",       "precision",  NULL};
    struct sph_case *c = y->c;
    struct ymap m;
    struct yat a;
    struct case_text t;
    TRY(get_map(y, root, "options", REQ, allowed, &m));

    TRY(get_enum(y, &m, "start", OPT, CE_START, &c->restart, &a));
    TRY(refuse(y, &a, case_check_restart(c->restart)));
    TRY(get_enum(y, &m, "kernel", REQ, CE_KERNEL, &c->kernel, &a));
    c->line.kernel = a.line;
    warn_at(y, &a, case_warn_kernel(c->kernel, &t));
    TRY(get_enum(y, &m, "integrator", REQ, CE_INTEGRATOR, &c->integrator, &a));
    c->line.integrator = a.line;
    warn_at(y, &a, case_warn_integrator(c->integrator, &t));
    if (c->integrator == 2) {
        TRY(get_int(y, &m, "verlet_period", REQ, &c->verlet_period, &a));
        TRY(refuse(y, &a, case_check_steps(c->verlet_period)));
    } else {
        TRY(absent(y, &m, "verlet_period", "with integrator verlet"));
    }
    TRY(get_enum(y, &m, "density_filter", REQ, CE_FILTER, &c->density_filter, &a));
    c->line.filter = a.line;
    warn_at(y, &a, case_warn_filter(c->density_filter, &t));
    if (c->density_filter > 0) {
        TRY(get_int(y, &m, "filter_period", REQ, &c->filter_period, &a));
        TRY(refuse(y, &a, case_check_steps(c->filter_period)));
    } else {
        TRY(absent(y, &m, "filter_period", "with a density filter"));
    }
    TRY(get_enum(y, &m, "kernel_correction", OPT, CE_KERNEL_CORRECTION, &c->kernel_correction, &a));
    c->line.kernel_correction = a.line;
    warn_at(y, &a, case_warn_kernel_correction(c->kernel_correction, &t));
    TRY(get_enum(y, &m, "viscosity", REQ, CE_VISCOSITY, &c->viscosity, &a));
    c->line.viscosity = a.line;
    warn_at(y, &a, case_warn_viscosity(c->viscosity, &t));
    TRY(get_f32(y, &m, "viscosity_value", REQ, &c->viscosity_value, &a));
    TRY(refuse(y, &a, case_check_finite(c->viscosity_value)));
    TRY(get_flag(y, &m, "vorticity", OPT, &c->vorticity, &a));

    TRY(get_enum(y, &m, "eos", REQ, CE_EOS, &c->eos, &a));
    c->line.eos = a.line;
    TRY(refuse(y, &a, case_check_eos(c->eos)));
    TRY(get_f32(y, &m, "h_swl", REQ, &c->h_swl, &a));
    TRY(refuse(y, &a, case_check_h_swl(c->eos, c->h_swl)));
    if (c->eos == 1 || c->eos == 3) {
        TRY(get_f32(y, &m, "sound_coef", REQ, &c->sound_coef, &a));
        TRY(refuse(y, &a, case_check_positive(c->sound_coef)));
        TRY(absent(y, &m, "thermal_energy", "with eos ideal_gas"));
    } else {
        TRY(get_f32(y, &m, "thermal_energy", REQ, &c->thermal_energy, &a));
        warn_at(y, &a, case_warn_eos(c->eos));
        TRY(absent(y, &m, "sound_coef", "with eos tait or morris"));
    }

    TRY(get_enum(y, &m, "boundary", REQ, CE_BOUNDARY, &c->boundary, &a));
    c->line.boundary = a.line;
    TRY(refuse(y, &a, case_check_boundary(c->boundary)));
    if (c->boundary == 1) {
        TRY(get_f32(y, &m, "wall_viscosity", REQ, &c->wall_viscosity, &a));
        TRY(refuse(y, &a, case_check_finite(c->wall_viscosity)));
        TRY(absent(y, &m, "dbc_period", "with boundary dynamic"));
    } else {
        c->dbc_period = 1;
        TRY(get_int(y, &m, "dbc_period", OPT, &c->dbc_period, &a));
        c->dbc_period = case_dbc_period(c->dbc_period);
        TRY(refuse(y, &a, case_check_dbc_period(c->integrator, c->dbc_period)));
        TRY(absent(y, &m, "wall_viscosity", "with boundary repulsive"));
    }

    TRY(get_f32(y, &m, "h_coefficient", REQ, &c->h_coefficient, &a));
    c->line.coefficient = a.line;
    TRY(refuse(y, &a, case_check_positive(c->h_coefficient)));
    TRY(get_enum(y, &m, "riemann", OPT, CE_RIEMANN, &c->riemann, &a));
    c->line.riemann = a.line;
    TRY(refuse(y, &a, case_check_riemann(c->viscosity, c->riemann)));
    if (c->riemann > 0) {
        say(y, y->notes, &a, "note", case_note_riemann(c->riemann, c->density_filter));
        TRY(get_flag(y, &m, "tvd", REQ, &c->tvd, &a));
        TRY(get_f32(y, &m, "beta_lim", REQ, &c->beta_lim, &a));
    } else {
        TRY(absent(y, &m, "tvd", "with a Riemann solver"));
        TRY(absent(y, &m, "beta_lim", "with a Riemann solver"));
    }
    TRY(get_enum(y, &m, "precision", REQ, CE_PRECISION, &c->precision, &a));
    c->line.precision = a.line;
    TRY(refuse(y, &a, case_check_precision(c->precision)));
    return finish(y, &m);
}

/* The physics beyond the legacy (case_physics.h): every key optional,
 * the members by name only (they have no legacy number), a coefficient
 * only with its axis set. */
#define YPHYS_MAX_KEYS 32

static enum sph_status read_physics(struct yr *y, const struct ymap *root)
{
    size_t na, nc;
    const struct case_physics_axis *axes = case_physics_axes(&na);
    const struct case_physics_coef *coefs = case_physics_coefs(&nc);
    const char *allowed[YPHYS_MAX_KEYS + 1];
    size_t n = 0;
    for (size_t i = 0; i < na && n < YPHYS_MAX_KEYS; i++)
        allowed[n++] = axes[i].key;
    for (size_t i = 0; i < nc && n < YPHYS_MAX_KEYS; i++)
        allowed[n++] = coefs[i].key;
    allowed[n] = NULL;
    struct sph_physics *ph = &y->c->physics;
    struct ymap m;
    struct yat a;
    TRY(get_map(y, root, "physics", OPT, allowed, &m));
    for (size_t i = 0; i < na; i++) {
        key_at(&m, axes[i].key, &a);
        if (!a.v)
            continue;
        int found = 0;
        if (a.v->kind == Y_SCALAR)
            for (const struct case_name *k = axes[i].names; k->name && !found; k++)
                if (!strcasecmp(a.v->text, k->name)) {
                    *case_physics_axis_ref(ph, &axes[i]) = k->value;
                    found = 1;
                }
        if (!found) {
            char names[256], what[300];
            snprintf(what, sizeof what, "one of %s",
                     case_physics_names(&axes[i], ", ", names, sizeof names));
            return bad(y, &a, what);
        }
    }
    for (size_t i = 0; i < nc; i++) {
        const struct case_physics_axis *axis = case_physics_coef_axis(&coefs[i]);
        if (!case_physics_coef_applies(ph, &coefs[i])) {
            char when[160];
            snprintf(when, sizeof when, "with a %s other than none (physics.%s)", axis->what,
                     axis->key);
            TRY(absent(y, &m, coefs[i].key, when));
            continue;
        }
        double *v = case_physics_coef_ref(ph, &coefs[i]);
        TRY(get_f64(y, &m, coefs[i].key, OPT, v, &a));
        TRY(refuse(y, &a, case_check_positive(*v)));
    }
    return finish(y, &m);
}

static enum sph_status read_periodic(struct yr *y, const struct ymap *dom)
{
    static const char *const allowed[] = {"x", "y", "z", NULL};
    struct sph_case *c = y->c;
    struct ymap m;
    struct yat a[3];
    TRY(get_map(y, dom, "periodic", OPT, allowed, &m));
    for (int k = 0; k < 3; k++)
        TRY(get_flag(y, &m, allowed[k], OPT, &c->periodic[k], &a[k]));
    const char *what;
    int k = case_check_periodic(c->geometry, c->periodic, &what);
    if (k >= 0)
        return bad(y, &a[k], what);
    return finish(y, &m);
}

static enum sph_status read_domain(struct yr *y, const struct ymap *root)
{
    static const char *const allowed[] = {"geometry",  "lattice", "length",  "height",
                                          "dx",        "dz",      "flat_length", "slope",
                                          "periodic",  "dimension", "width", "dy",
                                          "slope_y",   "left_wall", "boundary_layers", NULL};
    static const char *const only_3d[] = {"width", "dy", "slope_y", "left_wall", NULL};
    struct sph_case *c = y->c;
    struct ymap m;
    struct yat a, adx, adz;
    struct case_text t;
    TRY(get_map(y, root, "domain", REQ, allowed, &m));
    /* the dimension: 2 unless the case says 3 */
    c->dim = 2;
    TRY(get_int(y, &m, "dimension", OPT, &c->dim, &a));
    if (a.v && c->dim != 2 && c->dim != 3)
        return bad(y, &a, "2 (x, z) or 3 (x, y, z)");
    if (c->dim != 3)
        for (int k = 0; only_3d[k]; k++)
            TRY(absent(y, &m, only_3d[k], "with dimension 3"));
    TRY(get_enum(y, &m, "geometry", REQ, CE_GEOMETRY, &c->geometry, &a));
    c->line.geometry = a.line;
    TRY(refuse(y, &a, case_check_geometry(c->geometry)));
    if (c->geometry == GEOM_EXTERNAL) {
        /* the legacy reads no geometry records for an external geometry */
        for (const char *const *k = allowed + 1; *k; k++)
            TRY(absent(y, &m, *k, "with geometry box or beach"));
        return finish(y, &m);
    }
    TRY(get_enum(y, &m, "lattice", REQ, CE_LATTICE, &c->lattice, &a));
    c->line.lattice = a.line;
    warn_at(y, &a, case_warn_lattice(c->lattice, &t));
    TRY(get_f32(y, &m, "length", REQ, &c->lx, &a));
    c->line.box = a.line;
    TRY(refuse(y, &a, case_check_positive(c->lx)));
    if (c->dim == 3) {
        TRY(get_f32(y, &m, "width", REQ, &c->ly, &a));
        TRY(refuse(y, &a, case_check_positive(c->ly)));
    }
    TRY(get_f32(y, &m, "height", REQ, &c->lz, &a));
    TRY(refuse(y, &a, case_check_positive(c->lz)));
    TRY(get_f64(y, &m, "dx", REQ, &c->dx, &adx));
    c->line.spacing = adx.line;
    TRY(refuse(y, &adx, case_check_positive(c->dx)));
    struct yat ady = {0};
    if (c->dim == 3) {
        TRY(get_f64(y, &m, "dy", REQ, &c->dy, &ady));
        TRY(refuse(y, &ady, case_check_positive(c->dy)));
    }
    TRY(get_f64(y, &m, "dz", REQ, &c->dz, &adz));
    TRY(refuse(y, &adz, case_check_positive(c->dz)));
    const char *what = case_check_box_spacing(c, 0, &t);
    if (what)
        return bad_tail(y, &adx, what, CASE_SPACING_TAIL);
    what = case_check_box_spacing(c, 1, &t);
    if (what)
        return bad_tail(y, &adz, what, CASE_SPACING_TAIL);
    what = c->dim == 3 ? case_check_box_spacing(c, 2, &t) : NULL;
    if (what)
        return bad_tail(y, &ady, what, CASE_SPACING_TAIL);
    if (c->geometry == GEOM_BEACH) {
        TRY(get_f32(y, &m, "flat_length", REQ, &c->flat_length, &a));
        TRY(refuse(y, &a, case_check_finite(c->flat_length)));
        TRY(get_f32(y, &m, "slope", REQ, &c->slope_deg, &a));
        if (case_warn_beach_slope(c->slope_deg))
            warn_at(y, &a, case_warn_beach_slope(c->slope_deg));
        TRY(absent(y, &m, "slope_y", "with geometry box"));
        TRY(absent(y, &m, "left_wall", "with geometry box"));
    } else {
        TRY(absent(y, &m, "flat_length", "with geometry beach"));
        TRY(get_f32(y, &m, "slope", OPT, &c->slope_deg, &a));
    }
    TRY(refuse(y, &a, case_check_finite(c->slope_deg)));
    if (c->dim == 3 && c->geometry == GEOM_BOX) {
        TRY(get_f32(y, &m, "slope_y", OPT, &c->slope_y_deg, &a));
        TRY(refuse(y, &a, case_check_finite(c->slope_y_deg)));
        int left = 1;
        TRY(get_flag(y, &m, "left_wall", OPT, &left, &a));
        c->no_left_wall = !left;
    }
    TRY(read_periodic(y, &m));
    TRY(get_int(y, &m, "boundary_layers", OPT, &c->boundary_layers, &a));
    if (a.v) {
        const char *why = case_check_boundary_layers(c);
        if (why)
            return bad(y, &a, why);
    }
    return finish(y, &m);
}

static enum sph_status read_walls(struct yr *y, const struct ymap *root)
{
    static const char *const allowed[] = {"x", "ztop", NULL};
    struct sph_case *c = y->c;
    struct yat list, a;
    TRY(get_list(y, root, "walls", OPT, &list));
    if (c->dim == 3 && list_len(&list))
        return bad(y, &list, "no walls: an internal wall in a 3D case is not supported yet");
    for (size_t i = 0; i < list_len(&list); i++) {
        struct ymap m;
        TRY(list_map(y, &list, i, allowed, &m));
        struct case_wall *w = CASE_PUSH(c->walls);
        if (!w)
            return OOM(y);
        w->line = m.line;
        TRY(get_f64(y, &m, "x", REQ, &w->x, &a));
        TRY(refuse(y, &a, case_check_finite(w->x)));
        TRY(get_f64(y, &m, "ztop", REQ, &w->ztop, &a));
        TRY(refuse(y, &a, case_check_finite(w->ztop)));
        TRY(finish(y, &m));
    }
    c->wall_answer = c->walls.n > 0;
    return SPH_OK;
}

static enum sph_status read_obstacle(struct yr *y, const struct ymap *m, struct case_obstacle *o)
{
    static const char *const rect[] = {"kind", "ndens", "xmin", "xmax", "zmin", "zmax", "slope",
                                       NULL};
    static const char *const trap[] = {"foot_left", "top_left", "top_right", "foot_right", NULL};
    struct sph_case *c = y->c;
    struct yat a;
    TRY(get_enum(y, m, "shape", REQ, CE_SHAPE, &o->shape, &a));
    o->line = a.line;
    TRY(refuse(y, &a, case_check_obstacle_shape(o->shape)));
    /* 3D: the y range, of either shape */
    if (c->dim == 3) {
        TRY(get_f64(y, m, "ymin", REQ, &o->ymin, &a));
        TRY(refuse(y, &a, case_check_finite(o->ymin)));
        TRY(get_f64(y, m, "ymax", REQ, &o->ymax, &a));
        TRY(refuse(y, &a, case_check_finite(o->ymax)));
    } else {
        TRY(absent(y, m, "ymin", "with dimension 3"));
        TRY(absent(y, m, "ymax", "with dimension 3"));
    }
    if (o->shape == OBST_RECT) {
        TRY(get_enum(y, m, "kind", REQ, CE_KIND, &o->kind, &a));
        TRY(refuse(y, &a, case_check_obstacle_kind(c->boundary, o->kind)));
        TRY(get_int(y, m, "ndens", REQ, &o->ndens, &a));
        TRY(refuse(y, &a, case_check_ndens(o->ndens)));
        double *v[4] = {&o->xmin, &o->xmax, &o->zmin, &o->zmax};
        for (int k = 0; k < 4; k++) {
            TRY(get_f64(y, m, rect[2 + k], REQ, v[k], &a));
            TRY(refuse(y, &a, case_check_finite(*v[k])));
        }
        TRY(get_f32(y, m, "slope", REQ, &o->slope_deg, &a));
        TRY(refuse(y, &a, case_check_finite(o->slope_deg)));
        for (int k = 0; trap[k]; k++)
            TRY(absent(y, m, trap[k], "with shape trapezoid"));
    } else {
        for (int k = 0; k < 4; k++) {
            struct yat el[2];
            TRY(get_pair(y, m, trap[k], 0, &o->tx[k], &o->tz[k], "[x, z]", el));
            TRY(refuse(y, &el[0], case_check_finite(o->tx[k])));
            TRY(refuse(y, &el[1], case_check_finite(o->tz[k])));
        }
        for (int k = 0; rect[k]; k++)
            TRY(absent(y, m, rect[k], "with shape rectangle"));
    }
    c->last_obstacle_shape = o->shape;
    return finish(y, m);
}

static enum sph_status read_obstacles(struct yr *y, const struct ymap *root)
{
    static const char *const allowed[] = {"shape", "kind",      "ndens",    "xmin",
                                          "xmax",  "zmin",      "zmax",     "slope",
                                          "foot_left", "top_left", "top_right", "foot_right",
                                          "ymin",  "ymax",      NULL};
    struct sph_case *c = y->c;
    struct yat list;
    TRY(get_list(y, root, "obstacles", OPT, &list));
    for (size_t i = 0; i < list_len(&list); i++) {
        struct ymap m;
        TRY(list_map(y, &list, i, allowed, &m));
        struct case_obstacle *o = CASE_PUSH(c->obstacles);
        if (!o)
            return OOM(y);
        TRY(read_obstacle(y, &m, o));
    }
    c->obstacle_answer = c->obstacles.n > 0;
    return SPH_OK;
}

static enum sph_status read_components(struct yr *y, const struct ymap *m, struct case_wavemaker *w)
{
    static const char *const allowed[] = {"amplitude", "stroke", "period", "phase", "t_start",
                                          NULL};
    struct yat list, a;
    TRY(get_list(y, m, "components", OPT, &list));
    size_t n = list_len(&list);
    if (n > 100000)
        return bad(y, &list, "at most 100000 wave components");
    w->nfreq = (int)n;
    if (n) {
        w->freq = calloc(n, sizeof *w->freq);
        if (!w->freq)
            return OOM(y);
    }
    for (size_t i = 0; i < n; i++) {
        struct ymap f;
        struct case_wave_component *k = &w->freq[i];
        TRY(list_map(y, &list, i, allowed, &f));
        /* a piston is given wave amplitudes, the other paddles strokes */
        if (w->type == 1) {
            TRY(get_f32(y, &f, "amplitude", REQ, &k->amplitude, &a));
            TRY(absent(y, &f, "stroke", "with type piston_flap or piston_from_file"));
        } else {
            TRY(get_f32(y, &f, "stroke", REQ, &k->stroke, &a));
            TRY(absent(y, &f, "amplitude", "with type piston"));
        }
        TRY(get_f32(y, &f, "period", REQ, &k->period, &a));
        TRY(get_f32(y, &f, "phase", REQ, &k->phase, &a));
        TRY(get_f32(y, &f, "t_start", REQ, &k->t_initial, &a));
        TRY(finish(y, &f));
    }
    return SPH_OK;
}

static enum sph_status read_wavemakers(struct yr *y, const struct ymap *root)
{
    static const char *const allowed[] = {"type", "x_centre", "swl",     "flap_length",
                                          "motion_file", "zmin", "zmax", "t_start",
                                          "components", "ymin", "ymax", NULL};
    struct sph_case *c = y->c;
    struct yat list, a;
    TRY(get_list(y, root, "wavemakers", OPT, &list));
    for (size_t i = 0; i < list_len(&list); i++) {
        struct ymap m;
        TRY(list_map(y, &list, i, allowed, &m));
        struct case_wavemaker *w = CASE_PUSH(c->wavemakers);
        if (!w)
            return OOM(y);
        TRY(get_enum(y, &m, "type", REQ, CE_PADDLE, &w->type, &a));
        w->line = a.line;
        TRY(refuse(y, &a, case_check_paddle_type(w->type)));
        TRY(get_f32(y, &m, "x_centre", REQ, &w->x_centre, &a));
        if (w->type == 2) {
            TRY(get_f32(y, &m, "swl", REQ, &w->swl, &a));
            TRY(get_f32(y, &m, "flap_length", REQ, &w->flap_length, &a));
            TRY(absent(y, &m, "motion_file", "with type piston_from_file"));
        } else if (w->type == 3) {
            TRY(get_str(y, &m, "motion_file", REQ, w->file_name, sizeof w->file_name, &a));
            TRY(get_f32(y, &m, "swl", REQ, &w->swl, &a));
            TRY(absent(y, &m, "flap_length", "with type piston_flap"));
        } else {
            strcpy(w->file_name, "noPaddleFileName");
            TRY(absent(y, &m, "swl", "with type piston_flap or piston_from_file"));
            TRY(absent(y, &m, "flap_length", "with type piston_flap"));
            TRY(absent(y, &m, "motion_file", "with type piston_from_file"));
        }
        if (c->dim == 3) {
            TRY(get_f64(y, &m, "ymin", REQ, &w->ymin, &a));
            TRY(get_f64(y, &m, "ymax", REQ, &w->ymax, &a));
        } else {
            TRY(absent(y, &m, "ymin", "with dimension 3"));
            TRY(absent(y, &m, "ymax", "with dimension 3"));
        }
        TRY(get_f64(y, &m, "zmin", REQ, &w->zmin, &a));
        TRY(get_f64(y, &m, "zmax", REQ, &w->zmax, &a));
        TRY(get_f32(y, &m, "t_start", REQ, &w->t_start, &a));
        TRY(read_components(y, &m, w));
        TRY(finish(y, &m));
    }
    c->wavemaker_answer = c->wavemakers.n > 0;
    return SPH_OK;
}

static enum sph_status read_gates(struct yr *y, const struct ymap *root)
{
    static const char *const allowed[] = {"x", "zmin", "zmax", "velocity", "t_start", NULL};
    struct sph_case *c = y->c;
    struct yat list, a, el[2];
    TRY(get_list(y, root, "gates", OPT, &list));
    if (c->dim == 3 && list_len(&list))
        return bad(y, &list, "no gates: a gate in a 3D case is not supported yet");
    for (size_t i = 0; i < list_len(&list); i++) {
        struct ymap m;
        TRY(list_map(y, &list, i, allowed, &m));
        struct case_gate *g = CASE_PUSH(c->gates);
        if (!g)
            return OOM(y);
        TRY(get_f64(y, &m, "x", REQ, &g->x, &a));
        g->line = a.line;
        TRY(refuse(y, &a, case_check_finite(g->x)));
        TRY(get_f64(y, &m, "zmin", REQ, &g->zmin, &a));
        TRY(refuse(y, &a, case_check_finite(g->zmin)));
        TRY(get_f64(y, &m, "zmax", REQ, &g->zmax, &a));
        TRY(refuse(y, &a, case_check_finite(g->zmax)));
        TRY(get_pair(y, &m, "velocity", 0, &g->vx, &g->vz, "[vx, vz]", el));
        TRY(get_f32(y, &m, "t_start", REQ, &g->t_start, &a));
        TRY(finish(y, &m));
    }
    c->gate_answer = c->gates.n > 0;
    return SPH_OK;
}

static enum sph_status read_wedge(struct yr *y, const struct ymap *root)
{
    static const char *const allowed[] = {"top_above_swl", "specific_weight", "length", "height",
                                          "width",         "dx",              "dz",     "dy",
                                          NULL};
    struct sph_case *c = y->c;
    struct case_wedge *w = &c->wedge;
    struct ymap m;
    struct yat a;
    TRY(get_map(y, root, "wedge", OPT, allowed, &m));
    if (!m.n)
        return SPH_OK;
    if (case_check_wedge(c->wavemaker_answer)) {
        key_at(root, "wedge", &a);
        return bad(y, &a, "no wedge in a case with a wavemaker (the legacy cannot combine them)");
    }
    c->has_wedge = 1;
    c->wedge_answer = 1;
    w->line = m.line;
    TRY(get_f32(y, &m, "top_above_swl", REQ, &w->big_delta, &a));
    TRY(get_f32(y, &m, "specific_weight", REQ, &w->specific_weight, &a));
    TRY(get_f32(y, &m, "length", REQ, &w->length, &a));
    TRY(get_f32(y, &m, "height", REQ, &w->height, &a));
    TRY(get_f32(y, &m, "width", REQ, &w->width, &a));
    if (c->boundary == 1) {
        TRY(get_f64(y, &m, "dx", REQ, &w->dxw, &a));
        TRY(refuse(y, &a, case_check_positive(w->dxw)));
        TRY(get_f64(y, &m, "dz", REQ, &w->dzw, &a));
        TRY(refuse(y, &a, case_check_positive(w->dzw)));
        if (c->dim == 3) {
            TRY(get_f64(y, &m, "dy", REQ, &w->dyw, &a));
            TRY(refuse(y, &a, case_check_positive(w->dyw)));
        } else {
            TRY(absent(y, &m, "dy", "with dimension 3"));
        }
    } else {
        /* dynamic boundaries: the wedge has the fluid's spacing */
        TRY(absent(y, &m, "dx", "with boundary repulsive"));
        TRY(absent(y, &m, "dy", "with boundary repulsive"));
        TRY(absent(y, &m, "dz", "with boundary repulsive"));
        w->dxw = c->dx;
        w->dyw = c->dy;
        w->dzw = c->dz;
    }
    return finish(y, &m);
}

static enum sph_status read_bodies(struct yr *y, const struct ymap *root)
{
    static const char *const allowed[] = {
        "type",      "width",    "height", "bottom_width", "top_width", "specific_weight",
        "bottom_left", "cog_shift", "velocity", "angle",     "omega",     "friction", NULL};
    struct sph_case *c = y->c;
    struct yat list, a, el[2];
    TRY(get_list(y, root, "bodies", OPT, &list));
    if (c->dim == 3 && list_len(&list))
        return bad(y, &list, "no bodies: a floating body in a 3D case is not supported yet");
    for (size_t i = 0; i < list_len(&list); i++) {
        struct ymap m;
        TRY(list_map(y, &list, i, allowed, &m));
        struct case_body *b = CASE_PUSH(c->bodies);
        if (!b)
            return OOM(y);
        TRY(get_enum(y, &m, "type", REQ, CE_BODY, &b->type, &a));
        b->line = a.line;
        TRY(refuse(y, &a, case_check_body_type(b->type)));
        if (b->type == BODY_SQUARE) {
            TRY(get_f32(y, &m, "width", REQ, &b->xdim, &a));
            TRY(refuse(y, &a, case_check_positive(b->xdim)));
            TRY(get_f32(y, &m, "height", REQ, &b->zdim, &a));
            TRY(refuse(y, &a, case_check_positive(b->zdim)));
            TRY(absent(y, &m, "bottom_width", "with type antifer"));
            TRY(absent(y, &m, "top_width", "with type antifer"));
        } else {
            TRY(get_f32(y, &m, "bottom_width", REQ, &b->antifer_bottom, &a));
            TRY(refuse(y, &a, case_check_positive(b->antifer_bottom)));
            TRY(get_f32(y, &m, "top_width", REQ, &b->antifer_top, &a));
            TRY(refuse(y, &a, case_check_antifer_top(b->antifer_bottom, b->antifer_top)));
            TRY(get_f32(y, &m, "height", REQ, &b->antifer_height, &a));
            TRY(refuse(y, &a, case_check_positive(b->antifer_height)));
            TRY(absent(y, &m, "width", "with type square"));
        }
        TRY(get_f32(y, &m, "specific_weight", REQ, &b->specific_weight, &a));
        TRY(refuse(y, &a, case_check_positive(b->specific_weight)));
        TRY(get_pair(y, &m, "bottom_left", 0, &b->x_bottom_left, &b->z_bottom_left, "[x, z]", el));
        TRY(get_pair(y, &m, "cog_shift", 0, &b->x_cog_shift, &b->z_cog_shift, "[x, z]", el));
        TRY(get_pair(y, &m, "velocity", 0, &b->u, &b->w, "[u, w]", el));
        TRY(get_f32(y, &m, "angle", REQ, &b->angle_deg, &a));
        TRY(get_f32(y, &m, "omega", REQ, &b->omega, &a));
        TRY(get_f32(y, &m, "friction", REQ, &b->friction, &a));
        TRY(finish(y, &m));
    }
    c->body_answer = c->bodies.n > 0;
    return SPH_OK;
}

/* One side of a fill region: finite ends, a warning when they are reversed,
 * and (in a box) some overlap with the box. */
static enum sph_status read_range(struct yr *y, const struct ymap *m, int axis, double *lo,
                                  double *hi)
{
    const char *klo = axis == 0 ? "xmin" : axis == 2 ? "ymin" : "zmin";
    const char *khi = axis == 0 ? "xmax" : axis == 2 ? "ymax" : "zmax";
    struct yat alo, ahi;
    struct case_text t;
    TRY(get_f64(y, m, klo, REQ, lo, &alo));
    TRY(get_f64(y, m, khi, REQ, hi, &ahi));
    TRY(refuse(y, &alo, case_check_finite(*lo)));
    TRY(refuse(y, &ahi, case_check_finite(*hi)));
    warn_at(y, &alo, case_warn_fill(axis, *lo, *hi, &t));
    const char *what = case_check_fill(y->c, axis, *lo, *hi, &t);
    char q0[SPH_QUOTE_CAP], q1[SPH_QUOTE_CAP];
    if (what)
        return sph_fail(y->err, SPH_EINPUT, "%s:%d:%d: %s.%s, %s: expected %s, got '%s, %s'",
                        y->name, alo.line, alo.col, m->path, klo, khi, what,
                        sph_quote_str(q0, sizeof q0, alo.v->text),
                        sph_quote_str(q1, sizeof q1, ahi.v->text));
    return SPH_OK;
}

static const char *const region_keys[] = {"xmin", "xmax", "zmin", "zmax", "ymin", "ymax", NULL};

static enum sph_status read_region(struct yr *y, const struct ymap *m, struct case_fill *f)
{
    f->line = m->line;
    TRY(read_range(y, m, 0, &f->xmin, &f->xmax));
    if (y->c->dim == 3) {
        TRY(read_range(y, m, 2, &f->ymin, &f->ymax));
    } else {
        TRY(absent(y, m, "ymin", "with dimension 3"));
        TRY(absent(y, m, "ymax", "with dimension 3"));
    }
    TRY(read_range(y, m, 1, &f->zmin, &f->zmax));
    return finish(y, m);
}

static enum sph_status read_box_fluid(struct yr *y, const struct ymap *m)
{
    static const char *const particle_keys[] = {"x", "z", "u", "w", NULL};
    static const char *const drop_keys[] = {"centre", "radius", "velocity", NULL};
    struct sph_case *c = y->c;
    struct yat a, list, el[2];
    TRY(get_enum(y, m, "initial", REQ, CE_INITIAL, &c->initial, &a));
    c->line.initial = a.line;
    TRY(refuse(y, &a, case_check_initial(c->initial)));
    if (c->dim == 3 && c->initial != INIT_FILL)
        return bad(y, &a, "fill: a particle list or a drop in a 3D case is not supported yet");
    if (c->initial == INIT_FILL) {
        TRY(get_flag(y, m, "correct_pressure", OPT, &c->correct_pressure, &a));
        TRY(get_list(y, m, "regions", REQ, &list));
        if (!list_len(&list))
            return bad(y, &list, "at least one region");
        for (size_t i = 0; i < list_len(&list); i++) {
            struct ymap r;
            TRY(list_map(y, &list, i, region_keys, &r));
            struct case_fill *f = CASE_PUSH(c->fills);
            if (!f)
                return OOM(y);
            TRY(read_region(y, &r, f));
        }
    } else {
        TRY(absent(y, m, "correct_pressure", "with initial fill"));
        TRY(absent(y, m, "regions", "with initial fill"));
    }
    if (c->initial == INIT_SET) {
        TRY(get_list(y, m, "particles", REQ, &list));
        for (size_t i = 0; i < list_len(&list); i++) {
            struct ymap r;
            TRY(list_map(y, &list, i, particle_keys, &r));
            struct case_set_particle *p = CASE_PUSH(c->set_particles);
            if (!p)
                return OOM(y);
            TRY(get_f64(y, &r, "x", REQ, &p->x, &a));
            TRY(refuse(y, &a, case_check_finite(p->x)));
            TRY(get_f64(y, &r, "z", REQ, &p->z, &a));
            TRY(refuse(y, &a, case_check_finite(p->z)));
            TRY(get_f32(y, &r, "u", REQ, &p->u, &a));
            TRY(get_f32(y, &r, "w", REQ, &p->w, &a));
            TRY(finish(y, &r));
        }
    } else {
        TRY(absent(y, m, "particles", "with initial set"));
    }
    if (c->initial == INIT_DROP) {
        struct ymap d;
        TRY(get_map(y, m, "drop", REQ, drop_keys, &d));
        TRY(get_pair(y, &d, "centre", 1, &c->drop.xc, &c->drop.zc, "[x, z]", el));
        c->drop.line = el[0].line;
        TRY(refuse(y, &el[0], case_check_finite(c->drop.xc)));
        TRY(refuse(y, &el[1], case_check_finite(c->drop.zc)));
        TRY(get_f64(y, &d, "radius", REQ, &c->drop.radius, &a));
        TRY(refuse(y, &a, case_check_positive(c->drop.radius)));
        TRY(get_pair(y, &d, "velocity", 0, &c->drop.u, &c->drop.w, "[u, w]", el));
        TRY(finish(y, &d));
    } else {
        TRY(absent(y, m, "drop", "with initial drop"));
    }
    static const char *const beach_only[] = {"flat", "slope", "solitary_wave", NULL};
    for (int k = 0; beach_only[k]; k++)
        TRY(absent(y, m, beach_only[k], "with geometry beach"));
    return finish(y, m);
}

static enum sph_status read_beach_fluid(struct yr *y, const struct ymap *m)
{
    static const char *const wave_keys[] = {"xmin",  "xmax",  "ymin",      "ymax", "zmin",
                                            "depth", "amplitude", "x_crest", NULL};
    struct sph_case *c = y->c;
    struct ymap r;
    struct yat a;
    static const char *const box_only[] = {"initial", "correct_pressure", "regions", "particles",
                                           "drop", NULL};
    for (int k = 0; box_only[k]; k++)
        TRY(absent(y, m, box_only[k], "with geometry box"));
    c->line.initial = m->line;
    TRY(get_map(y, m, "flat", OPT, region_keys, &r));
    if (r.n) {
        c->fill_flat = 1;
        TRY(read_region(y, &r, &c->beach_flat));
    }
    TRY(get_map(y, m, "slope", OPT, region_keys, &r));
    if (r.n) {
        c->fill_slope = 1;
        TRY(read_region(y, &r, &c->beach_slope));
    }
    TRY(get_map(y, m, "solitary_wave", OPT, wave_keys, &r));
    if (r.n) {
        struct case_solitary_wave *w = &c->wave;
        c->add_wave = 1;
        w->line = r.line;
        TRY(get_f64(y, &r, "xmin", REQ, &w->xmin, &a));
        TRY(get_f64(y, &r, "xmax", REQ, &w->xmax, &a));
        TRY(get_f32(y, &r, "ymin", OPT, &w->ymin, &a));
        TRY(get_f32(y, &r, "ymax", OPT, &w->ymax, &a));
        TRY(get_f64(y, &r, "zmin", REQ, &w->zmin, &a));
        TRY(get_f32(y, &r, "depth", REQ, &w->depth, &a));
        TRY(get_f32(y, &r, "amplitude", REQ, &w->amplitude, &a));
        TRY(get_f32(y, &r, "x_crest", REQ, &w->x_crest, &a));
        TRY(finish(y, &r));
    }
    return finish(y, m);
}

static enum sph_status read_fluid(struct yr *y, const struct ymap *root)
{
    static const char *const allowed[] = {"initial", "correct_pressure", "regions",
                                          "particles", "drop", "flat", "slope",
                                          "solitary_wave", NULL};
    struct ymap m;
    int box = y->c->geometry == GEOM_BOX;
    /* a beach may hold no water at all */
    TRY(get_map(y, root, "fluid", box ? REQ : OPT, allowed, &m));
    return box ? read_box_fluid(y, &m) : read_beach_fluid(y, &m);
}

static enum sph_status read_time(struct yr *y, const struct ymap *root)
{
    static const char *const allowed[] = {"end", "output_interval", "output_start",
                                          "detailed_output", "dt", "variable_dt", "cfl", NULL};
    static const char *const detail[] = {"interval", "start", "end", NULL};
    struct sph_case *c = y->c;
    struct ymap m, d;
    struct yat a;
    TRY(get_map(y, root, "time", REQ, allowed, &m));
    TRY(get_f32(y, &m, "end", REQ, &c->tmax, &a));
    c->line.out = a.line;
    TRY(refuse(y, &a, case_check_positive(c->tmax)));
    TRY(get_f32(y, &m, "output_interval", REQ, &c->out, &a));
    TRY(refuse(y, &a, case_check_positive(c->out)));
    TRY(get_f32(y, &m, "output_start", OPT, &c->trec_ini, &a));
    TRY(refuse(y, &a, case_check_finite(c->trec_ini)));
    TRY(get_map(y, &m, "detailed_output", REQ, detail, &d));
    TRY(get_f32(y, &d, "interval", REQ, &c->dtrec_det, &a));
    TRY(get_f32(y, &d, "start", REQ, &c->t_sta_det, &a));
    TRY(get_f32(y, &d, "end", REQ, &c->t_end_det, &a));
    TRY(finish(y, &d));
    TRY(get_f32(y, &m, "dt", REQ, &c->dt, &a));
    c->line.time_step = a.line;
    TRY(refuse(y, &a, case_check_positive(c->dt)));
    TRY(get_flag(y, &m, "variable_dt", REQ, &c->variable_dt, &a));
    TRY(get_f32(y, &m, "cfl", REQ, &c->cfl, &a));
    TRY(refuse(y, &a, case_check_positive(c->cfl)));
    return finish(y, &m);
}

/* A "no" answer other than 0 to an "add ...?" question: the legacy writes
 * the first answer into the feature files, so it is kept. */
static enum sph_status read_answer(struct yr *y, const struct ymap *m, const char *key,
                                   const char *list, int applies, size_t n, int *answer)
{
    char when[96];
    if (!applies) {
        snprintf(when, sizeof when, "where the case can have %s", list);
        return absent(y, m, key, when);
    }
    if (n) {
        snprintf(when, sizeof when, "when %s is empty", list);
        return absent(y, m, key, when);
    }
    struct yat a;
    TRY(get_int(y, m, key, OPT, answer, &a));
    if (*answer == 1) {
        char what[128];
        snprintf(what, sizeof what, "an answer other than 1 (1 means yes: give %s instead)", list);
        return bad(y, &a, what);
    }
    return SPH_OK;
}

static enum sph_status read_legacy(struct yr *y, const struct ymap *root)
{
    static const char *const allowed[] = {"compiler", "answers", NULL};
    static const char *const answer_keys[] = {"wall", "obstacle", "wavemaker", "gate", "wedge",
                                              "body", "fill_flat", "fill_slope",
                                              "solitary_wave", NULL};
    struct sph_case *c = y->c;
    struct ymap m, ans;
    struct yat a;
    TRY(get_map(y, root, "legacy", OPT, allowed, &m));
    c->compiler = 1;
    TRY(get_int(y, &m, "compiler", OPT, &c->compiler, &a));
    if (a.v && y->notes)
        fprintf(y->notes,
                "%s:%d:%d: note: the compiler choice (%d) is ignored: sphsolve is built with "
                "CMake (sph_options.h replaces SPHYSICS.mak)\n",
                y->name, a.line, a.col, c->compiler);
    TRY(get_map(y, &m, "answers", OPT, answer_keys, &ans));
    int box = c->geometry == GEOM_BOX, beach = c->geometry == GEOM_BEACH;
    TRY(read_answer(y, &ans, "wall", "walls", box, c->walls.n, &c->wall_answer));
    TRY(read_answer(y, &ans, "obstacle", "obstacles", box || beach, c->obstacles.n,
                    &c->obstacle_answer));
    TRY(read_answer(y, &ans, "wavemaker", "wavemakers", box || beach, c->wavemakers.n,
                    &c->wavemaker_answer));
    TRY(read_answer(y, &ans, "gate", "gates", box || beach, c->gates.n, &c->gate_answer));
    TRY(read_answer(y, &ans, "wedge", "a wedge", beach, (size_t)c->has_wedge, &c->wedge_answer));
    TRY(read_answer(y, &ans, "body", "bodies", box || beach, c->bodies.n, &c->body_answer));
    TRY(read_answer(y, &ans, "fill_flat", "fluid.flat", beach, (size_t)(c->fill_flat == 1),
                    &c->fill_flat));
    TRY(read_answer(y, &ans, "fill_slope", "fluid.slope", beach, (size_t)(c->fill_slope == 1),
                    &c->fill_slope));
    TRY(read_answer(y, &ans, "solitary_wave", "fluid.solitary_wave", beach,
                    (size_t)(c->add_wave == 1), &c->add_wave));
    TRY(finish(y, &ans));
    return finish(y, &m);
}

static enum sph_status read_case(struct yr *y, struct ynode *tree)
{
    static const char *const top[] = {"options", "domain", "walls",  "obstacles",
                                      "wavemakers", "gates", "wedge", "bodies",
                                      "fluid",   "time",   "legacy", "physics", NULL};
    struct sph_case *c = y->c;
    struct ymap root = {.n = tree, .line = tree->line, .col = tree->col};
    if (tree->kind != Y_MAP) {
        struct yat a = {.v = tree, .line = tree->line, .col = tree->col, .path = "case"};
        return bad(y, &a, "a mapping of case keys (options, domain, ...)");
    }
    TRY(keys(y, &root, top));
    TRY(read_options(y, &root));
    TRY(read_physics(y, &root));
    TRY(read_domain(y, &root));
    if (c->geometry == GEOM_EXTERNAL) {
        for (int k = 2; k < 9; k++)
            TRY(absent(y, &root, top[k], "with geometry box or beach"));
    } else {
        if (c->geometry == GEOM_BOX) {
            TRY(read_walls(y, &root));
            TRY(absent(y, &root, "wedge", "with geometry beach"));
        } else {
            TRY(absent(y, &root, "walls", "with geometry box"));
        }
        TRY(read_obstacles(y, &root));
        TRY(read_wavemakers(y, &root));
        TRY(read_gates(y, &root));
        if (c->geometry == GEOM_BEACH)
            TRY(read_wedge(y, &root));
        TRY(read_bodies(y, &root));
        TRY(read_fluid(y, &root));
    }
    TRY(read_time(y, &root));
    TRY(read_legacy(y, &root));
    return finish(y, &root);
}

enum sph_status case_read_yaml(const char *text, size_t len, const char *name,
                               struct sph_case *c, FILE *notes, FILE *warnings,
                               struct sph_err *err)
{
    case_init(c);
    snprintf(c->source, sizeof c->source, "%s", name);
    struct ybuild b = {.name = c->source, .text = text, .len = len, .err = err};
    if (!yaml_parser_initialize(&b.p))
        return sph_fail(err, SPH_EFAIL, "%s: out of memory", c->source);
    yaml_parser_set_input_string(&b.p, (const unsigned char *)text, len);
    struct ynode *tree = NULL;
    enum sph_status st = parse_tree(&b, &tree);
    yaml_parser_delete(&b.p);
    if (!st) {
        struct yr y = {.name = c->source, .c = c, .notes = notes, .warnings = warnings, .err = err};
        st = read_case(&y, tree);
    }
    node_free(tree);
    return st;
}
