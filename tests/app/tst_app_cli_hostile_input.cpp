// Hostile and unlucky inputs, through the real command line: a FIFO or a device where a file
// belongs, oversized files, duplicate keys, NUL bytes, numbers no double holds, a CPU the machine
// lacks, and trajectory files with wrong values. Each is status 2 with a message naming the place,
// never a hang, a crash or a CSV.
#include <sys/stat.h>
#include <sys/types.h>

#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QtTest>

#include "cli_runner.h"
#include "rt_worker/usable_cpus.h"
#include "test_files.h"

class TestCliHostileInput : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

    QString write(const QString& name, const QByteArray& text) {
        return write_file(dir_.filePath(name), text);
    }
    QString fifo(const QString& name) { return make_fifo(dir_.filePath(name)); }
    // A config whose reference is the trajectory file `file` (relative to the config).
    QString trajectory_config(const QString& file) {
        return write("traj_" + file + ".json", R"({"reference": {"type": "csv", "file": ")" +
                                                   file.toUtf8() +
                                                   R"("}, "simulation": {"duration_s": 0.05}})");
    }

    // Status 2 within a few seconds, every fragment on stderr, no CSV, nothing on stdout.
    void expect_bad(const QStringList& args, const QStringList& fragments,
                    const QString& command = "--batch") {
        const QString csv = dir_.filePath("must_not_exist.csv");
        QElapsedTimer clock;
        clock.start();
        const QStringList csv_args =
            command == "controller-node" ? QStringList() : QStringList{"--csv", csv};
        const CliResult r = run_hilbench(QStringList{command} + args + csv_args);
        QVERIFY2(clock.elapsed() < 20000, "took so long it must have hung");
        QCOMPARE(r.exit_code, 2);
        for (const QString& fragment : fragments) {
            QVERIFY2(r.err.contains(fragment),
                     qPrintable("missing \"" + fragment + "\" in: " + r.err));
        }
        QVERIFY2(!QFile::exists(csv), "a CSV was created for bad input");
        QVERIFY2(r.out.isEmpty(), qPrintable(r.out));
    }

  private slots:
    void config_that_is_a_fifo_is_refused_not_waited_for() {
        const QString path = fifo("config.fifo");
        expect_bad({path}, {path, "is a FIFO", "expected a regular file"});
    }

    void device_as_config_is_refused() {
        expect_bad({"/dev/zero"}, {"/dev/zero", "is a character device"});
    }

    void oversized_config_is_refused() {
        const QString path = write("big.json", "{" + QByteArray((1 << 20) + 10, ' ') + "}");
        expect_bad({path}, {path, "more than the 1 MiB allowed"});
    }

    void trajectory_that_is_a_fifo_is_refused() {
        fifo("traj.fifo");
        expect_bad({trajectory_config("traj.fifo")}, {"reference.file", "traj.fifo", "is a FIFO"});
    }

    void oversized_trajectory_is_refused() {
        QFile file(dir_.filePath("huge.csv"));
        QVERIFY(file.open(QIODevice::WriteOnly));
        QVERIFY(file.resize(65LL << 20));  // sparse: no 65 MiB written
        file.close();
        expect_bad({trajectory_config("huge.csv")},
                   {"reference.file", "huge.csv", "more than the 64 MiB allowed"});
    }

    void duplicate_key_is_refused_naming_both_lines() {
        const QString path = write("dup.json",
                                   "{\n"
                                   "  \"plant\": {\n"
                                   "    \"parameters\": {\n"
                                   "      \"m\": 6.4,\n"
                                   "      \"I_z\": 3.02,\n"
                                   "      \"m\": 60\n"
                                   "    }\n"
                                   "  }\n"
                                   "}\n");
        expect_bad({path}, {path + ":6:", "duplicate key \"m\"", "first at line 4"});
    }

    void duplicate_key_in_a_set_object_is_refused() {
        expect_bad({"--set", R"(plant.parameters={"m": 6, "m": 7})"},
                   {"--set plant.parameters=", "duplicate key \"m\""});
    }

    void nul_byte_in_a_string_is_refused() {
        const QByteArray text = QByteArray("{\"description\": \"a") + '\0' + QByteArray("b\"}");
        const QString path = write("nul.json", text);
        expect_bad({path}, {path + ":1:", "a NUL byte inside a string"});
        const QString escaped = write("nul_escaped.json", R"({"description": "a\u0000b"})");
        expect_bad({escaped}, {escaped + ":1:", "NUL character"});
    }

    void number_beyond_a_double_is_called_so() {
        for (const char* text : {"1e-400", "1e400", "-1e999"}) {
            const QString line = QString("simulation.duration_s=") + text;
            expect_bad({"--set", line}, {"--set " + line, "outside the range of a double"});
        }
    }

    void cpu_the_machine_lacks_is_refused_at_config_time() {
        const std::vector<int> cpus = hil::rt::usable_cpus();
        const QString list = QString::fromStdString(hil::rt::cpu_list_text(cpus));
        const QString missing = QString::number(cpus.back() + 1);
        for (const QStringList& extra : {QStringList(), QStringList{"--realtime"}}) {
            expect_bad(QStringList{"--set", "realtime.cpu=" + missing} + extra,
                       {"realtime.cpu", "value " + missing, "the CPUs there are " + list});
        }
        for (const char* node : {"plant-node", "controller-node"}) {
            expect_bad(
                {":/presets/paper_backstepping_2_udp.json", "--set", "realtime.cpu=" + missing},
                {"realtime.cpu", "the CPUs there are " + list}, node);
        }
    }

    void trajectory_values_are_range_checked() {
        write("deg1000.csv", "t_s,theta_deg\n0,0\n0.5,1000\n1,0\n");
        expect_bad({trajectory_config("deg1000.csv")},
                   {"deg1000.csv:3", "value 1000 deg is outside [-89, 89] deg"});
        write("huge_value.csv", "0,0\n0.5,1e300\n");
        expect_bad({trajectory_config("huge_value.csv")},
                   {"huge_value.csv:2", "value 1e+300 deg is outside"});
        write("rad.csv", "t_s,theta_rad\n0,0\n0.5,2\n");
        expect_bad({trajectory_config("rad.csv")}, {"rad.csv:3", "value 2 rad is outside"});
    }

    void trajectory_times_must_step_sanely() {
        write("tiny_steps.csv", "0,0\n1e-300,1\n2e-300,2\n");
        expect_bad({trajectory_config("tiny_steps.csv")},
                   {"tiny_steps.csv:2", "times must increase by at least 1e-06 s"});
        write("backwards.csv", "0,0\n1,1\n0.5,2\n");
        expect_bad({trajectory_config("backwards.csv")},
                   {"backwards.csv:3", "t = 0.5 s after t = 1 s"});
        write("far.csv", "0,0\n1e300,1\n");
        expect_bad({trajectory_config("far.csv")}, {"far.csv:2", "t = 1e+300 s is outside"});
    }

    void trajectory_extra_columns_are_refused() {
        write("three.csv", "t_s,theta_deg\n0,0,7\n1,1,7\n");
        expect_bad({trajectory_config("three.csv")},
                   {"three.csv:2", "expected two columns", "got 3"});
        write("three_header.csv", "t_s,theta_deg,speed\n0,0\n1,1\n");
        expect_bad({trajectory_config("three_header.csv")}, {"three_header.csv:1", "got 3"});
    }

    void good_trajectory_still_runs() {
        write("good.csv", "t_s,theta_deg\n0,0\n0.5,5\n1,0\n");
        const CliResult r = run_hilbench({"--batch", trajectory_config("good.csv")});
        QCOMPARE(r.exit_code, 0);
        QVERIFY2(r.out.contains("\"status\":\"ok\""), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestCliHostileInput)
#include "tst_app_cli_hostile_input.moc"
