// Every command through the one input gate and the one checked writer: sweep, merge, tune and
// plot given what a hostile or unlucky user gives them (a FIFO or a device as input, sizes that
// overflow, duplicate keys, control characters, contradictory limits, a full disk, a signal),
// each case through the real binary. Each answer is an exit status and a message naming what
// the user typed; nothing hangs, nothing is lost without a word.
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/types.h>
#include <unistd.h>

#include <QElapsedTimer>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QtTest>
#include <functional>

#include "cli_runner.h"
#include "test_files.h"

namespace {

// /dev/full is only a full disk if it is the character device 1,7 (on one machine here it had
// become a regular file, which takes every write).
bool dev_full_is_real() {
    struct stat info {};
    return ::stat("/dev/full", &info) == 0 && S_ISCHR(info.st_mode) && major(info.st_rdev) == 1 &&
           minor(info.st_rdev) == 7;
}

// A grid spec over the paper's Table 6 config: `axes` axes of `steps` gains each.
QByteArray grid_spec(int axes, int steps, const QByteArray& extra = {}) {
    QByteArray grid;
    for (int a = 1; a <= axes; ++a) {
        grid += (a > 1 ? "," : "") + QByteArray("\"controller.gains.k_") + QByteArray::number(a) +
                "\": {\"from\": 100, \"to\": 300, \"steps\": " + QByteArray::number(steps) + "}";
    }
    return R"({"base": "paper_backstepping_2", "grid": {)" + grid + "}" + extra + "}";
}

QByteArray mc_spec(const QByteArray& distribution) {
    return R"({"base": "paper_backstepping_2", "monte_carlo": {"samples": 4, "vary": )"
           R"({"plant.parameters.m": )" +
           distribution + "}}}";
}

}  // namespace

class TestCliGate : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

    QString write(const QString& name, const QByteArray& text) {
        return write_file(dir_.filePath(name), text);
    }
    QString fifo(const QString& name) { return make_fifo(dir_.filePath(name)); }
    // Status `status` within 20 s with every fragment on stderr.
    static CliResult expect(int status, const QStringList& args, const QStringList& fragments) {
        QElapsedTimer clock;
        clock.start();
        const CliResult r = run_hilbench(args, 60'000);
        [&] {
            QVERIFY2(clock.elapsed() < 20000, "took so long it must have hung");
            QVERIFY2(
                r.exit_code == status,
                qPrintable(
                    QString("exit %1, expected %2: %3").arg(r.exit_code).arg(status).arg(r.err)));
            for (const QString& fragment : fragments)
                QVERIFY2(r.err.contains(fragment),
                         qPrintable("missing \"" + fragment + "\" in: " + r.err));
        }();
        return r;
    }
    // Two shards of a two-point sweep (short runs), and the spec.
    QStringList two_shards() {
        const QString spec = write(
            "two.json", R"({"base": "paper_backstepping_2", "set": {"simulation.duration_s": 0.2,
                           "simulation.t_ss_s": 0.1},
                           "grid": {"controller.gains.k_1": [200, 250]}})");
        QStringList shards;
        for (int i = 0; i < 2; ++i) {
            const QString out = dir_.filePath(QString("shard%1.csv").arg(i));
            const CliResult r = run_hilbench(
                {"sweep", spec, "--shard", QString("%1/2").arg(i), "--out", out, "--jobs", "1"});
            if (r.exit_code != 0) qFatal("shard failed: %s", qPrintable(r.err));
            shards.append(out);
        }
        return shards;
    }

  private slots:
    void initTestCase() { QVERIFY(dir_.isValid()); }

    // Case 2, memory: the check streams, so its peak does not grow with the points (it was
    // 2.49 GB for 1e6 points, about 250 MB for these 9e4). First of the suite, so that the
    // children's peak RSS (getrusage) is this run's.
    void a_large_check_runs_in_bounded_memory() {
        const QString spec = write("grid300.json", grid_spec(2, 300));
        const CliResult r = expect(0, {"sweep", spec, "--check"}, {});
        const QJsonObject summary = last_json_line(r);
        QCOMPARE(summary["points"].toInteger(), 90000);
        QCOMPARE(summary["checked"].toInteger(), 90000);
        QVERIFY(summary["points_per_s"].toDouble() > 0);
#if defined(__SANITIZE_ADDRESS__)
        QSKIP("ASan's shadow memory and quarantine are most of a sanitized process's RSS");
#endif
        struct rusage usage {};
        QCOMPARE(getrusage(RUSAGE_CHILDREN, &usage), 0);
        QVERIFY2(usage.ru_maxrss < 120 * 1024,
                 qPrintable(QString("peak RSS %1 MiB").arg(usage.ru_maxrss / 1024)));
    }

    // Case 1: a spec that is a FIFO or a device is refused at once, naming what it is.
    void a_spec_that_is_a_fifo_or_a_device_is_refused_at_once() {
        const QString path = fifo("spec.fifo");
        expect(2, {"sweep", path}, {path, "is a FIFO", "expected a regular file"});
        expect(2, {"sweep", "/dev/zero", "--check"}, {"/dev/zero", "is a character device"});
        const QString big = write("big_spec.json", "{" + QByteArray((4 << 20) + 10, ' ') + "}");
        expect(2, {"sweep", big}, {big, "more than the 4 MiB allowed"});
    }

    // Cases 1 and 2: SIGTERM stops a long check within a second, saying how far it got.
    void sigterm_stops_a_long_check_within_a_second() {
        const QString spec = write("grid1000.json", grid_spec(2, 1000));
        RunningProgram p;
        QVERIFY(p.start(QStringLiteral(HILBENCH_BINARY), {"sweep", spec, "--check"}));
        QThread::msleep(1500);
        QElapsedTimer clock;
        clock.start();
        p.terminate();
        const CliResult r = p.finish(10'000);
        QVERIFY2(clock.elapsed() < 1000, qPrintable(QString("%1 ms").arg(clock.elapsed())));
        QCOMPARE(r.exit_code, 1);
        QVERIFY2(r.err.contains("interrupted while checking") && r.err.contains("of 1000000"),
                 qPrintable(r.err));
    }

    // SIGTERM stops a tune within a second too (a run, not a whole simplex iteration), and
    // the best gains so far are reported.
    void sigterm_stops_a_tune_within_a_second() {
        RunningProgram p;
        QVERIFY(
            p.start(QStringLiteral(HILBENCH_BINARY), {"tune", "paper_backstepping_2", "--objective",
                                                      "rms", "--max-evals", "500", "--jobs", "1"}));
        QVERIFY2(p.wait_for_err("iteration   3", 60'000).contains("iteration   3"), "no progress");
        QElapsedTimer clock;
        clock.start();
        p.terminate();
        const CliResult r = p.finish(10'000);
        QVERIFY2(clock.elapsed() < 1000, qPrintable(QString("%1 ms").arg(clock.elapsed())));
        const QJsonObject summary = last_json_line(r);
        QCOMPARE(summary["stopped"].toString(), QString("cancelled"));
        QVERIFY(summary["final"].toObject()["gains"].toObject().size() == 5);
    }

    // Case 3: counts cannot wrap: 65536^4 is refused, with the factors, not run as 0 points.
    void a_grid_whose_count_overflows_is_refused() {
        const QString spec = write("wrap.json", grid_spec(4, 65536));
        const QString out = dir_.filePath("wrap.csv");
        const CliResult r =
            expect(2, {"sweep", spec, "--out", out},
                   {"65536 × 65536 × 65536 × 65536", "more than 1.8e19", "at most 10000000"});
        QVERIFY(!QFile::exists(out));
        const QString just_over = write("over.json", grid_spec(2, 3163));  // 10 004 569 points
        expect(2, {"sweep", just_over, "--check"}, {"3163 × 3163 = 10004569 points"});
    }

    // Case 4: results that cannot reach the disk are an error, exit 1, with the errno.
    void results_that_cannot_be_written_are_an_error() {
        if (!dev_full_is_real()) QSKIP("/dev/full is not the character device 1,7 here");
        const QStringList shards = two_shards();
        expect(1, QStringList{"merge", "/dev/full"} + shards,
               {"/dev/full", "No space left on device", "not written"});
        const CliResult tune =
            expect(1,
                   {"tune", "paper_backstepping_2", "--objective", "rms", "--gains", "k_1",
                    "--max-evals", "2", "--set", "simulation.duration_s=0.2", "--set",
                    "simulation.t_ss_s=0.1", "--out", "/dev/full"},
                   {"/dev/full", "No space left on device", "was not written"});
        QCOMPARE(last_json_line(tune)["out_written"].toBool(true), false);
        // Not even the preamble fits: refused before any point runs.
        const CliResult sweep =
            expect(1, {"sweep", dir_.filePath("two.json"), "--out", "/dev/full", "--jobs", "1"},
                   {"--out /dev/full", "No space left on device"});
        QVERIFY2(!sweep.err.contains("runs/s"), qPrintable(sweep.err));
        QVERIFY2(QFileInfo("/dev/full").exists() && dev_full_is_real(),
                 "a writer replaced /dev/full");
    }

    // Case 4 on a real filesystem that fills up mid-sweep: exit 1, and the summary's
    // rows_written is exactly the whole rows the file holds.
    void a_disk_that_fills_mid_sweep_is_said_with_the_rows_on_it() {
        if (geteuid() != 0) QSKIP("mounting a tiny tmpfs needs root");
        const QString mount_point = dir_.filePath("tiny");
        QVERIFY(QDir().mkpath(mount_point));
        const CliResult mount =
            run_program("mount", {"-t", "tmpfs", "-o", "size=8k", "tmpfs", mount_point});
        if (mount.exit_code != 0) QSKIP(qPrintable("cannot mount a tmpfs here: " + mount.err));
        struct Unmount {
            QString path;
            ~Unmount() { run_program("umount", {path}); }
        } unmount{mount_point};
        const QString spec = write(
            "forty.json", R"({"base": "paper_backstepping_2", "set": {"simulation.duration_s": 0.2,
                             "simulation.t_ss_s": 0.1},
                             "grid": {"controller.gains.k_1": {"from": 100, "to": 300, "steps": 40}}})");
        const QString out = mount_point + "/results.csv";
        const CliResult r = expect(1, {"sweep", spec, "--out", out, "--jobs", "1"},
                                   {out, "No space left on device", "whole rows"});
        const QJsonObject summary = last_json_line(r);
        QCOMPARE(summary["status"].toString(), QString("write_failed"));
        const qint64 written = summary["rows_written"].toInteger(-1);
        QVERIFY2(written > 0 && written < 40, qPrintable(QString::number(written)));
        const QList<QByteArray> lines = file_bytes(out).split('\n');
        qint64 rows = 0;
        for (const QByteArray& line : lines)
            if (!line.isEmpty() && !line.startsWith('#') && !line.startsWith("index")) ++rows;
        // Exactly the rows said are in the file, and it ends on a whole row.
        QVERIFY2(rows == written,
                 qPrintable(QString("%1 rows in the file, %2 said").arg(rows).arg(written)));
        QVERIFY(file_bytes(out).endsWith('\n'));
#ifdef HILBENCH_HAS_PLOT
        // A figure that does not fit: exit 1, and no half figure left behind.
        const QStringList shards = two_shards();
        const QString merged = dir_.filePath("merged_for_plot.csv");
        QCOMPARE(run_hilbench(QStringList{"merge", merged} + shards).exit_code, 0);
        const QString figure = mount_point + "/figure.png";
        expect(1,
               {"plot", merged, "--x", "controller.gains.k_1", "-o", figure, "--size", "3000x2000"},
               {figure, "No space left on device", "was not written"});
        QVERIFY(!QFile::exists(figure));
        QCOMPARE(QDir(mount_point).entryList({"*.partial-*"}).size(), 0);
#endif
    }

    // Case 4: a directory as the output is bad input (2), not a failure (1).
    void a_directory_as_output_is_bad_input() {
        const QStringList shards = two_shards();
        expect(2, QStringList{"merge", dir_.path()} + shards, {dir_.path(), "is a directory"});
        expect(2, {"sweep", dir_.filePath("two.json"), "--out", dir_.path()}, {"is a directory"});
        expect(2, QStringList{"merge", dir_.filePath("no/such/folder/m.csv")} + shards,
               {"does not exist"});
    }

    // Case 4: a merge onto an existing file replaces it whole or not at all.
    void a_merge_replaces_its_output_whole() {
        const QStringList shards = two_shards();
        const QString out = write("merged.csv", "old contents\n");
        QVERIFY(::chmod(QFile::encodeName(out).constData(), 0640) == 0);
        const CliResult r = expect(0, QStringList{"merge", out} + shards, {});
        struct stat info {};
        QVERIFY(::stat(QFile::encodeName(out).constData(), &info) == 0);
        QCOMPARE(info.st_mode & 07777, 0640u);  // the file it replaced kept its mode
        QCOMPARE(last_json_line(r)["rows"].toInteger(), 2);
        QVERIFY(file_bytes(out).startsWith("# spec_hash: "));
        QCOMPARE(QDir(dir_.path()).entryList({"*.partial-*"}).size(), 0);
    }

    // The gate's rules for every command and every file it reads: a FIFO, a device, a
    // directory, a file over its kind's limit (sparse: nothing that big is written), a key
    // twice (JSON) or a control character (CSV). Each is exit 2 naming the path, in seconds.
    void every_command_refuses_every_bad_input_file() {
        const QStringList shards = two_shards();
        const QString good_config = write("good.json", R"({"simulation": {"duration_s": 0.2,
                                                          "t_ss_s": 0.1}})");
        const QString png = dir_.filePath("never.png");
        struct Reader {
            QString name;
            std::function<QStringList(const QString&)> args;
            qint64 limit;
            bool json;
        };
        const QList<Reader> readers = {
            {"--batch",
             [](const QString& f) {
                 return QStringList{"--batch", f};
             },
             1 << 20, true},
            {"sweep",
             [](const QString& f) {
                 return QStringList{"sweep", f, "--check"};
             },
             4 << 20, true},
            {"tune",
             [](const QString& f) {
                 return QStringList{"tune", f, "--objective", "rms"};
             },
             1 << 20, true},
            {"tune --robust",
             [&](const QString& f) {
                 return QStringList{"tune", good_config, "--objective", "rms", "--robust", f};
             },
             4 << 20, true},
            {"merge",
             [&](const QString& f) {
                 return QStringList{"merge", dir_.filePath("m.csv"), shards[0], f};
             },
             qint64(1) << 30, false},
#ifdef HILBENCH_HAS_PLOT
            {"plot",
             [&](const QString& f) {
                 return QStringList{"plot", f, "--x", "controller.gains.k_1", "-o", png};
             },
             qint64(1) << 30, false},
#endif
        };
        const QString fifo_path = fifo("input.fifo");
        for (const Reader& reader : readers) {
            const QString big = dir_.filePath("big_" + QString::number(reader.limit));
            {
                QFile file(big);
                QVERIFY(file.open(QIODevice::WriteOnly) && file.resize(reader.limit + 1));
            }
            const QString bad = reader.json
                                    ? write("dup.json",
                                            "{\"description\": \"a\",\n"
                                            " \"description\": \"b\"}")
                                    : write("ctl.csv", "# spec_hash: x\nindex,status\n0,o\x1bk\n");
            const QList<QPair<QString, QString>> cases = {
                {fifo_path, "is a FIFO"},
                {"/dev/zero", "is a character device"},
                {dir_.path(), "is a directory"},
                {big, "allowed for this file"},
                {bad, reader.json ? "duplicate key" : "control character U+001B"},
            };
            for (const auto& [path, why] : cases) {
                QElapsedTimer clock;
                clock.start();
                const CliResult r = run_hilbench(reader.args(path), 30'000);
                const QString what = reader.name + " " + path;
                QVERIFY2(clock.elapsed() < 20000, qPrintable(what + ": took too long"));
                QVERIFY2(r.exit_code == 2,
                         qPrintable(what + QString(": exit %1: ").arg(r.exit_code) + r.err));
                QVERIFY2(r.err.contains(path) && r.err.contains(why),
                         qPrintable(what + ": missing \"" + why + "\" in " + r.err));
            }
        }
        QVERIFY(!QFile::exists(png));
        QVERIFY(!QFile::exists(dir_.filePath("m.csv")));
    }

    // Case 5: a key twice in a sweep spec is refused, naming both lines.
    void duplicate_keys_in_a_spec_are_refused() {
        const QString spec = write("dup.json",
                                   "{\"base\": \"paper_backstepping_2\",\n"
                                   " \"base\": \"paper_pid\"}");
        expect(2, {"sweep", spec, "--check"},
               {"dup.json:2:", "duplicate key \"base\"", "first at line 1"});
    }

    // Case 6: a Monte Carlo draw that cannot land, or lands off the scale, is named by its key
    // and distribution, never as a derived "--set ...=nan".
    void monte_carlo_messages_name_what_the_user_typed() {
        const CliResult window =
            expect(2,
                   {"sweep",
                    write("mc_window.json",
                          mc_spec(R"({"normal": {"mean": 6, "sd": 0.001, "min": 8, "max": 9}})")),
                    "--check"},
                   {"monte_carlo.vary.plant.parameters.m.normal", "probability 0",
                    "normal mean 6, sd 0.001, window [8, 9]"});
        const CliResult huge_sd = expect(
            2,
            {"sweep", write("mc_sd.json", mc_spec(R"({"normal": {"mean": 6, "sd": 1e308}})")),
             "--check"},
            {"monte_carlo.vary.plant.parameters.m (normal mean 6, sd 1e+308", "drew",
             "plant.parameters.m: value"});
        const CliResult lognormal = expect(
            2,
            {"sweep", write("mc_log.json", mc_spec(R"({"lognormal": {"mu": 1000, "sigma": 1}})")),
             "--check"},
            {"monte_carlo.vary.plant.parameters.m.lognormal", "lognormal mu 1000, sigma 1"});
        for (const CliResult& r : {window, huge_sd, lognormal}) {
            QVERIFY2(!r.err.contains("nan") && !r.err.contains("--set"), qPrintable(r.err));
        }
    }

    // Case 7: limits that contradict each other or the quantity, and one pressure rule for the
    // supply whether a step or a CSV gives it.
    void contradictory_limits_are_refused() {
        expect(2,
               {"--batch", ":/presets/paper_backstepping_2.json", "--set",
                "safety.pressure_min_Pa=2e7", "--set", "safety.pressure_max_Pa=1e7"},
               {"pressure_min_Pa = 2e+07 Pa is not below pressure_max_Pa = 1e+07 Pa"});
        expect(2,
               {"--batch", ":/presets/paper_backstepping_2.json", "--set",
                "safety.pressure_max_Pa=-1"},
               {"safety.pressure_max_Pa", "-1 Pa is outside the allowed range [0, 1e+08] Pa"});
        expect(
            2,
            {"--batch", ":/presets/paper_backstepping_2.json", "--set", "safety.max_speed_rad_s=0"},
            {"safety.max_speed_rad_s", "outside the allowed range"});
        write("supply.csv", "t_s,p_s_Pa\n0,1e7\n0.5,-2e6\n");
        const QString config =
            write("supply.json", R"({"disturbance": {"supply_pressure": {"type": "csv",
                                    "file": "supply.csv"}}, "simulation": {"duration_s": 0.05}})");
        expect(2, {"--batch", config}, {"supply.csv:3", "-2e+06 Pa is outside [0, 1e+08] Pa"});
        expect(2,
               {"--batch", ":/presets/paper_backstepping_2.json", "--set",
                R"(disturbance={"supply_pressure": {"initial_Pa": 1e7, "amplitude_Pa": -1.2e7}})"},
               {"the supply would be -2e+06 Pa, outside [0, 1e+08] Pa"});
    }

    // Case 8: no control character passes: --set text, a spec's string, a shard's cell.
    void control_characters_are_refused_everywhere() {
        expect(2,
               {"--batch", ":/presets/paper_backstepping_2.json", "--set",
                QString("description=a") + QChar(1)},
               {"description", "control character U+0001"});
        const QString spec = write("ctl.json", R"({"base": "paper_backstepping_2",
                                                  "description": "tab\there"})");
        expect(2, {"sweep", spec, "--check"}, {"description", "control character U+0009"});
        const QStringList shards = two_shards();
        QByteArray bytes = file_bytes(shards[1]);
        bytes.replace(",ok,", ",o\x01k,");
        write("shard1.csv", bytes);
        expect(2, QStringList{"merge", dir_.filePath("m.csv")} + shards,
               {"shard1.csv:", "control character U+0001"});
    }

    // Case 9: no looseness in what the options and the environment give.
    void loose_options_and_environment_are_refused() {
        const QString spec = write("g2.json", grid_spec(1, 2));
        expect(2, {"sweep", spec, "--check", "--shard", "0/2\n"}, {"--shard", "expected I/N"});
        expect(2, {"tune", "paper_backstepping_2", "--objective", "rms", "--gains", "k_1,"},
               {"--gains", "an empty name"});
        for (const char* cpus : {"abc", "0"}) {
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            env.insert("SLURM_CPUS_PER_TASK", cpus);
            const CliResult r = run_hilbench({"sweep", spec, "--check"}, env);
            QCOMPARE(r.exit_code, 2);
            QVERIFY2(r.err.contains("SLURM_CPUS_PER_TASK=" + QString(cpus)), qPrintable(r.err));
        }
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove("SLURM_ARRAY_TASK_COUNT");
        env.insert("SLURM_ARRAY_TASK_ID", "1");
        const CliResult r = run_hilbench({"sweep", spec, "--check"}, env);
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.contains("SLURM_ARRAY_TASK_ID=1") && r.err.contains("both or neither"),
                 qPrintable(r.err));
    }

    // Case 10: tune's start is the config as --batch runs it, to the last digit.
    void the_tuners_start_is_the_batch_run_to_the_last_digit() {
        const QStringList set{"--set", "simulation.duration_s=1", "--set", "simulation.t_ss_s=0.5"};
        const CliResult batch =
            expect(0, QStringList{"--batch", ":/presets/paper_backstepping_2.json"} + set, {});
        const CliResult tune =
            run_hilbench(QStringList{"tune", "paper_backstepping_2", "--objective", "rms",
                                     "--max-evals", "3", "--jobs", "1"} +
                         set);
        QVERIFY2(tune.exit_code == 0 || tune.exit_code == 1, qPrintable(tune.err));
        const QJsonObject start = last_json_line(tune)["start"].toObject();
        const QJsonObject run = last_json_line(batch);
        QVERIFY(!start.isEmpty() && !run.isEmpty());
        for (const char* key : {"rms_error_deg", "max_error_deg", "ss_max_error_deg", "ise_deg2_s",
                                "itae_deg_s2", "clipped_time_s"}) {
            QVERIFY2(start[key].toDouble() == run[key].toDouble(),
                     qPrintable(QString("%1: tune %2, --batch %3")
                                    .arg(key)
                                    .arg(start[key].toDouble(), 0, 'g', 17)
                                    .arg(run[key].toDouble(), 0, 'g', 17)));
        }
    }
};

QTEST_GUILESS_MAIN(TestCliGate)
#include "tst_app_cli_gate.moc"
