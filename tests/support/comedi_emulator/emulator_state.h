/* The shared state of the emulated Comedi boards (comedi_emulator.c): one file, mmap'd
 * MAP_SHARED by every process whose HIL_COMEDI_EMULATOR names the same description, so a test
 * sees what the program under test wrote and steers what it reads. Plain C, fixed-size types,
 * includable from C and C++. Fields that cross processes are read and written with the
 * __atomic builtins (the hil_emu_load_* / hil_emu_store_* helpers below).
 *
 * Indexing: devices[d] is the d-th `device` line of the description (0-based, in file order);
 * channels[s][c] is channel c of the s-th `subdevice` line of that device. Every channel of every
 * subdevice has a slot; which fields mean something depends on the subdevice's kind (see
 * hil_emu_channel). hil_emu_find_device() finds d by the device's path. */
#ifndef HIL_COMEDI_EMULATOR_STATE_H
#define HIL_COMEDI_EMULATOR_STATE_H

#include <errno.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <sys/file.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#ifdef __cplusplus
extern "C" {
#endif

#define HIL_EMU_MAGIC 0x31454d4f434c4948ull /* "HILCOME1" little-endian */
#define HIL_EMU_VERSION 1u
#define HIL_EMU_MAX_DEVICES 8
#define HIL_EMU_MAX_SUBDEVICES 8
#define HIL_EMU_MAX_CHANNELS 64
#define HIL_EMU_PATH_MAX 256

/* One channel of one subdevice (48 bytes). */
typedef struct hil_emu_channel {
    double last_volts;        /* AO: volts of last_raw in the range it was written with */
    double source_volts;      /* AI/DIO input, test control: used while source_override != 0 */
    uint64_t write_count;     /* AO/DIO: samples written to this channel */
    uint64_t read_count;      /* samples read from this channel */
    uint32_t last_raw;        /* AO: last raw written; DIO: the line's latched level (0/1) */
    uint32_t source_override; /* test control: nonzero = source_volts replaces the input's
                                 source (its wire or `input` line; the line's noise still adds) */
    uint32_t dio_output;      /* DIO: 1 after INSN_CONFIG_DIO_OUTPUT, 0 after _INPUT */
    uint32_t reserved0;
} hil_emu_channel;

/* One device (board). Counters count successful work only. */
typedef struct hil_emu_device {
    char path[HIL_EMU_PATH_MAX]; /* its `device` path, written by the first emulator to map
                                    the file (empty until then) */
    uint64_t insnlist_count;     /* COMEDI_INSNLIST ioctls completed */
    uint64_t insnlist_failures;  /* COMEDI_INSNLIST ioctls that returned -1 */
    uint64_t insn_count;         /* instructions executed (in lists and by COMEDI_INSN) */
    uint64_t read_samples;       /* INSN_READ samples, all subdevices */
    uint64_t write_samples;      /* INSN_WRITE samples, all subdevices */
    uint64_t open_count;         /* successful opens of the device */
    /* Test control: while fail_insnlist_errno != 0, the next fail_after_insnlists insnlists
     * still succeed (each one counts it down) and every one after them fails with -1 and that
     * errno, until the test sets fail_insnlist_errno back to 0. Set fail_after_insnlists
     * first, then the errno (the errno arms it). */
    int32_t fail_insnlist_errno;
    uint32_t fail_after_insnlists;
    int32_t fail_open_errno; /* test control: nonzero = open of the device fails so */
    uint32_t reserved0;
    uint64_t lock_owner[HIL_EMU_MAX_SUBDEVICES]; /* COMEDI_LOCK owner: pid << 32 | open id */
    uint64_t reserved1[4];
    hil_emu_channel channels[HIL_EMU_MAX_SUBDEVICES][HIL_EMU_MAX_CHANNELS];
} hil_emu_device;

/* The whole file. */
typedef struct hil_emu_state {
    uint64_t magic;       /* HIL_EMU_MAGIC */
    uint32_t version;     /* HIL_EMU_VERSION */
    uint32_t layout_size; /* sizeof(hil_emu_state): the file's exact size */
    uint32_t max_devices; /* HIL_EMU_MAX_DEVICES, _SUBDEVICES, _CHANNELS of the writer */
    uint32_t max_subdevices;
    uint32_t max_channels;
    uint32_t paths_state; /* 0 no paths yet, 1 being written, 2 written */
    uint32_t n_devices;   /* devices whose path is recorded */
    uint32_t reserved0;
    uint64_t reserved1[6];
    hil_emu_device devices[HIL_EMU_MAX_DEVICES];
} hil_emu_state;

/* Atomic accessors (gcc/clang builtins: same code from C and C++). */
static inline uint64_t hil_emu_load_u64(const uint64_t* p) {
    return __atomic_load_n(p, __ATOMIC_ACQUIRE);
}
static inline void hil_emu_store_u64(uint64_t* p, uint64_t v) {
    __atomic_store_n(p, v, __ATOMIC_RELEASE);
}
static inline uint32_t hil_emu_load_u32(const uint32_t* p) {
    return __atomic_load_n(p, __ATOMIC_ACQUIRE);
}
static inline void hil_emu_store_u32(uint32_t* p, uint32_t v) {
    __atomic_store_n(p, v, __ATOMIC_RELEASE);
}
static inline int32_t hil_emu_load_i32(const int32_t* p) {
    return __atomic_load_n(p, __ATOMIC_ACQUIRE);
}
static inline void hil_emu_store_i32(int32_t* p, int32_t v) {
    __atomic_store_n(p, v, __ATOMIC_RELEASE);
}
static inline double hil_emu_load_double(const double* p) {
    double v;
    __atomic_load(p, &v, __ATOMIC_ACQUIRE);
    return v;
}
static inline void hil_emu_store_double(double* p, double v) {
    __atomic_store(p, &v, __ATOMIC_RELEASE);
}

/* Sets an input's source at run time (the override), or gives it back to its wire / `input`
 * line (hil_emu_clear_source). */
static inline void hil_emu_set_source(hil_emu_channel* ch, double volts) {
    hil_emu_store_double(&ch->source_volts, volts);
    hil_emu_store_u32(&ch->source_override, 1);
}
static inline void hil_emu_clear_source(hil_emu_channel* ch) {
    hil_emu_store_u32(&ch->source_override, 0);
}

/* Fills a fresh (zeroed) state's header. */
static inline void hil_emu_state_init(hil_emu_state* s) {
    s->version = HIL_EMU_VERSION;
    s->layout_size = (uint32_t)sizeof(hil_emu_state);
    s->max_devices = HIL_EMU_MAX_DEVICES;
    s->max_subdevices = HIL_EMU_MAX_SUBDEVICES;
    s->max_channels = HIL_EMU_MAX_CHANNELS;
    __atomic_store_n(&s->magic, HIL_EMU_MAGIC, __ATOMIC_RELEASE); /* last: marks it valid */
}

/* Maps the state file at path read-write, MAP_SHARED. With create != 0 a missing or empty file
 * is created, sized and initialised (under flock, so processes starting together agree). A file
 * of another size, magic or version is refused (delete it: it was made by another build).
 * Returns NULL with a message in err (and errno set) on failure; unmap with
 * hil_emu_state_unmap. */
static inline hil_emu_state* hil_emu_state_map(const char* path, int create, char* err,
                                               size_t err_len) {
    const size_t size = sizeof(hil_emu_state);
    int fd = open(path, O_RDWR | O_CLOEXEC | (create ? O_CREAT : 0), 0666);
    if (fd < 0) {
        int e = errno;
        snprintf(err, err_len, "cannot open state file %s: %s", path, strerror(e));
        errno = e;
        return NULL;
    }
    hil_emu_state* s = NULL;
    struct stat st;
    int e = 0;
    if (flock(fd, LOCK_EX) != 0 || fstat(fd, &st) != 0) {
        e = errno;
        snprintf(err, err_len, "cannot lock or stat state file %s: %s", path, strerror(e));
    } else if (!S_ISREG(st.st_mode)) {
        e = EINVAL;
        snprintf(err, err_len, "state file %s is not a regular file", path);
    } else if (st.st_size == 0 && create && ftruncate(fd, (off_t)size) != 0) {
        e = errno;
        snprintf(err, err_len, "cannot size state file %s: %s", path, strerror(e));
    } else if (st.st_size != 0 && (size_t)st.st_size != size) {
        e = EINVAL;
        snprintf(err, err_len, "state file %s has %lld bytes, this build's layout %zu: delete it",
                 path, (long long)st.st_size, size);
    } else if (st.st_size == 0 && !create) {
        e = ENODATA;
        snprintf(err, err_len, "state file %s is empty (no emulator has made it yet)", path);
    } else {
        void* p = mmap(NULL, size, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
        if (p == MAP_FAILED) {
            e = errno;
            snprintf(err, err_len, "cannot map state file %s: %s", path, strerror(e));
        } else {
            s = (hil_emu_state*)p;
            if (st.st_size == 0) hil_emu_state_init(s); /* ftruncate zeroed it */
            if (hil_emu_load_u64(&s->magic) != HIL_EMU_MAGIC || s->version != HIL_EMU_VERSION ||
                s->layout_size != size) {
                e = EINVAL;
                snprintf(err, err_len,
                         "state file %s: magic/version/layout mismatch (version %u, %u bytes; "
                         "expected %u, %zu): delete it",
                         path, s->version, s->layout_size, HIL_EMU_VERSION, size);
                munmap(p, size);
                s = NULL;
            }
        }
    }
    flock(fd, LOCK_UN); /* explicitly: the mapping keeps the open file, and so the lock, alive */
    close(fd);
    if (!s) errno = e;
    return s;
}

static inline void hil_emu_state_unmap(hil_emu_state* s) {
    if (s) munmap(s, sizeof(hil_emu_state));
}

/* The index of the device whose path is recorded as path, or -1. */
static inline int hil_emu_find_device(const hil_emu_state* s, const char* path) {
    if (hil_emu_load_u32(&s->paths_state) != 2) return -1;
    uint32_t n = hil_emu_load_u32(&s->n_devices);
    for (uint32_t d = 0; d < n && d < HIL_EMU_MAX_DEVICES; ++d)
        if (strncmp(s->devices[d].path, path, HIL_EMU_PATH_MAX) == 0) return (int)d;
    return -1;
}

/* Channel c of subdevice sub of device d, or NULL when out of the layout. */
static inline hil_emu_channel* hil_emu_channel_at(hil_emu_state* s, int d, int sub, int c) {
    if (d < 0 || d >= HIL_EMU_MAX_DEVICES || sub < 0 || sub >= HIL_EMU_MAX_SUBDEVICES || c < 0 ||
        c >= HIL_EMU_MAX_CHANNELS)
        return NULL;
    return &s->devices[d].channels[sub][c];
}

#ifdef __cplusplus
}
#endif

#endif
