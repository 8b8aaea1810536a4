// `hilbench tune` through the real binary: it improves the objective from Table 5's gains,
// the written config reproduces the reported metrics under --batch, PID gains tune too,
// --robust scores the worst point of a SPEC, and bad options exit 2 naming themselves.
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>

#include "cli_runner.h"
#include "test_files.h"

namespace {

constexpr const char* kMetrics[] = {"rms_error_deg", "max_error_deg", "ss_max_error_deg",
                                    "ise_deg2_s",    "itae_deg_s2",   "endstop_hits",
                                    "clipped_time_s"};

int progress_lines(const QString& err) {
    return static_cast<int>(err.split('\n')
                                .filter(QRegularExpression("^iteration +\\d+ +evals +"
                                                           "\\d+ +best "))
                                .size());
}

}  // namespace

class TstAppTune : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString path(const QString& name) const { return dir_.filePath(name); }

  private slots:
    void tuning_table5_improves_and_the_written_config_reproduces_it() {
        const CliResult r = run_hilbench(
            {"tune", "paper_backstepping_1", "--gains", "k_1,k_2,k_3,k_4,k_5", "--objective",
             "ss_max", "--max-evals", "30", "--jobs", "1", "--out", path("tuned.json")});
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        const QJsonObject s = last_json_line(r.out);
        QCOMPARE(s["status"].toString(), QString("ok"));
        QCOMPARE(s["metric"].toString(), QString("ss_max_error_deg"));
        QVERIFY(s["evals"].toInt() >= 30);
        QVERIFY(s["iterations"].toInt() >= 1);
        QCOMPARE(progress_lines(r.err), s["iterations"].toInt());
        const QJsonObject start = s["start"].toObject();
        const QJsonObject final = s["final"].toObject();
        QCOMPARE(start["gains"].toObject()["controller.gains.k_4"].toDouble(), 280.0);
        QVERIFY2(
            final["score"].toDouble() < start["score"].toDouble(),
            qPrintable(
                QString("%1 -> %2").arg(start["score"].toDouble()).arg(final["score"].toDouble())));
        QVERIFY(final["feasible"].toBool());

        // The start is Table 5 as --batch runs it; the written config is the final point.
        const QJsonObject table5 =
            last_json_line(run_hilbench({"--batch", ":/presets/paper_backstepping_1.json"}).out);
        const CliResult tuned = run_hilbench({"--batch", path("tuned.json")});
        QCOMPARE(tuned.exit_code, 0);
        const QJsonObject again = last_json_line(tuned.out);
        for (const char* metric : kMetrics) {
            QCOMPARE(start[metric].toDouble(), table5[metric].toDouble());
            QCOMPARE(final[metric].toDouble(), again[metric].toDouble());
        }
        QCOMPARE(final["score"].toDouble(), again["ss_max_error_deg"].toDouble());
    }

    void pid_gains_tune_and_the_others_stay() {
        const CliResult r =
            run_hilbench({"tune", ":/presets/paper_pid.json", "--gains", "k_P,controller.gains.k_D",
                          "--objective", "itae", "--max-evals", "25", "--out", path("pid.json")});
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        const QJsonObject s = last_json_line(r.out);
        QCOMPARE(s["controller"].toString(), QString("pid"));
        const QJsonObject final = s["final"].toObject();
        QCOMPARE(final["gains"].toObject().keys(),
                 (QStringList{"controller.gains.k_D", "controller.gains.k_P"}));
        QVERIFY(final["score"].toDouble() < s["start"].toObject()["score"].toDouble());
        const QJsonObject again = last_json_line(run_hilbench({"--batch", path("pid.json")}).out);
        QCOMPARE(again["controller"].toString(), QString("pid"));
        QCOMPARE(again["itae_deg_s2"].toDouble(), final["itae_deg_s2"].toDouble());
        // k_I was not tuned: the written config keeps Table 4's 265.
        const CliResult with_ki =
            run_hilbench({"--batch", path("pid.json"), "--set", "controller.gains.k_I=265"});
        QCOMPARE(last_json_line(with_ki.out)["itae_deg_s2"].toDouble(),
                 final["itae_deg_s2"].toDouble());
    }

    void robust_scores_the_worst_point_of_the_spec() {
        // Two masses, 1 s runs: the worst of them is what the tuner reports.
        write_file(path("robust.json"), R"({
            "base": "paper_backstepping_1",
            "set": {"simulation.duration_s": 1, "simulation.t_ss_s": 0.5},
            "grid": {"plant.parameters.m": [1.2, 1.8]}})");
        const CliResult r = run_hilbench(
            {"tune", "paper_backstepping_1", "--gains", "k_3,k_4", "--objective", "rms", "--robust",
             path("robust.json"), "--max-evals", "12", "--out", path("robust_out.json"), "--set",
             "simulation.duration_s=1", "--set", "simulation.t_ss_s=0.5"});
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        const QJsonObject s = last_json_line(r.out);
        QCOMPARE(s["aggregate"].toString(), QString("worst"));
        QCOMPARE(s["points"].toInt(), 2);
        const QJsonObject final = s["final"].toObject();
        QVERIFY(final["score"].toDouble() < s["start"].toObject()["score"].toDouble());
        // The same two points run by `sweep` over the tuned config: the worst row is final's.
        write_file(path("check.json"), QString(R"({"base": "%1",
            "grid": {"plant.parameters.m": [1.2, 1.8]}})")
                                           .arg(path("robust_out.json"))
                                           .toUtf8());
        QCOMPARE(run_hilbench({"sweep", path("check.json"), "--out", path("check.csv")}).exit_code,
                 0);
        const QList<double> rms = read_csv(path("check.csv")).column("rms_error_deg");
        QCOMPARE(rms.size(), 2);
        QCOMPARE(*std::max_element(rms.begin(), rms.end()), final["rms_error_deg"].toDouble());
        QCOMPARE(final["score"].toDouble(), final["rms_error_deg"].toDouble());

        const CliResult mean = run_hilbench(
            {"tune", "paper_backstepping_1", "--gains", "k_3", "--objective", "rms", "--robust",
             path("robust.json"), "--aggregate", "mean", "--max-evals", "4", "--set",
             "simulation.duration_s=1", "--set", "simulation.t_ss_s=0.5"});
        QCOMPARE(mean.exit_code, 0);
        const QJsonObject m = last_json_line(mean.out)["start"].toObject();
        QCOMPARE(last_json_line(mean.out)["aggregate"].toString(), QString("mean"));
        QVERIFY(m["score"].toDouble() < m["rms_error_deg"].toDouble());  // below the worst
    }

    void bad_options_exit_2_naming_the_option_and_what_is_allowed() {
        write_file(path("varies_k3.json"), R"({"base": "paper_backstepping_1",
            "grid": {"controller.gains.k_3": [100, 200]}})");
        const struct {
            QStringList args;
            QStringList said;
        } cases[] = {
            {{"tune", "paper_backstepping_1", "--objective", "iae"},
             {"--objective iae", "ise, itae, rms or ss_max"}},
            {{"tune", "paper_backstepping_1", "--gains", "k_1,k_9", "--objective", "ise"},
             {"--gains k_9", "backstepping", "k_1, k_2, k_3, k_4, k_5"}},
            {{"tune", "paper_pid", "--gains", "k_1", "--objective", "ise"},
             {"--gains k_1", "pid", "k_P, k_I, k_D"}},
            {{"tune", "paper_backstepping_1", "--gains", "k_2,k_2", "--objective", "ise"},
             {"--gains k_2", "twice"}},
            {{"tune", "paper_backstepping_1", "--objective", "ise", "--max-evals", "0"},
             {"--max-evals 0", "[1, 100000]"}},
            {{"tune", "paper_backstepping_1", "--objective", "ise", "--max-evals", "2.5"},
             {"--max-evals 2.5", "whole number"}},
            {{"tune", "paper_backstepping_1", "--objective", "ise", "--aggregate", "median"},
             {"--aggregate median", "worst or mean"}},
            {{"tune", "paper_backstepping_1", "--objective", "ise", "--jobs", "0"},
             {"--jobs 0", "[1, 1024] or all"}},
            {{"tune", "paper_backstepping_1", "--objective", "ise", "--frobnicate", "1"},
             {"--frobnicate", "--gains", "--objective", "--robust", "--max-evals", "--out"}},
            {{"tune", "paper_backstepping_1"}, {"--objective", "ise|itae|rms|ss_max"}},
            {{"tune", "open_loop_sine", "--objective", "ise"},
             {"open_loop", "no gains", "pid, backstepping"}},
            {{"tune", "paper_backstepping_1", "--objective", "ise", "--set",
              "controller.gains.k_3=-1"},
             {"controller.gains.k_3", "-1"}},
            {{"tune", "paper_backstepping_1", "--objective", "ise", "--set",
              "controller.gains.k_3=0"},
             {"--gains k_3", "positive"}},
            {{"tune", "paper_backstepping_1", "--gains", "k_3", "--objective", "ise", "--robust",
              path("varies_k3.json")},
             {"--robust", "controller.gains.k_3", "--gains tunes"}},
            {{"tune", "paper_backstepping_1", "--objective", "ise", "--robust", path("none.json")},
             {"--robust", "none.json"}},
        };
        for (const auto& c : cases) {
            const CliResult r = run_hilbench(c.args);
            QVERIFY2(r.exit_code == 2, qPrintable(c.args.join(' ') + " -> " + r.err));
            QVERIFY2(r.out.isEmpty(), qPrintable(r.out));
            for (const QString& word : c.said)
                QVERIFY2(r.err.contains(word), qPrintable(word + " not in: " + r.err));
        }
    }
};

QTEST_GUILESS_MAIN(TstAppTune)
#include "tst_app_tune.moc"
