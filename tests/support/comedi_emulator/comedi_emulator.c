/* hil_comedi_emulator: emulated Comedi boards for tests, as an LD_PRELOAD library. It answers
 * the kernel side of the Comedi ioctl interface (comedi.h) for the device paths named in the
 * description file given by HIL_COMEDI_EMULATOR, so an unmodified comedilib talks to it as to
 * /dev/comediN. Everything else passes through to libc. See README.md for the description
 * format and the model; emulator_state.h for the shared state a test reads and steers. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/time.h>
#include <time.h>
#include <unistd.h>
/* comedi.h needs _IOR & co. from sys/ioctl.h first. */
#include <comedi.h>

#include "emulator_state.h"

#define EMU_NAME "hil_comedi_emulator"
#define MAX_RANGES 16
#define MAX_DENIED 8
#define MAX_FDS 256
#define MAX_SAMPLES 65536       /* the kernel's cap on insn->n */
#define COMEDI_VERSION 0x00074c /* what the comedi core of current kernels reports (0.7.76) */
#define MAX_WAIT_NS 100000      /* INSN_WAIT's limit in the kernel */

/* ---- the real libc functions ---------------------------------------------------------- */

static void* real_sym(const char* name, const char* fallback, void** cache) {
    void* p = __atomic_load_n(cache, __ATOMIC_ACQUIRE);
    if (!p && !(p = dlsym(RTLD_NEXT, name)) && (!fallback || !(p = dlsym(RTLD_NEXT, fallback)))) {
        fprintf(stderr, EMU_NAME ": no %s in libc\n", name);
        abort();
    }
    __atomic_store_n(cache, p, __ATOMIC_RELEASE);
    return p;
}

/* real_NAME(): NAME as the next library (libc, or a sanitizer's interceptor) defines it. The
 * memcpy turns dlsym's object pointer into a function pointer without -Wpedantic's warning. */
#define DEFINE_REAL(name, fallback, ret, params)     \
    typedef ret(*name##_fn) params;                  \
    static name##_fn real_##name(void) {             \
        static void* cache;                          \
        void* p = real_sym(#name, fallback, &cache); \
        name##_fn f;                                 \
        memcpy(&f, &p, sizeof f);                    \
        return f;                                    \
    }
DEFINE_REAL(open, NULL, int, (const char*, int, ...))
DEFINE_REAL(open64, "open", int, (const char*, int, ...))
DEFINE_REAL(openat, NULL, int, (int, const char*, int, ...))
DEFINE_REAL(openat64, "openat", int, (int, const char*, int, ...))
DEFINE_REAL(close, NULL, int, (int))
DEFINE_REAL(ioctl, NULL, int, (int, unsigned long, ...))
DEFINE_REAL(fcntl, NULL, int, (int, int, ...))
DEFINE_REAL(fcntl64, "fcntl", int, (int, int, ...))
DEFINE_REAL(fstat, NULL, int, (int, struct stat*))
DEFINE_REAL(fstat64, "fstat", int, (int, struct stat64*))

/* ---- the boards as the description gives them (process-local, read-only after init) ---- */

struct emu_range {
    double lo, hi;
};

struct emu_input { /* where an input channel's volts come from */
    int wired;     /* 1: from the AO channel below */
    int src_dev, src_sub, src_chan;
    int has_line; /* 1: an `input` line set volts/noise */
    double volts, noise_v;
    uint64_t rng; /* noise generator state (guarded by the device's mutex) */
    int has_spare;
    double spare;
};

struct emu_subdev {
    int kind;   /* COMEDI_SUBD_AI, _AO, _DI, _DO, _DIO */
    int analog; /* AI or AO */
    int n_chan;
    lsampl_t maxdata;
    int n_ranges;
    struct emu_range ranges[MAX_RANGES];
    unsigned aref_mask; /* bit AREF_x */
    unsigned flags;     /* SDF_* */
    struct emu_input in[HIL_EMU_MAX_CHANNELS];
};

struct emu_device {
    char path[HIL_EMU_PATH_MAX];
    char driver[COMEDI_NAMELEN], board[COMEDI_NAMELEN];
    int denied;
    int n_sub;
    struct emu_subdev sub[HIL_EMU_MAX_SUBDEVICES];
    pthread_mutex_t mutex; /* one instruction (list) at a time, like the kernel's device mutex */
};

static struct {
    int active; /* HIL_COMEDI_EMULATOR was set */
    int broken; /* the description (or its state file) is unusable: owned opens give EINVAL */
    int trace;  /* HIL_COMEDI_EMULATOR_TRACE: one stderr line per ioctl */
    const char* file;
    char state_path[HIL_EMU_PATH_MAX];
    int n_dev;
    struct emu_device dev[HIL_EMU_MAX_DEVICES];
    int n_denied;
    char denied[MAX_DENIED][HIL_EMU_PATH_MAX]; /* `access` paths that are not devices */
    hil_emu_state* state;
} g;

static pthread_once_t g_once = PTHREAD_ONCE_INIT;
static __thread int t_busy; /* inside init: every interposed call passes straight through */

/* ---- open file table ------------------------------------------------------------------- */

struct emu_fd {
    int fd;         /* the real fd (a /dev/null) standing for the device */
    int dev;        /* index in g.dev */
    uint64_t token; /* the open file's identity for COMEDI_LOCK: pid << 32 | serial */
};

static struct emu_fd g_fds[MAX_FDS];
static int g_n_fds; /* read without the mutex for the pass-through fast path */
static uint32_t g_serial;
static pthread_mutex_t g_fd_mutex = PTHREAD_MUTEX_INITIALIZER;

static int fd_lookup(int fd, struct emu_fd* out) {
    if (fd < 0 || __atomic_load_n(&g_n_fds, __ATOMIC_ACQUIRE) == 0) return 0;
    int found = 0;
    pthread_mutex_lock(&g_fd_mutex);
    for (int i = 0; i < g_n_fds; ++i)
        if (g_fds[i].fd == fd) {
            *out = g_fds[i];
            found = 1;
            break;
        }
    pthread_mutex_unlock(&g_fd_mutex);
    return found;
}

static void fork_prepare(void) { pthread_mutex_lock(&g_fd_mutex); }
static void fork_release(void) { pthread_mutex_unlock(&g_fd_mutex); }

/* ---- description parsing ------------------------------------------------------------------ */

static int parse_error(int line, const char* fmt, ...) { /* returns 0: `return parse_error(...)` */
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, EMU_NAME ": %s:%d: ", g.file, line);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    g.broken = 1;
    return 0;
}

static int parse_long(const char* s, long lo, long hi, long* out) {
    char* end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (errno || end == s || *end || v < lo || v > hi) return 0;
    *out = v;
    return 1;
}

static int parse_double(const char* s, double* out) {
    char* end;
    errno = 0;
    double v = strtod(s, &end);
    if (errno || end == s || *end || !isfinite(v)) return 0;
    *out = v;
    return 1;
}

/* The value of tok when it is key=VALUE, else NULL. */
static const char* value_of(const char* tok, const char* key) {
    size_t n = strlen(key);
    return strncmp(tok, key, n) == 0 && tok[n] == '=' ? tok + n + 1 : NULL;
}

static int find_device(const char* path) {
    for (int d = 0; d < g.n_dev; ++d)
        if (strcmp(g.dev[d].path, path) == 0) return d;
    return -1;
}

static int check_path(int line, const char* path) {
    if (path[0] != '/') return parse_error(line, "path '%s' must be absolute", path);
    if (strlen(path) < HIL_EMU_PATH_MAX) return 1;
    return parse_error(line, "path '%s' is longer than %d bytes", path, HIL_EMU_PATH_MAX - 1);
}

static int parse_ranges(int line, const char* list, struct emu_subdev* s) {
    s->n_ranges = 0;
    for (const char* p = list; *p;) { /* LO:HI[,LO:HI...] */
        struct emu_range x;
        char *colon, *end = NULL;
        x.lo = strtod(p, &colon);
        x.hi = colon > p && *colon == ':' ? strtod(colon + 1, &end) : NAN;
        if (!(x.lo < x.hi) || colon == p || end == colon + 1 || (*end && *end != ',') ||
            fabs(x.lo) > 2000 || fabs(x.hi) > 2000)
            return parse_error(
                line, "bad range in ranges=%s (want LO:HI in volts, LO < HI, |V| <= 2000)", list);
        if (s->n_ranges == MAX_RANGES) return parse_error(line, "more than %d ranges", MAX_RANGES);
        s->ranges[s->n_ranges++] = x;
        p = *end ? end + 1 : end;
    }
    return s->n_ranges > 0 ? 1 : parse_error(line, "empty ranges=");
}

static int parse_arefs(int line, const char* list, unsigned* mask) {
    static const char* const names[] = {"ground", "common", "diff", "other"}; /* AREF_* order */
    *mask = 0;
    for (const char* p = list; *p; p += *p == ',') {
        size_t len = strcspn(p, ","), k = 0;
        while (k < 4 && (strlen(names[k]) != len || strncmp(p, names[k], len) != 0)) ++k;
        if (k == 4) return parse_error(line, "bad arefs=%s (ground, common, diff, other)", list);
        *mask |= 1u << k;
        p += len;
    }
    return *mask ? 1 : parse_error(line, "empty arefs=");
}

static const char* const kind_names[] = {[COMEDI_SUBD_AI] = "ai",
                                         [COMEDI_SUBD_AO] = "ao",
                                         [COMEDI_SUBD_DI] = "di",
                                         [COMEDI_SUBD_DO] = "do",
                                         [COMEDI_SUBD_DIO] = "dio"};

static int parse_subdevice(int line, char** tok, int n) {
    if (g.n_dev == 0) return parse_error(line, "subdevice before any device");
    struct emu_device* dev = &g.dev[g.n_dev - 1];
    if (dev->n_sub == HIL_EMU_MAX_SUBDEVICES)
        return parse_error(line, "more than %d subdevices on %s", HIL_EMU_MAX_SUBDEVICES,
                           dev->path);
    if (n < 2) return parse_error(line, "subdevice needs a kind (ai, ao, di, do, dio)");
    struct emu_subdev* s = &dev->sub[dev->n_sub];
    memset(s, 0, sizeof *s);
    for (int k = COMEDI_SUBD_AI; k <= COMEDI_SUBD_DIO; ++k)
        if (strcmp(tok[1], kind_names[k]) == 0) s->kind = k;
    if (!s->kind) return parse_error(line, "unknown subdevice kind '%s'", tok[1]);
    const int analog = s->analog = s->kind == COMEDI_SUBD_AI || s->kind == COMEDI_SUBD_AO;
    long bits = analog ? 16 : 1, channels = 0;
    s->ranges[0] = analog ? (struct emu_range){-10, 10} : (struct emu_range){0, 1};
    s->n_ranges = 1;
    s->aref_mask = analog ? 1u << AREF_GROUND : 0;
    for (int i = 2; i < n; ++i) {
        const char* v;
        long max = analog ? HIL_EMU_MAX_CHANNELS : 32; /* INSN_BITS covers 32 lines */
        if ((v = value_of(tok[i], "channels"))) {
            if (!parse_long(v, 1, max, &channels))
                return parse_error(line, "channels=%s: want 1..%ld", v, max);
        } else if (analog && (v = value_of(tok[i], "bits"))) {
            if (!parse_long(v, 1, 32, &bits)) return parse_error(line, "bits=%s: want 1..32", v);
        } else if (analog && (v = value_of(tok[i], "ranges"))) {
            if (!parse_ranges(line, v, s)) return 0;
        } else if (analog && (v = value_of(tok[i], "arefs"))) {
            if (!parse_arefs(line, v, &s->aref_mask)) return 0;
        } else {
            return parse_error(line, "unknown key in '%s' for a %s subdevice", tok[i], tok[1]);
        }
    }
    if (channels == 0) return parse_error(line, "subdevice needs channels=N");
    s->n_chan = (int)channels;
    s->maxdata = (lsampl_t)((1ull << bits) - 1);
    s->flags = (s->kind == COMEDI_SUBD_AO || s->kind == COMEDI_SUBD_DO ? 0 : SDF_READABLE) |
               (s->kind == COMEDI_SUBD_AI || s->kind == COMEDI_SUBD_DI ? 0 : SDF_WRITABLE) |
               (bits > 16 ? SDF_LSAMPL : 0);
    for (int k = 0; k < 4; ++k)
        if (s->aref_mask & (1u << k)) s->flags |= SDF_GROUND << k; /* GROUND..OTHER in order */
    for (int c = 0; c < s->n_chan; ++c) /* a default seed per channel: noises independent */
        s->in[c].rng = 0x9e3779b97f4a7c15ull ^
                       ((uint64_t)g.n_dev << 16 | (uint64_t)dev->n_sub << 8 | (uint64_t)c);
    dev->n_sub++;
    return 1;
}

/* DEV SUB CHAN at tok[0..2] -> device, subdevice, channel. SUB: a kind (its first subdevice of
 * that kind) or an index. */
static int parse_channel_ref(int line, char** tok, int* d, int* s, int* c) {
    long v;
    if ((*d = find_device(tok[0])) < 0) return parse_error(line, "no device %s above", tok[0]);
    struct emu_device* dev = &g.dev[*d];
    *s = -1;
    if (parse_long(tok[1], 0, dev->n_sub - 1, &v)) *s = (int)v;
    for (int i = 0; *s < 0 && i < dev->n_sub; ++i)
        if (strcmp(kind_names[dev->sub[i].kind], tok[1]) == 0) *s = i;
    if (*s < 0) return parse_error(line, "%s has no subdevice '%s'", tok[0], tok[1]);
    if (!parse_long(tok[2], 0, dev->sub[*s].n_chan - 1, &v))
        return parse_error(line, "%s %s has no channel '%s'", tok[0], tok[1], tok[2]);
    *c = (int)v;
    return 1;
}

static int parse_wire(int line, char** tok, int n) {
    int d0, s0, c0, d1, s1, c1;
    if (n != 8 || strcmp(tok[4], "->") != 0)
        return parse_error(line, "want: wire DEV SUB CHAN -> DEV SUB CHAN");
    if (!parse_channel_ref(line, tok + 1, &d0, &s0, &c0) ||
        !parse_channel_ref(line, tok + 5, &d1, &s1, &c1))
        return 0;
    if (g.dev[d0].sub[s0].kind != COMEDI_SUBD_AO || g.dev[d1].sub[s1].kind != COMEDI_SUBD_AI)
        return parse_error(line, "a wire goes from an ao channel to an ai channel");
    struct emu_input* in = &g.dev[d1].sub[s1].in[c1];
    if (in->wired || in->has_line)
        return parse_error(line, "%s ai %d already has a source", tok[5], c1);
    in->wired = 1;
    in->src_dev = d0, in->src_sub = s0, in->src_chan = c0;
    return 1;
}

static int parse_input(int line, char** tok, int n) {
    int d, s, c;
    if (n < 4) return parse_error(line, "want: input DEV SUB CHAN [volts=V] [noise_V=S] [seed=N]");
    if (!parse_channel_ref(line, tok + 1, &d, &s, &c)) return 0;
    int kind = g.dev[d].sub[s].kind;
    if (kind != COMEDI_SUBD_AI && kind != COMEDI_SUBD_DI && kind != COMEDI_SUBD_DIO)
        return parse_error(line, "input names an input channel (ai, di, dio)");
    struct emu_input* in = &g.dev[d].sub[s].in[c];
    if (in->wired || in->has_line)
        return parse_error(line, "%s %s %d already has a source", tok[1], tok[2], c);
    in->has_line = 1;
    for (int i = 4; i < n; ++i) {
        const char* v;
        long seed;
        if ((v = value_of(tok[i], "volts")) && parse_double(v, &in->volts)) continue;
        if ((v = value_of(tok[i], "noise_V")) && parse_double(v, &in->noise_v) && in->noise_v >= 0)
            continue;
        if ((v = value_of(tok[i], "seed")) && parse_long(v, 0, LONG_MAX, &seed)) {
            in->rng = (uint64_t)seed;
            continue;
        }
        return parse_error(line, "bad '%s' (volts=V, noise_V=S >= 0, seed=N)", tok[i]);
    }
    return 1;
}

static int parse_device(int line, char** tok, int n) {
    if (n < 2) return parse_error(line, "want: device PATH [driver=NAME] [board=NAME]");
    if (!check_path(line, tok[1])) return 0;
    if (find_device(tok[1]) >= 0) return parse_error(line, "device %s declared twice", tok[1]);
    if (g.n_dev == HIL_EMU_MAX_DEVICES)
        return parse_error(line, "more than %d devices", HIL_EMU_MAX_DEVICES);
    struct emu_device* dev = &g.dev[g.n_dev++]; /* owned from here on, even if the rest is bad */
    strcpy(dev->path, tok[1]);
    strcpy(dev->driver, "hil_emulator");
    strcpy(dev->board, "hil_emulator");
    pthread_mutex_init(&dev->mutex, NULL);
    for (int i = 2; i < n; ++i) {
        const char *v = value_of(tok[i], "driver"), *b = value_of(tok[i], "board");
        char* dst = v ? dev->driver : b ? dev->board : NULL;
        if (!dst) return parse_error(line, "bad '%s' (driver=NAME, board=NAME)", tok[i]);
        v = v ? v : b;
        if (strlen(v) == 0 || strlen(v) >= COMEDI_NAMELEN)
            return parse_error(line, "'%s': a name has 1..%d characters", tok[i],
                               COMEDI_NAMELEN - 1);
        strcpy(dst, v);
    }
    return 1;
}

static int parse_access(int line, char** tok, int n) {
    if (n != 3 || strcmp(tok[2], "denied") != 0)
        return parse_error(line, "want: access PATH denied");
    if (!check_path(line, tok[1])) return 0;
    int d = find_device(tok[1]);
    if (d >= 0) {
        g.dev[d].denied = 1;
    } else if (g.n_denied == MAX_DENIED) {
        return parse_error(line, "more than %d access lines", MAX_DENIED);
    } else {
        strcpy(g.denied[g.n_denied++], tok[1]);
    }
    return 1;
}

static int parse_state(int line, char** tok, int n) {
    if (n != 2) return parse_error(line, "want: state PATH");
    if (g.state_path[0]) return parse_error(line, "a second state line");
    if (!check_path(line, tok[1])) return 0;
    strcpy(g.state_path, tok[1]);
    return 1;
}

static void parse_description(void) {
    static const struct {
        const char* word;
        int (*parse)(int line, char** tok, int n);
    } statements[] = {{"state", parse_state},         {"device", parse_device},
                      {"subdevice", parse_subdevice}, {"wire", parse_wire},
                      {"input", parse_input},         {"access", parse_access}};
    FILE* f = fopen(g.file, "re");
    if (!f) {
        fprintf(stderr, EMU_NAME ": cannot read description %s: %s\n", g.file, strerror(errno));
        g.broken = 1;
        return;
    }
    char buf[4096];
    for (int line = 1; fgets(buf, sizeof buf, f); ++line) {
        if (!strchr(buf, '\n') && !feof(f)) { /* the rest of it then reads as more bad lines */
            parse_error(line, "line longer than %zu bytes", sizeof buf - 2);
            continue;
        }
        char *tok[24], *hash = strchr(buf, '#');
        if (hash) *hash = 0;
        int n = 0;
        char *save, *t = strtok_r(buf, " \t\r\n", &save);
        for (; t && n < 24; t = strtok_r(NULL, " \t\r\n", &save)) tok[n++] = t;
        if (t) parse_error(line, "more than 24 words");
        if (n == 0 || t) continue;
        size_t k = 0, n_statements = sizeof statements / sizeof statements[0];
        while (k < n_statements && strcmp(tok[0], statements[k].word) != 0) ++k;
        if (k < n_statements)
            statements[k].parse(line, tok, n);
        else
            parse_error(line,
                        "unknown statement '%s' (state, device, subdevice, wire, input, access)",
                        tok[0]);
    }
    fclose(f);
    for (int d = 0; d < g.n_dev && !g.broken; ++d)
        if (g.dev[d].n_sub == 0) {
            fprintf(stderr, EMU_NAME ": %s: device %s has no subdevice\n", g.file, g.dev[d].path);
            g.broken = 1;
        }
}

/* ---- the shared state ------------------------------------------------------------------ */

static int map_state(void) {
    char err[512];
    if (g.state_path[0]) {
        g.state = hil_emu_state_map(g.state_path, 1, err, sizeof err);
    } else { /* no state line: private to this process (and its forks) */
        void* p = mmap(NULL, sizeof(hil_emu_state), PROT_READ | PROT_WRITE,
                       MAP_SHARED | MAP_ANONYMOUS, -1, 0);
        g.state = p == MAP_FAILED ? NULL : (hil_emu_state*)p;
        if (g.state) hil_emu_state_init(g.state);
        snprintf(err, sizeof err, "cannot map an anonymous state: %s", strerror(errno));
    }
    if (!g.state) {
        fprintf(stderr, EMU_NAME ": %s: %s\n", g.file, err);
        return 0;
    }
    /* The first emulator records the device paths; later ones check they agree. */
    hil_emu_state* s = g.state;
    uint32_t expected = 0;
    if (__atomic_compare_exchange_n(&s->paths_state, &expected, 1, 0, __ATOMIC_ACQ_REL,
                                    __ATOMIC_ACQUIRE)) {
        for (int d = 0; d < g.n_dev; ++d) strcpy(s->devices[d].path, g.dev[d].path);
        hil_emu_store_u32(&s->n_devices, (uint32_t)g.n_dev);
        hil_emu_store_u32(&s->paths_state, 2);
        return 1;
    }
    for (int i = 0; i < 2000 && hil_emu_load_u32(&s->paths_state) != 2; ++i)
        nanosleep(&(struct timespec){0, 1000000}, NULL);
    int same = hil_emu_load_u32(&s->paths_state) == 2 &&
               hil_emu_load_u32(&s->n_devices) == (uint32_t)g.n_dev;
    for (int d = 0; same && d < g.n_dev; ++d) same = strcmp(s->devices[d].path, g.dev[d].path) == 0;
    if (!same) {
        fprintf(stderr, EMU_NAME ": %s: state file %s was made for other devices: delete it\n",
                g.file, g.state_path);
        return 0;
    }
    return 1;
}

static void emu_init(void) {
    t_busy = 1; /* our own fopen/open/close go to libc */
    g.file = getenv("HIL_COMEDI_EMULATOR");
    if (g.file && *g.file) {
        g.active = 1;
        const char* t = getenv("HIL_COMEDI_EMULATOR_TRACE");
        g.trace = t && *t && strcmp(t, "0") != 0;
        pthread_atfork(fork_prepare, fork_release, fork_release);
        parse_description();
        if (!g.broken && !map_state()) g.broken = 1;
    }
    t_busy = 0;
}

/* ---- the model ------------------------------------------------------------------------- */

static uint64_t splitmix64(uint64_t* x) {
    uint64_t z = (*x += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

static double gaussian(struct emu_input* in) { /* Box-Muller, the second value kept */
    if (in->has_spare) {
        in->has_spare = 0;
        return in->spare;
    }
    double u1 = ((double)(splitmix64(&in->rng) >> 11) + 1.0) / 9007199254740993.0; /* (0,1] */
    double u2 = (double)(splitmix64(&in->rng) >> 11) / 9007199254740992.0;
    double r = sqrt(-2.0 * log(u1));
    in->spare = r * sin(2.0 * M_PI * u2);
    in->has_spare = 1;
    return r * cos(2.0 * M_PI * u2);
}

/* Like a converter: clip to the range, then the nearest code. */
static lsampl_t volts_to_code(const struct emu_range* r, lsampl_t maxdata, double v) {
    if (isnan(v) || v < r->lo) v = r->lo;
    if (v > r->hi) v = r->hi;
    double x = nearbyint((v - r->lo) / (r->hi - r->lo) * (double)maxdata);
    return x <= 0 ? 0 : x >= (double)maxdata ? maxdata : (lsampl_t)x;
}

static double code_to_volts(const struct emu_range* r, lsampl_t maxdata, lsampl_t raw) {
    return r->lo + (double)raw * (r->hi - r->lo) / (double)maxdata;
}

/* An input's source in volts: the test's override, else its wire, else its `input` line (or
 * 0 V); plus the line's noise. */
static double source_volts(int d, int s, int c) {
    hil_emu_channel* ch = &g.state->devices[d].channels[s][c];
    struct emu_input* in = &g.dev[d].sub[s].in[c];
    double v = in->volts;
    if (hil_emu_load_u32(&ch->source_override))
        v = hil_emu_load_double(&ch->source_volts);
    else if (in->wired)
        v = hil_emu_load_double(
            &g.state->devices[in->src_dev].channels[in->src_sub][in->src_chan].last_volts);
    if (in->noise_v > 0) v += in->noise_v * gaussian(in);
    return v;
}

static lsampl_t digital_level(int d, int s, int c) {
    hil_emu_channel* ch = &g.state->devices[d].channels[s][c];
    int kind = g.dev[d].sub[s].kind;
    int is_input =
        kind == COMEDI_SUBD_DI || (kind == COMEDI_SUBD_DIO && !hil_emu_load_u32(&ch->dio_output));
    struct emu_input* in = &g.dev[d].sub[s].in[c];
    if (is_input && (hil_emu_load_u32(&ch->source_override) || in->has_line))
        return source_volts(d, s, c) >= 0.5;
    return hil_emu_load_u32(&ch->last_raw) & 1u;
}

static int pid_alive(uint64_t owner) {
    int saved = errno;
    int alive = kill((pid_t)(owner >> 32), 0) == 0 || errno != ESRCH;
    errno = saved;
    return alive;
}

/* 0 when `token` may use subdevice s: unlocked, locked by itself, or by a process now gone. */
static int lock_check(hil_emu_device* ds, int s, uint64_t token) {
    uint64_t owner = hil_emu_load_u64(&ds->lock_owner[s]);
    if (owner == 0 || owner == token) return 0;
    if (pid_alive(owner)) return -EACCES;
    __atomic_compare_exchange_n(&ds->lock_owner[s], &owner, 0, 0, __ATOMIC_ACQ_REL,
                                __ATOMIC_ACQUIRE);
    return 0;
}

/* One instruction, as the comedi core and a simple driver do it: returns n or -errno. Called
 * with the device's mutex held. */
static int run_insn(const struct emu_fd* f, comedi_insn* insn) {
    const int d = f->dev;
    hil_emu_device* ds = &g.state->devices[d];
    lsampl_t* data = insn->data;
    const unsigned n = insn->n;
    if (n > MAX_SAMPLES) return -EINVAL;
    if (n > 0 && !data) return -EFAULT;
    if (insn->insn == INSN_GTOD) {
        if (n != 2) return -EINVAL;
        struct timeval tv;
        gettimeofday(&tv, NULL);
        data[0] = (lsampl_t)tv.tv_sec, data[1] = (lsampl_t)tv.tv_usec;
        goto done;
    }
    if (insn->insn == INSN_WAIT) {
        if (n != 1 || data[0] >= MAX_WAIT_NS) return -EINVAL;
        nanosleep(&(struct timespec){0, (long)data[0]}, NULL);
        goto done;
    }
    if (insn->insn & INSN_MASK_SPECIAL) return -EINVAL; /* INSN_INTTRIG: no commands here */
    if (insn->subdev >= (unsigned)g.dev[d].n_sub) return -EINVAL;
    const int s = (int)insn->subdev;
    const struct emu_subdev* sub = &g.dev[d].sub[s];
    const unsigned chan = CR_CHAN(insn->chanspec), rng = CR_RANGE(insn->chanspec);
    if (chan >= (unsigned)sub->n_chan || rng >= (unsigned)sub->n_ranges) return -EINVAL;
    int err = lock_check(ds, s, f->token);
    if (err) return err;
    hil_emu_channel* ch = &ds->channels[s][chan];
    const int analog = sub->analog;
    const struct emu_range* range = &sub->ranges[rng];
    if (analog && (insn->insn == INSN_READ || insn->insn == INSN_WRITE) &&
        !(sub->aref_mask & (1u << CR_AREF(insn->chanspec))))
        return -EINVAL;
    switch (insn->insn) {
        case INSN_READ:
            for (unsigned i = 0; i < n; ++i) {
                if (sub->kind == COMEDI_SUBD_AI)
                    data[i] = volts_to_code(range, sub->maxdata, source_volts(d, s, (int)chan));
                else if (sub->kind == COMEDI_SUBD_AO) /* readback; unwritten: the power-up 0 V */
                    data[i] = hil_emu_load_u64(&ch->write_count)
                                  ? hil_emu_load_u32(&ch->last_raw)
                                  : volts_to_code(range, sub->maxdata, 0.0);
                else
                    data[i] = digital_level(d, s, (int)chan);
            }
            __atomic_fetch_add(&ch->read_count, n, __ATOMIC_RELAXED);
            __atomic_fetch_add(&ds->read_samples, n, __ATOMIC_RELAXED);
            break;
        case INSN_WRITE:
            if (!(sub->flags & SDF_WRITABLE)) return -EINVAL;
            for (unsigned i = 0; i < n; ++i)
                if (data[i] > sub->maxdata) return -EINVAL; /* the core refuses bad data first */
            for (unsigned i = 0; i < n; ++i) {
                if (analog)
                    hil_emu_store_double(&ch->last_volts,
                                         code_to_volts(range, sub->maxdata, data[i]));
                hil_emu_store_u32(&ch->last_raw, data[i]);
            }
            __atomic_fetch_add(&ch->write_count, n, __ATOMIC_RELAXED);
            __atomic_fetch_add(&ds->write_samples, n, __ATOMIC_RELAXED);
            break;
        case INSN_BITS: { /* data[0] mask of lines to write, data[1] their levels; back: all */
            if (analog || n != 2) return -EINVAL;
            lsampl_t levels = 0;
            for (int c = 0; c < sub->n_chan; ++c) {
                hil_emu_channel* line = &ds->channels[s][c];
                if ((sub->flags & SDF_WRITABLE) && (data[0] >> c & 1u)) {
                    hil_emu_store_u32(&line->last_raw, data[1] >> c & 1u);
                    __atomic_fetch_add(&line->write_count, 1, __ATOMIC_RELAXED);
                }
                levels |= digital_level(d, s, c) << c;
            }
            data[1] = levels;
            break;
        }
        case INSN_CONFIG:
            if (sub->kind != COMEDI_SUBD_DIO || n < 1) return -EINVAL;
            if ((data[0] == INSN_CONFIG_DIO_INPUT || data[0] == INSN_CONFIG_DIO_OUTPUT) && n == 1)
                hil_emu_store_u32(&ch->dio_output, data[0] == INSN_CONFIG_DIO_OUTPUT);
            else if (data[0] == INSN_CONFIG_DIO_QUERY && n == 2)
                data[1] = hil_emu_load_u32(&ch->dio_output) ? COMEDI_OUTPUT : COMEDI_INPUT;
            else
                return -EINVAL;
            break;
        default:
            return -EINVAL;
    }
done:
    __atomic_fetch_add(&ds->insn_count, 1, __ATOMIC_RELAXED);
    return (int)n;
}

static int do_insnlist(const struct emu_fd* f, comedi_insnlist* list) {
    hil_emu_device* ds = &g.state->devices[f->dev];
    if (!list || (list->n_insns && !list->insns)) return -EFAULT;
    int ret = (int)list->n_insns;
    pthread_mutex_lock(&g.dev[f->dev].mutex);
    int fail = hil_emu_load_i32(&ds->fail_insnlist_errno);
    if (fail) { /* the test's control: count down, then fail until cleared */
        uint32_t left = hil_emu_load_u32(&ds->fail_after_insnlists);
        while (left > 0 && !__atomic_compare_exchange_n(&ds->fail_after_insnlists, &left, left - 1,
                                                        0, __ATOMIC_ACQ_REL, __ATOMIC_ACQUIRE)) {
        }
        if (left == 0) ret = -fail;
    }
    for (unsigned i = 0; ret >= 0 && i < list->n_insns; ++i) {
        int r = run_insn(f, &list->insns[i]);
        if (r < 0) ret = r; /* like the kernel: what ran stays done, the call fails */
    }
    pthread_mutex_unlock(&g.dev[f->dev].mutex);
    __atomic_fetch_add(ret < 0 ? &ds->insnlist_failures : &ds->insnlist_count, 1, __ATOMIC_RELAXED);
    return ret;
}

/* ---- the ioctls -------------------------------------------------------------------------- */

static unsigned range_type(int s, int chan, const struct emu_subdev* sub) {
    return ((unsigned)s << 24) | ((unsigned)chan << 16) | (unsigned)sub->n_ranges;
}

static const char* ioctl_name(unsigned long req) { /* for the trace: comedi.h's names */
    static const char* const names[] = {"DEVCONFIG", "DEVINFO",  "SUBDINFO", "CHANINFO",  "4",
                                        "LOCK",      "UNLOCK",   "CANCEL",   "RANGEINFO", "CMD",
                                        "CMDTEST",   "INSNLIST", "INSN",     "BUFCONFIG", "BUFINFO",
                                        "POLL",      "SETRSUBD", "SETWSUBD"};
    return _IOC_TYPE(req) == CIO && _IOC_NR(req) < 18 ? names[_IOC_NR(req)] : "(not comedi)";
}

/* Returns the ioctl's value, or -errno. */
static int emu_ioctl(const struct emu_fd* f, unsigned long req, void* argp) {
    struct emu_device* dev = &g.dev[f->dev];
    hil_emu_device* ds = &g.state->devices[f->dev];
    const unsigned arg = (unsigned)(uintptr_t)argp; /* the subdevice, for LOCK and the like */
    switch (req) {
        case COMEDI_DEVINFO: {
            comedi_devinfo* di = argp;
            if (!di) return -EFAULT;
            *di =
                (comedi_devinfo){.version_code = COMEDI_VERSION, .n_subdevs = (unsigned)dev->n_sub};
            memcpy(di->driver_name, dev->driver, sizeof di->driver_name);
            memcpy(di->board_name, dev->board, sizeof di->board_name);
            di->read_subdevice = di->write_subdevice = -1; /* no streaming subdevice */
            return 0;
        }
        case COMEDI_SUBDINFO: {
            comedi_subdinfo* si = argp;
            if (!si) return -EFAULT;
            for (int s = 0; s < dev->n_sub; ++s) {
                const struct emu_subdev* sub = &dev->sub[s];
                uint64_t owner = hil_emu_load_u64(&ds->lock_owner[s]);
                unsigned lock = !owner              ? 0
                                : owner == f->token ? SDF_LOCKED | SDF_LOCK_OWNER
                                : pid_alive(owner)  ? SDF_LOCKED
                                                    : 0;
                si[s] = (comedi_subdinfo){
                    .type = (unsigned)sub->kind,
                    .n_chan = (unsigned)sub->n_chan,
                    .subd_flags = sub->flags | lock,
                    .timer_type = 5,
                    .len_chanlist = 1,
                    .maxdata = sub->maxdata,
                    .range_type = range_type(s, 0, sub),
                    .insn_bits_support = sub->analog ? COMEDI_UNSUPPORTED : COMEDI_SUPPORTED};
            }
            return 0;
        }
        case COMEDI_CHANINFO: { /* nothing is per channel here, but fill what is asked */
            comedi_chaninfo* ci = argp;
            if (!ci) return -EFAULT;
            if (ci->subdev >= (unsigned)dev->n_sub) return -EINVAL;
            const struct emu_subdev* sub = &dev->sub[ci->subdev];
            for (int c = 0; c < sub->n_chan; ++c) {
                if (ci->maxdata_list) ci->maxdata_list[c] = sub->maxdata;
                if (ci->flaglist) ci->flaglist[c] = 0;
                if (ci->rangelist) ci->rangelist[c] = range_type((int)ci->subdev, c, sub);
            }
            return 0;
        }
        case COMEDI_RANGEINFO: { /* range_type: subdevice 27:24, channel 23:16, length 15:0 */
            comedi_rangeinfo* ri = argp;
            if (!ri) return -EFAULT;
            unsigned s = (ri->range_type >> 24) & 0xf, c = (ri->range_type >> 16) & 0xff;
            if (s >= (unsigned)dev->n_sub || c >= (unsigned)dev->sub[s].n_chan) return -EINVAL;
            const struct emu_subdev* sub = &dev->sub[s];
            if (RANGE_LENGTH(ri->range_type) != (unsigned)sub->n_ranges) return -EINVAL;
            if (!ri->range_ptr) return -EFAULT;
            comedi_krange* kr = ri->range_ptr;
            for (int r = 0; r < sub->n_ranges; ++r) {
                kr[r].min = (int)lround(sub->ranges[r].lo * 1e6);
                kr[r].max = (int)lround(sub->ranges[r].hi * 1e6);
                kr[r].flags = UNIT_volt;
            }
            return 0;
        }
        case COMEDI_INSN: {
            comedi_insn* insn = argp;
            if (!insn) return -EFAULT;
            pthread_mutex_lock(&dev->mutex);
            int r = run_insn(f, insn);
            pthread_mutex_unlock(&dev->mutex);
            return r;
        }
        case COMEDI_INSNLIST:
            return do_insnlist(f, argp);
        case COMEDI_LOCK: {
            if (arg >= (unsigned)dev->n_sub) return -EINVAL;
            uint64_t owner = 0;
            while (!__atomic_compare_exchange_n(&ds->lock_owner[arg], &owner, f->token, 0,
                                                __ATOMIC_ACQ_REL, __ATOMIC_ACQUIRE))
                if (owner == f->token || pid_alive(owner)) return -EBUSY; /* else: take it over */
            return 0;
        }
        case COMEDI_UNLOCK: {
            if (arg >= (unsigned)dev->n_sub) return -EINVAL;
            uint64_t owner = hil_emu_load_u64(&ds->lock_owner[arg]);
            if (owner && owner != f->token && pid_alive(owner)) return -EACCES;
            if (owner)
                __atomic_compare_exchange_n(&ds->lock_owner[arg], &owner, 0, 0, __ATOMIC_ACQ_REL,
                                            __ATOMIC_ACQUIRE);
            return 0;
        }
        case COMEDI_BUFCONFIG: { /* no streaming: sizes 0, as the kernel gives then */
            comedi_bufconfig* bc = argp;
            if (!bc) return -EFAULT;
            if (bc->subdevice >= (unsigned)dev->n_sub) return -EINVAL;
            bc->maximum_size = bc->size = 0;
            return 0;
        }
        case COMEDI_CMD:
        case COMEDI_CMDTEST:
            return -EIO; /* the kernel's answer for a subdevice without commands */
        case COMEDI_CANCEL:
        case COMEDI_POLL:
        case COMEDI_SETRSUBD:
        case COMEDI_SETWSUBD:
        case COMEDI_BUFINFO:
            return -EINVAL; /* each needs a streaming subdevice */
        case COMEDI_DEVCONFIG:
            return -EPERM; /* an emulated board cannot be reconfigured */
        default:
            return -ENOTTY;
    }
}

/* ---- the interposed libc functions -------------------------------------------------------- */

/* 1 when path is ours (then *result is the fd, or -1 with errno set); 0: not ours. */
static int emu_open(const char* path, int flags, int* result) {
    if (t_busy || !path) return 0;
    pthread_once(&g_once, emu_init);
    if (!g.active || path[0] != '/') return 0;
    int d = find_device(path), denied = d >= 0 && g.dev[d].denied;
    for (int i = 0; d < 0 && !denied && i < g.n_denied; ++i)
        denied = strcmp(g.denied[i], path) == 0;
    if (d < 0 && !denied) return 0;
    int err = g.broken ? EINVAL
              : denied ? EACCES
                       : hil_emu_load_i32(&g.state->devices[d].fail_open_errno);
    int fd = -1;
    if (!err && (fd = real_open()("/dev/null", O_RDWR | (flags & (O_CLOEXEC | O_NONBLOCK)))) < 0)
        err = errno;
    if (!err) {
        pthread_mutex_lock(&g_fd_mutex);
        if (g_n_fds < MAX_FDS) {
            uint64_t token = (uint64_t)getpid() << 32 | ++g_serial;
            g_fds[g_n_fds] = (struct emu_fd){fd, d, token};
            __atomic_store_n(&g_n_fds, g_n_fds + 1, __ATOMIC_RELEASE);
        } else {
            err = EMFILE;
        }
        pthread_mutex_unlock(&g_fd_mutex);
        if (err) real_close()(fd), fd = -1;
    }
    if (g.trace)
        fprintf(stderr, EMU_NAME ": open %s -> %d %s\n", path, fd, err ? strerror(err) : "");
    if (!err) __atomic_fetch_add(&g.state->devices[d].open_count, 1, __ATOMIC_RELAXED);
    errno = err ? err : errno;
    *result = err ? -1 : fd;
    return 1;
}

static int open_mode_needed(int flags) {
    return (flags & O_CREAT) || (flags & O_TMPFILE) == O_TMPFILE;
}

/* open and its variants: the emulator's when the path is ours, else libc's (with the mode only
 * when the flags say there is one). */
#define WRAP_OPEN(name, params, args)                              \
    int name params {                                              \
        mode_t mode = 0;                                           \
        if (open_mode_needed(flags)) {                             \
            va_list ap;                                            \
            va_start(ap, flags);                                   \
            mode = (mode_t)va_arg(ap, int);                        \
            va_end(ap);                                            \
        }                                                          \
        int r;                                                     \
        return emu_open(path, flags, &r) ? r : real_##name() args; \
    }
WRAP_OPEN(open, (const char* path, int flags, ...), (path, flags, mode))
WRAP_OPEN(open64, (const char* path, int flags, ...), (path, flags, mode))
WRAP_OPEN(openat, (int dirfd, const char* path, int flags, ...), (dirfd, path, flags, mode))
WRAP_OPEN(openat64, (int dirfd, const char* path, int flags, ...), (dirfd, path, flags, mode))

/* The _FORTIFY_SOURCE entry points (no mode: they serve calls without O_CREAT). */
#define WRAP_OPEN_2(name, real, params, args)                      \
    int name params {                                              \
        int r;                                                     \
        return emu_open(path, flags, &r) ? r : real_##real() args; \
    }
WRAP_OPEN_2(__open_2, open, (const char* path, int flags), (path, flags))
WRAP_OPEN_2(__open64_2, open64, (const char* path, int flags), (path, flags))
WRAP_OPEN_2(__openat_2, openat, (int dirfd, const char* path, int flags), (dirfd, path, flags))
WRAP_OPEN_2(__openat64_2, openat64, (int dirfd, const char* path, int flags), (dirfd, path, flags))

int close(int fd) {
    if (!t_busy && fd >= 0 && __atomic_load_n(&g_n_fds, __ATOMIC_ACQUIRE) > 0) {
        struct emu_fd f = {-1, -1, 0};
        pthread_mutex_lock(&g_fd_mutex); /* out of the table before the number can be reused */
        for (int i = 0; i < g_n_fds; ++i)
            if (g_fds[i].fd == fd) {
                f = g_fds[i];
                g_fds[i] = g_fds[g_n_fds - 1];
                __atomic_store_n(&g_n_fds, g_n_fds - 1, __ATOMIC_RELEASE);
                break;
            }
        pthread_mutex_unlock(&g_fd_mutex);
        if (f.fd >= 0) { /* the kernel drops the file's locks when it is released */
            hil_emu_device* ds = &g.state->devices[f.dev];
            for (int s = 0; s < HIL_EMU_MAX_SUBDEVICES; ++s) {
                uint64_t owner = f.token;
                __atomic_compare_exchange_n(&ds->lock_owner[s], &owner, 0, 0, __ATOMIC_ACQ_REL,
                                            __ATOMIC_ACQUIRE);
            }
            if (g.trace) fprintf(stderr, EMU_NAME ": close %d (%s)\n", fd, g.dev[f.dev].path);
        }
    }
    return real_close()(fd);
}

int ioctl(int fd, unsigned long req, ...) {
    va_list ap;
    va_start(ap, req);
    void* arg = va_arg(ap, void*);
    va_end(ap);
    struct emu_fd f;
    if (t_busy || !fd_lookup(fd, &f)) return real_ioctl()(fd, req, arg);
    req &= 0xffffffffu; /* the kernel's cmd is 32 bits; comedilib passes an int, sign-extended */
    int r = emu_ioctl(&f, req, arg);
    if (g.trace)
        fprintf(stderr, EMU_NAME ": ioctl %d %s -> %d %s\n", fd, ioctl_name(req), r < 0 ? -1 : r,
                r < 0 ? strerror(-r) : "");
    if (r >= 0) return r;
    errno = -r;
    return -1;
}

/* fcntl on a device fd acts on its /dev/null (flags, FD_CLOEXEC); a dup would not be a device. */
static int emu_fcntl_refused(int fd, int cmd) {
    struct emu_fd f;
    if ((cmd != F_DUPFD && cmd != F_DUPFD_CLOEXEC) || t_busy || !fd_lookup(fd, &f)) return 0;
    errno = EINVAL;
    return 1;
}

#define WRAP_FCNTL(name)                                                      \
    int name(int fd, int cmd, ...) {                                          \
        va_list ap;                                                           \
        va_start(ap, cmd);                                                    \
        void* arg = va_arg(ap, void*);                                        \
        va_end(ap);                                                           \
        return emu_fcntl_refused(fd, cmd) ? -1 : real_##name()(fd, cmd, arg); \
    }
WRAP_FCNTL(fcntl)
WRAP_FCNTL(fcntl64)

/* A device fd looks like the char device /dev/comediN (major 98, minor = device index). */
#define WRAP_FSTAT(name, type)                                    \
    int name(int fd, type* st) {                                  \
        struct emu_fd f;                                          \
        int r = real_##name()(fd, st);                            \
        if (r == 0 && !t_busy && fd_lookup(fd, &f)) {             \
            st->st_mode = S_IFCHR | 0660;                         \
            st->st_rdev = makedev(COMEDI_MAJOR, (unsigned)f.dev); \
            st->st_size = 0;                                      \
        }                                                         \
        return r;                                                 \
    }
WRAP_FSTAT(fstat, struct stat)
WRAP_FSTAT(fstat64, struct stat64)
