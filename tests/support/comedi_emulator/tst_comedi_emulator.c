/* daq_comedi_emulator: Debian's comedilib against the emulated boards (LD_PRELOAD of
 * hil_comedi_emulator, HIL_COMEDI_EMULATOR = the description CMakeLists.txt writes; the
 * devices are DIR/comedi0, DIR/comedi1 and DIR/comedi2 (denied) beside it). Prints one line per
 * check and "N passed, M failed"; exit code 0 = every check passed. Child modes (--child-*)
 * are this program re-run with another description. */
#define _GNU_SOURCE
#include <comedi_errno.h>
#include <comedilib.h>
#include <errno.h>
#include <fcntl.h>
#include <libgen.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include "emulator_state.h"

static int g_passed, g_failed;

static void check(int ok, int line, const char* fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    printf("%s - ", ok ? "ok" : "FAIL");
    vprintf(fmt, ap);
    if (!ok) printf("  (line %d)", line);
    putchar('\n');
    va_end(ap);
    ok ? ++g_passed : ++g_failed;
}
#define CHECK(cond, ...) check(!!(cond), __LINE__, __VA_ARGS__)

static char g_dir[HIL_EMU_PATH_MAX - 16], g_dev0[HIL_EMU_PATH_MAX], g_dev1[HIL_EMU_PATH_MAX];
static char g_self[4096];
static uint64_t g_ao0_writes; /* samples this test wrote to comedi0 ao 0, in any process */

enum { AI = 0, AO = 1, DIO = 2 }; /* subdevice indices on both boards (DIO on comedi0 only) */

/* ---- child processes --------------------------------------------------------------------- */

/* Runs this program with args under description desc; returns its exit status, its stdout and
 * stderr (merged) in out. */
static int run_child(const char* desc, char* const args[], char* out, size_t out_len) {
    int pipefd[2];
    if (pipe(pipefd) != 0) return -1;
    pid_t pid = fork();
    if (pid == 0) {
        dup2(pipefd[1], 1);
        dup2(pipefd[1], 2);
        close(pipefd[0]);
        close(pipefd[1]);
        setenv("HIL_COMEDI_EMULATOR", desc, 1);
        char* argv[8] = {g_self};
        for (int i = 0; args[i] && i < 6; ++i) argv[i + 1] = args[i];
        execv(g_self, argv);
        _exit(127);
    }
    close(pipefd[1]);
    size_t used = 0;
    ssize_t got;
    while ((got = read(pipefd[0], out + used, out_len - 1 - used)) > 0) used += (size_t)got;
    out[used] = 0;
    close(pipefd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

static int child_open(const char* path) {
    comedi_t* it = comedi_open(path);
    if (!it) {
        printf("open failed errno=%d\n", comedi_errno());
        return 0;
    }
    printf("open ok\n");
    comedi_close(it);
    return 0;
}

static int child_write(const char* path, unsigned subdev, unsigned chan, unsigned raw) {
    comedi_t* it = comedi_open(path);
    if (!it) return 2;
    int r = comedi_data_write(it, subdev, chan, 0, AREF_GROUND, raw);
    comedi_close(it);
    return r == 1 ? 0 : 1;
}

static void write_text(const char* path, const char* text) {
    FILE* f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

/* ---- helpers ------------------------------------------------------------------------------ */

static double lsb(comedi_t* it, unsigned subdev, unsigned range) {
    comedi_range* r = comedi_get_range(it, subdev, 0, range);
    return (r->max - r->min) / comedi_get_maxdata(it, subdev, 0);
}

static double read_volts(comedi_t* it, unsigned subdev, unsigned chan, unsigned range) {
    lsampl_t raw = 0;
    if (comedi_data_read(it, subdev, chan, range, AREF_GROUND, &raw) != 1) return NAN;
    return comedi_to_phys(raw, comedi_get_range(it, subdev, chan, range),
                          comedi_get_maxdata(it, subdev, chan));
}

/* Writes v as the nearest code; returns the volts that code stands for (NaN on failure). */
static double write_volts(comedi_t* it, unsigned subdev, unsigned chan, unsigned range, double v) {
    comedi_range* r = comedi_get_range(it, subdev, chan, range);
    lsampl_t maxdata = comedi_get_maxdata(it, subdev, chan);
    lsampl_t raw = comedi_from_phys(v, r, maxdata);
    if (comedi_data_write(it, subdev, chan, range, AREF_GROUND, raw) != 1) return NAN;
    return comedi_to_phys(raw, r, maxdata);
}

/* ---- the checks --------------------------------------------------------------------------- */

static void test_info(comedi_t* c0, comedi_t* c1) {
    CHECK(strcmp(comedi_get_driver_name(c0), "hil_emulator") == 0, "driver name %s",
          comedi_get_driver_name(c0));
    CHECK(strcmp(comedi_get_board_name(c0), "emu-pci-16") == 0, "board name %s",
          comedi_get_board_name(c0));
    CHECK(strcmp(comedi_get_board_name(c1), "emu-pci-12") == 0, "board name %s",
          comedi_get_board_name(c1));
    CHECK(comedi_get_version_code(c0) == 0x00074c, "version code 0x%06x",
          comedi_get_version_code(c0));
    CHECK(comedi_get_n_subdevices(c0) == 3 && comedi_get_n_subdevices(c1) == 2,
          "subdevices: %d and %d", comedi_get_n_subdevices(c0), comedi_get_n_subdevices(c1));
    CHECK(comedi_get_subdevice_type(c0, AI) == COMEDI_SUBD_AI &&
              comedi_get_subdevice_type(c0, AO) == COMEDI_SUBD_AO &&
              comedi_get_subdevice_type(c0, DIO) == COMEDI_SUBD_DIO,
          "subdevice types ai, ao, dio");
    CHECK(comedi_find_subdevice_by_type(c0, COMEDI_SUBD_AO, 0) == AO &&
              comedi_find_subdevice_by_type(c1, COMEDI_SUBD_DIO, 0) < 0,
          "find_subdevice_by_type: ao is 1, comedi1 has no dio");
    CHECK(comedi_get_n_channels(c0, AI) == 16 && comedi_get_n_channels(c0, AO) == 4 &&
              comedi_get_n_channels(c0, DIO) == 8 && comedi_get_n_channels(c1, AI) == 8,
          "channel counts 16/4/8 and 8");
    CHECK(comedi_get_maxdata(c0, AI, 0) == 65535 && comedi_get_maxdata(c1, AI, 0) == 4095 &&
              comedi_get_maxdata(c0, DIO, 0) == 1,
          "maxdata 65535 (16 bit), 4095 (12 bit), 1 (dio)");
    CHECK(comedi_get_n_ranges(c0, AI, 0) == 4 && comedi_get_n_ranges(c0, AO, 0) == 2,
          "4 ai ranges, 2 ao ranges");
    const double want[4][2] = {{-10, 10}, {-5, 5}, {-1, 1}, {0, 10}};
    int ranges_ok = 1;
    for (int r = 0; r < 4; ++r) {
        comedi_range* rng = comedi_get_range(c0, AI, 3, (unsigned)r);
        ranges_ok &=
            rng && rng->min == want[r][0] && rng->max == want[r][1] && rng->unit == UNIT_volt;
    }
    CHECK(ranges_ok, "comedi_get_range: [-10,10] [-5,5] [-1,1] [0,10] V");
    CHECK(comedi_find_range(c0, AI, 0, UNIT_volt, -4, 4) == 1 &&
              comedi_find_range(c0, AI, 0, UNIT_volt, 0, 8) == 3 &&
              comedi_find_range(c0, AI, 0, UNIT_volt, -20, 20) < 0,
          "find_range: [-4,4] -> 1, [0,8] -> 3, [-20,20] none");
    int flags = comedi_get_subdevice_flags(c0, AI);
    CHECK((flags & SDF_READABLE) && (flags & SDF_DIFF) && !(flags & SDF_SOFT_CALIBRATED) &&
              !(flags & SDF_CMD),
          "ai flags 0x%08x: readable, diff, not soft-calibrated, no commands", flags);
    comedi_calibration_t no_calibration = {0};
    comedi_polynomial_t poly;
    CHECK(comedi_get_softcal_converter(AI, 0, 0, COMEDI_TO_PHYSICAL, &no_calibration, &poly) < 0,
          "no soft calibration converter");
    CHECK(comedi_get_hardcal_converter(c0, AI, 0, 0, COMEDI_TO_PHYSICAL, &poly) == 0 &&
              fabs(comedi_to_physical(65535, &poly) - 10.0) < 1e-9,
          "hardcal converter: 65535 -> 10 V");
    char* cal = comedi_get_default_calibration_path(c1);
    CHECK(cal && strstr(cal, "comedi1") != NULL, "default calibration path (via fstat's minor) %s",
          cal ? cal : "(null)");
    free(cal);
    struct stat st;
    CHECK(fstat(comedi_fileno(c0), &st) == 0 && S_ISCHR(st.st_mode) && major(st.st_rdev) == 98 &&
              minor(st.st_rdev) == 0,
          "fstat: a char device, major 98, minor 0");
    CHECK(fcntl(comedi_fileno(c0), F_SETFD, FD_CLOEXEC) == 0 &&
              fcntl(comedi_fileno(c0), F_GETFD) == FD_CLOEXEC,
          "fcntl F_SETFD/F_GETFD");
    errno = 0;
    CHECK(fcntl(comedi_fileno(c0), F_DUPFD, 0) == -1 && errno == EINVAL,
          "fcntl F_DUPFD refused (EINVAL)");
    errno = 0;
    CHECK(ioctl(comedi_fileno(c0), _IO('d', 99)) == -1 && errno == ENOTTY, "unknown ioctl: ENOTTY");
}

static void test_wires(comedi_t* c0, comedi_t* c1) {
    double worst = 0; /* read volts against the volts the AO's code stands for */
    for (double v = -9.5; v <= 9.5; v += 0.73) { /* comedi0 ao 0 -> comedi1 ai 3 (12 bit) */
        double out = write_volts(c0, AO, 0, 0, v);
        ++g_ao0_writes;
        worst = fmax(worst, isnan(out) ? INFINITY : fabs(read_volts(c1, AI, 3, 0) - out));
    }
    CHECK(worst <= lsb(c1, AI, 0), "across boards: worst error %.5f V <= one 12-bit LSB %.5f",
          worst, lsb(c1, AI, 0));
    worst = 0;
    for (double v = -4.9; v <= 4.9; v += 0.37) { /* comedi0 ao 1 -> comedi0 ai 1, range +-5 V */
        double out = write_volts(c0, AO, 1, 0, v);
        worst = fmax(worst, isnan(out) ? INFINITY : fabs(read_volts(c0, AI, 1, 1) - out));
    }
    CHECK(worst <= lsb(c0, AI, 1), "loopback (ai on +-5 V): worst error %.6f V <= one LSB %.6f",
          worst, lsb(c0, AI, 1));
    lsampl_t raw = 0;
    int ok = comedi_data_write(c0, AO, 1, 0, AREF_GROUND, 40000) == 1 &&
             comedi_data_read(c0, AO, 1, 0, AREF_GROUND, &raw) == 1;
    CHECK(ok && raw == 40000, "ao readback gives the last raw (%u)", raw);
    ok = comedi_data_read(c0, AO, 3, 0, AREF_GROUND, &raw) == 1;
    CHECK(ok && raw == 32768, "an unwritten ao reads the code of 0 V (%u)", raw);
    ok = comedi_data_read(c0, AI, 9, 0, AREF_GROUND, &raw) == 1;
    CHECK(ok && raw == 32768, "an unwired input without an input line reads 0 V (%u)", raw);
    double v = read_volts(c1, AI, 5, 0);
    CHECK(fabs(v - 2.5) <= lsb(c1, AI, 0), "input line volts=2.5: %.4f V", v);
}

static void test_insnlist(comedi_t* c0) {
    lsampl_t w0 = 50000, w1 = 10000, r_ai1 = 0, r_ai1_diff = 0, r_ao0 = 0, tod[2] = {0};
    comedi_insn insns[5] = {
        {.insn = INSN_WRITE,
         .n = 1,
         .data = &w0,
         .subdev = AO,
         .chanspec = CR_PACK(0, 0, AREF_GROUND)},
        {.insn = INSN_WRITE,
         .n = 1,
         .data = &w1,
         .subdev = AO,
         .chanspec = CR_PACK(1, 0, AREF_GROUND)},
        {.insn = INSN_READ,
         .n = 1,
         .data = &r_ai1,
         .subdev = AI,
         .chanspec = CR_PACK(1, 0, AREF_GROUND)},
        {.insn = INSN_READ,
         .n = 1,
         .data = &r_ai1_diff,
         .subdev = AI,
         .chanspec = CR_PACK(1, 0, AREF_DIFF)},
        {.insn = INSN_READ,
         .n = 1,
         .data = &r_ao0,
         .subdev = AO,
         .chanspec = CR_PACK(0, 0, AREF_GROUND)},
    };
    comedi_insnlist list = {5, insns};
    int r = comedi_do_insnlist(c0, &list);
    ++g_ao0_writes;
    CHECK(r == 5 && r_ai1 == w1 && r_ai1_diff == w1 && r_ao0 == w0,
          "one insnlist, 2 writes + 3 reads: returns %d, loopback %u/%u of %u, readback %u", r,
          r_ai1, r_ai1_diff, w1, r_ao0);
    comedi_insn gtod = {.insn = INSN_GTOD, .n = 2, .data = tod};
    struct timeval now;
    gettimeofday(&now, NULL);
    r = comedi_do_insn(c0, &gtod);
    CHECK(r == 2 && labs((long)tod[0] - (long)now.tv_sec) <= 1 && tod[1] < 1000000,
          "INSN_GTOD: %u.%06u s (now %ld)", tod[0], tod[1], (long)now.tv_sec);
    lsampl_t wait_ns = 50000, too_long = 200000;
    comedi_insn wait = {.insn = INSN_WAIT, .n = 1, .data = &wait_ns};
    CHECK(comedi_do_insn(c0, &wait) == 1, "INSN_WAIT 50 us");
    wait.data = &too_long;
    errno = 0;
    CHECK(comedi_do_insn(c0, &wait) == -1 && errno == EINVAL, "INSN_WAIT 200 us: EINVAL");
    lsampl_t raw = 0;
    r = comedi_data_read_delayed(c0, AI, 1, 0, AREF_GROUND, &raw, 20000);
    CHECK(r == 3 && raw == w1, "comedi_data_read_delayed (read, wait, read in one list): %d", r);
}

static void test_errors(comedi_t* c0) {
    lsampl_t raw;
    struct {
        unsigned subdev, chan, range, aref;
        const char* what;
    } bad[] = {{AI, 16, 0, AREF_GROUND, "channel 16 of 16"},
               {AI, 0, 4, AREF_GROUND, "range 4 of 4"},
               {AI, 0, 0, AREF_OTHER, "aref other on ai"},
               {AO, 0, 0, AREF_DIFF, "aref diff on ao"}};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        errno = 0;
        int r = comedi_data_read(c0, bad[i].subdev, bad[i].chan, bad[i].range, bad[i].aref, &raw);
        CHECK(r == -1 && errno == EINVAL, "bad chanspec (%s): -1 EINVAL", bad[i].what);
    }
    errno = 0;
    CHECK(comedi_data_write(c0, AO, 0, 0, AREF_GROUND, 65536) == -1 && errno == EINVAL,
          "write above maxdata: EINVAL");
    errno = 0;
    CHECK(comedi_data_write(c0, AI, 0, 0, AREF_GROUND, 1) == -1 && errno == EINVAL,
          "write to an ai: EINVAL");
    comedi_insn insn = {.insn = INSN_READ, .n = 1, .data = &raw, .subdev = 7}; /* comedilib */
    errno = 0; /* checks the subdevice in comedi_data_read: the raw ioctl */
    CHECK(ioctl(comedi_fileno(c0), COMEDI_INSN, &insn) == -1 && errno == EINVAL,
          "COMEDI_INSN on subdevice 7 of 3: EINVAL");
    comedi_cmd cmd = {.subdev = AI};
    int r = comedi_command(c0, &cmd), e = comedi_errno();
    CHECK(r == -1 && e == ECMDNOTSUPP, "comedi_command: %s", comedi_strerror(e));
}

static void test_oor(comedi_t* c0, hil_emu_state* st, int d0) {
    hil_emu_channel* ch = hil_emu_channel_at(st, d0, AI, 7);
    lsampl_t hi = 0, lo = 1, mid = 0;
    hil_emu_set_source(ch, 12.0);
    comedi_data_read(c0, AI, 7, 0, AREF_GROUND, &hi);
    hil_emu_set_source(ch, -12.0);
    comedi_data_read(c0, AI, 7, 0, AREF_GROUND, &lo);
    hil_emu_set_source(ch, 1.0);
    comedi_data_read(c0, AI, 7, 0, AREF_GROUND, &mid);
    hil_emu_clear_source(ch);
    CHECK(hi == 65535 && lo == 0, "12 V / -12 V on +-10 V clip to maxdata / 0 (%u, %u)", hi, lo);
    comedi_range* r = comedi_get_range(c0, AI, 7, 0);
    enum comedi_oor_behavior old = comedi_set_global_oor_behavior(COMEDI_OOR_NAN);
    CHECK(isnan(comedi_to_phys(hi, r, 65535)) && isnan(comedi_to_phys(lo, r, 65535)) &&
              fabs(comedi_to_phys(mid, r, 65535) - 1.0) < 3.1e-4,
          "COMEDI_OOR_NAN: NaN at the rails, 1 V in between");
    comedi_set_global_oor_behavior(old);
    lsampl_t raw = 0;
    comedi_data_read(c0, AI, 7, 3, AREF_GROUND, &raw); /* 0 V on [0,10]: the bottom rail */
    CHECK(raw == 0, "0 V on a 0..10 V range reads 0");
}

static void test_dio(comedi_t* c0, hil_emu_state* st, int d0) {
    unsigned dir = 9, bit = 9, bits = 0;
    int ok = comedi_dio_config(c0, DIO, 2, COMEDI_OUTPUT) >= 0 &&
             comedi_dio_get_config(c0, DIO, 2, &dir) >= 0 && dir == COMEDI_OUTPUT;
    ok = ok && comedi_dio_write(c0, DIO, 2, 1) >= 0 && comedi_dio_read(c0, DIO, 2, &bit) >= 0;
    CHECK(ok && bit == 1, "dio: line 2 as output, written 1, reads %u", bit);
    hil_emu_set_source(hil_emu_channel_at(st, d0, DIO, 5), 3.3); /* line 5 is an input */
    bits = 0x01;
    ok = comedi_dio_config(c0, DIO, 0, COMEDI_OUTPUT) >= 0 &&
         comedi_dio_bitfield2(c0, DIO, 0x01, &bits, 0) >= 0;
    CHECK(ok && bits == 0x25, "dio bitfield: lines 0, 2 (written) and 5 (driven) high: 0x%02x",
          bits);
    hil_emu_clear_source(hil_emu_channel_at(st, d0, DIO, 5));
}

static void test_locks(comedi_t* c0) {
    comedi_t* other = comedi_open(g_dev0);
    if (!other) {
        CHECK(0, "second open of comedi0");
        return;
    }
    CHECK(comedi_lock(c0, AO) == 0, "lock ao");
    int flags = comedi_get_subdevice_flags(c0, AO);
    CHECK((flags & SDF_LOCKED) && (flags & SDF_LOCK_OWNER), "flags say locked, by us");
    flags = comedi_get_subdevice_flags(other, AO);
    CHECK((flags & SDF_LOCKED) && !(flags & SDF_LOCK_OWNER),
          "the other open sees locked, not its own");
    errno = 0;
    CHECK(comedi_data_write(other, AO, 2, 0, AREF_GROUND, 1) == -1 && errno == EACCES,
          "write from the other open: EACCES");
    errno = 0;
    CHECK(comedi_lock(other, AO) == -1 && errno == EBUSY, "lock from the other open: EBUSY");
    errno = 0;
    CHECK(comedi_unlock(other, AO) == -1 && errno == EACCES, "unlock from the other open: EACCES");
    CHECK(comedi_data_write(c0, AO, 2, 0, AREF_GROUND, 1) == 1, "the owner still writes");
    comedi_close(other); /* the other's close keeps our lock */
    comedi_t* third = comedi_open(g_dev0);
    CHECK(third && comedi_data_write(third, AO, 2, 0, AREF_GROUND, 1) == -1, "still locked");
    CHECK(comedi_unlock(c0, AO) == 0 && third &&
              comedi_data_write(third, AO, 2, 0, AREF_GROUND, 1) == 1,
          "unlocked: the other open writes");
    CHECK(third && comedi_lock(third, DIO) == 0, "lock dio, then close without unlocking");
    if (third) comedi_close(third);
    CHECK(comedi_lock(c0, DIO) == 0 && comedi_unlock(c0, DIO) == 0, "close released the lock");
}

static void test_fail_control(comedi_t* c0, hil_emu_state* st, int d0) {
    hil_emu_device* ds = &st->devices[d0];
    lsampl_t raw;
    comedi_insn read = {.insn = INSN_READ, .n = 1, .data = &raw, .subdev = AI};
    comedi_insnlist list = {1, &read};
    uint64_t failures = hil_emu_load_u64(&ds->insnlist_failures);
    hil_emu_store_u32(&ds->fail_after_insnlists, 1);
    hil_emu_store_i32(&ds->fail_insnlist_errno, EIO);
    int r1 = comedi_do_insnlist(c0, &list);
    errno = 0;
    int r2 = comedi_do_insnlist(c0, &list);
    int e2 = errno, ce2 = comedi_errno();
    int r3 = comedi_do_insnlist(c0, &list);
    hil_emu_store_i32(&ds->fail_insnlist_errno, 0);
    int r4 = comedi_do_insnlist(c0, &list);
    CHECK(r1 == 1 && r2 == -1 && e2 == EIO && ce2 == EIO && r3 == -1 && r4 == 1,
          "fail control: 1 more ok, then -1 EIO (%s) while set, ok when cleared", strerror(e2));
    CHECK(hil_emu_load_u64(&ds->insnlist_failures) - failures == 2, "state counts 2 failures");
    hil_emu_store_i32(&ds->fail_open_errno, ENODEV);
    comedi_t* it = comedi_open(g_dev0);
    int e = comedi_errno();
    hil_emu_store_i32(&ds->fail_open_errno, 0);
    CHECK(!it && e == ENODEV, "fail_open_errno: open fails with ENODEV");
    if (it) comedi_close(it);
}

static void test_noise(comedi_t* c0) {
    const int n = 2000;
    double sum = 0, sum2 = 0;
    comedi_range* r = comedi_get_range(c0, AI, 5, 2);
    for (int i = 0; i < n; ++i) {
        lsampl_t raw = 0;
        comedi_data_read(c0, AI, 5, 2, AREF_GROUND, &raw);
        double v = comedi_to_phys(raw, r, 65535);
        sum += v, sum2 += v * v;
    }
    double mean = sum / n, sigma = sqrt((sum2 - n * mean * mean) / (n - 1));
    CHECK(fabs(mean - 0.25) < 1e-4 && sigma > 0.0009 && sigma < 0.0011,
          "noise_V=0.001 at 0.25 V over %d reads: mean %.6f V, sigma %.6f V", n, mean, sigma);
}

struct loop_arg {
    comedi_t* it;
    int n, ok;
};

static void* loop_thread(void* p) {
    struct loop_arg* a = p;
    for (int i = 0; i < a->n; ++i) {
        lsampl_t w = (lsampl_t)(i & 0xffff), r = 0;
        comedi_insn insns[2] = {
            {.insn = INSN_WRITE, .n = 1, .data = &w, .subdev = AO, .chanspec = CR_PACK(1, 0, 0)},
            {.insn = INSN_READ, .n = 1, .data = &r, .subdev = AI, .chanspec = CR_PACK(1, 0, 0)}};
        comedi_insnlist list = {2, insns};
        a->ok += comedi_do_insnlist(a->it, &list) == 2 && r == w;
    }
    return NULL;
}

static void test_threads(comedi_t* c0, hil_emu_state* st, int d0) {
    uint64_t insns = hil_emu_load_u64(&st->devices[d0].insn_count);
    struct loop_arg a = {c0, 5000, 0};
    pthread_t t;
    pthread_create(&t, NULL, loop_thread, &a);
    int opens = 0;
    for (int i = 0; i < 200; ++i) { /* the main thread opens and closes meanwhile */
        comedi_t* it = comedi_open(g_dev1);
        if (it) opens += comedi_close(it) == 0;
    }
    pthread_join(t, NULL);
    uint64_t done = hil_emu_load_u64(&st->devices[d0].insn_count) - insns;
    CHECK(a.ok == a.n && opens == 200 && done == 2u * (uint64_t)a.n,
          "loop thread: %d/%d insnlists read back their write while main opened %d times; %llu "
          "insns counted",
          a.ok, a.n, opens, (unsigned long long)done);
}

static void test_processes(comedi_t* c1, hil_emu_state* st, int d0) {
    char out[4096];
    char raw[16];
    snprintf(raw, sizeof raw, "%u", 12345u);
    char* args[] = {"--child-write", g_dev0, "1", "0", raw, NULL};
    uint64_t writes = hil_emu_load_u64(&st->devices[d0].channels[AO][0].write_count);
    int rc = run_child(getenv("HIL_COMEDI_EMULATOR"), args, out, sizeof out);
    ++g_ao0_writes;
    double want = -10 + 12345 * 20.0 / 65535;
    double seen = read_volts(c1, AI, 3, 0);
    CHECK(rc == 0 && fabs(seen - want) <= lsb(c1, AI, 0),
          "another process wrote comedi0 ao 0 (%.4f V): comedi1 ai 3 here reads %.4f V", want,
          seen);
    CHECK(hil_emu_load_u64(&st->devices[d0].channels[AO][0].write_count) == writes + 1,
          "the state counts its write");

    /* Four processes start at once on a state file none has made yet. */
    char desc[HIL_EMU_PATH_MAX + 16], state[HIL_EMU_PATH_MAX + 16], text[2048];
    snprintf(desc, sizeof desc, "%s/race.desc", g_dir);
    snprintf(state, sizeof state, "%s/race.state", g_dir);
    unlink(state);
    snprintf(text, sizeof text,
             "state %s\ndevice %s/race0 board=race\nsubdevice ao channels=1 bits=16\n", state,
             g_dir);
    write_text(desc, text);
    char dev[HIL_EMU_PATH_MAX + 16];
    snprintf(dev, sizeof dev, "%s/race0", g_dir);
    char* wargs[] = {"--child-write", dev, "0", "0", "1000", NULL};
    pid_t pids[4];
    for (int i = 0; i < 4; ++i) {
        if ((pids[i] = fork()) == 0) {
            setenv("HIL_COMEDI_EMULATOR", desc, 1);
            execv(g_self,
                  (char*[]){g_self, wargs[0], wargs[1], wargs[2], wargs[3], wargs[4], NULL});
            _exit(127);
        }
    }
    int all_ok = 1;
    for (int i = 0; i < 4; ++i) {
        int status = 0;
        waitpid(pids[i], &status, 0);
        all_ok &= WIFEXITED(status) && WEXITSTATUS(status) == 0;
    }
    char err[256];
    hil_emu_state* race = hil_emu_state_map(state, 0, err, sizeof err);
    CHECK(all_ok && race && hil_emu_load_u64(&race->devices[0].open_count) == 4 &&
              hil_emu_load_u64(&race->devices[0].channels[0][0].write_count) == 4,
          "4 processes started together share one state file (4 opens, 4 writes)");
    hil_emu_state_unmap(race);
}

static void test_opens(void) {
    char path[HIL_EMU_PATH_MAX + 16];
    snprintf(path, sizeof path, "%s/comedi2", g_dir);
    comedi_t* it = comedi_open(path);
    int e = comedi_errno();
    CHECK(!it && e == EACCES, "access denied device: NULL, %s", comedi_strerror(e));
    if (it) comedi_close(it);
    snprintf(path, sizeof path, "%s/comedi9", g_dir);
    it = comedi_open(path);
    e = comedi_errno();
    CHECK(!it && e == ENOENT, "a path not in the description: NULL, %s", comedi_strerror(e));
    if (it) comedi_close(it);
}

static void test_malformed(void) {
    static const struct {
        const char* text;
        int line;
        const char* says;
    } cases[] = {
        {"device DEV\nsubdevice ai channels=4\nwire DEV ao 0 -> DEV ai 1\n", 3,
         "has no subdevice 'ao'"},
        {"device DEV\nsubdevice ai channels=many\n", 2, "channels=many"},
        {"device DEV\nsubdevice ai channels=4 ranges=5:-5\n", 2, "bad range"},
        {"# comment\n\ndevice DEV\nsubdevice ai channels=1\ndevize X\n", 5, "unknown statement"},
        {"device DEV\nsubdevice ai channels=4\nstate relative/path\n", 3, "must be absolute"},
    };
    char desc[HIL_EMU_PATH_MAX + 16], dev[HIL_EMU_PATH_MAX + 16], text[1024], out[4096];
    snprintf(desc, sizeof desc, "%s/bad.desc", g_dir);
    snprintf(dev, sizeof dev, "%s/bad0", g_dir);
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        /* DEV -> the device path */
        size_t used = 0;
        for (const char* p = cases[i].text; *p && used + strlen(dev) + 1 < sizeof text; ++p) {
            if (strncmp(p, "DEV", 3) == 0) {
                used += (size_t)sprintf(text + used, "%s", dev);
                p += 2;
            } else {
                text[used++] = *p;
            }
        }
        text[used] = 0;
        write_text(desc, text);
        char* args[] = {"--child-open", dev, NULL};
        int rc = run_child(desc, args, out, sizeof out);
        char where[HIL_EMU_PATH_MAX + 32];
        snprintf(where, sizeof where, "%s:%d:", desc, cases[i].line);
        char errno_line[32];
        snprintf(errno_line, sizeof errno_line, "open failed errno=%d", EINVAL);
        CHECK(
            rc == 0 && strstr(out, where) && strstr(out, cases[i].says) && strstr(out, errno_line),
            "malformed description %zu: reported at line %d ('%s'), open fails EINVAL, no crash",
            i + 1, cases[i].line, cases[i].says);
        if (!(rc == 0 && strstr(out, where))) printf("    child said (rc %d): %s\n", rc, out);
    }
    write_text(desc, "devize /nowhere/x\n"); /* a device line misspelt: nothing is owned */
    char* args[] = {"--child-open", dev, NULL};
    int rc = run_child(desc, args, out, sizeof out);
    CHECK(rc == 0 && strstr(out, "bad.desc:1: unknown statement") && strstr(out, "errno=2"),
          "misspelt device line: reported; its path is not owned (ENOENT)");
    args[1] = "/dev/null";
    rc = run_child(desc, args, out, sizeof out);
    CHECK(rc == 0 && strstr(out, "open failed errno=25"),
          "a path a broken description does not own passes through (/dev/null: ENOTTY)");
}

static void test_state_after_close(hil_emu_state* st, int d0, double volts) {
    hil_emu_channel* ao0 = hil_emu_channel_at(st, d0, AO, 0);
    double v = hil_emu_load_double(&ao0->last_volts);
    CHECK(fabs(v - volts) < 1e-9 && hil_emu_load_u32(&ao0->last_raw) == 50000,
          "state after close: comedi0 ao 0 last %.6f V (raw %u)", v,
          hil_emu_load_u32(&ao0->last_raw));
    CHECK(hil_emu_load_u64(&ao0->write_count) == g_ao0_writes,
          "state: ao 0 write count %llu (this test wrote %llu)",
          (unsigned long long)hil_emu_load_u64(&ao0->write_count),
          (unsigned long long)g_ao0_writes);
    hil_emu_device* ds = &st->devices[d0];
    CHECK(hil_emu_load_u64(&ds->insnlist_count) > 5000 &&
              hil_emu_load_u64(&ds->insn_count) > 10000 &&
              hil_emu_load_u64(&ds->read_samples) > 7000 &&
              hil_emu_load_u64(&ds->write_samples) > 5000,
          "state: %llu insnlists, %llu insns, %llu reads, %llu writes on comedi0",
          (unsigned long long)ds->insnlist_count, (unsigned long long)ds->insn_count,
          (unsigned long long)ds->read_samples, (unsigned long long)ds->write_samples);
    CHECK(hil_emu_find_device(st, g_dev1) == 1 && hil_emu_find_device(st, "/nope") == -1,
          "hil_emu_find_device");
}

int main(int argc, char** argv) {
    setvbuf(stdout, NULL, _IONBF, 0);
    ssize_t len = readlink("/proc/self/exe", g_self, sizeof g_self - 1);
    g_self[len > 0 ? len : 0] = 0;
    if (argc == 3 && strcmp(argv[1], "--child-open") == 0) return child_open(argv[2]);
    if (argc == 6 && strcmp(argv[1], "--child-write") == 0)
        return child_write(argv[2], (unsigned)atoi(argv[3]), (unsigned)atoi(argv[4]),
                           (unsigned)atoi(argv[5]));
    const char* desc = getenv("HIL_COMEDI_EMULATOR");
    if (!desc || strlen(desc) >= sizeof g_dir) {
        fprintf(stderr, "set HIL_COMEDI_EMULATOR (and LD_PRELOAD the emulator)\n");
        return 2;
    }
    char desc_copy[sizeof g_dir];
    strcpy(desc_copy, desc);
    snprintf(g_dir, sizeof g_dir, "%s", dirname(desc_copy));
    snprintf(g_dev0, sizeof g_dev0, "%s/comedi0", g_dir);
    snprintf(g_dev1, sizeof g_dev1, "%s/comedi1", g_dir);
    char state_path[HIL_EMU_PATH_MAX + 16], err[256];
    snprintf(state_path, sizeof state_path, "%s/emu.state", g_dir);
    unlink(state_path); /* before the first open: the emulator makes a fresh one */

    comedi_t* c0 = comedi_open(g_dev0);
    comedi_t* c1 = comedi_open(g_dev1);
    CHECK(c0 && c1, "comedi_open of both emulated boards");
    if (!c0 || !c1) {
        printf("%d passed, %d failed\n", g_passed, g_failed + 1);
        return 1;
    }
    hil_emu_state* st = hil_emu_state_map(state_path, 0, err, sizeof err);
    CHECK(st != NULL, "the state file is there and valid%s%s", st ? "" : ": ", st ? "" : err);
    if (!st) return 1;
    const int d0 = hil_emu_find_device(st, g_dev0);
    CHECK(d0 == 0, "comedi0 is device 0 in the state");

    test_info(c0, c1);
    test_wires(c0, c1);
    test_insnlist(c0);
    test_errors(c0);
    test_oor(c0, st, d0);
    test_dio(c0, st, d0);
    test_locks(c0);
    test_fail_control(c0, st, d0);
    test_noise(c0);
    test_threads(c0, st, d0);
    test_processes(c1, st, d0);
    test_opens();
    test_malformed();

    /* The last ao 0 write, then close everything: the state keeps it. */
    lsampl_t w = 50000;
    g_ao0_writes += comedi_data_write(c0, AO, 0, 0, AREF_GROUND, w) == 1;
    comedi_close(c0);
    comedi_close(c1);
    test_state_after_close(st, d0, -10 + 50000 * 20.0 / 65535);
    hil_emu_state_unmap(st);

    printf("%d passed, %d failed\n", g_passed, g_failed);
    return g_failed ? 1 : 0;
}
