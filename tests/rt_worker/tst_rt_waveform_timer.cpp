#include <QtTest>
#include <algorithm>
#include <atomic>

#include "rt_test_config.h"
#include "rt_worker/waveform_timer_test.h"

namespace {

// Each edge is stamped at deadline + wake-up latency + part of the step, so the average over
// `cycles` periods can differ from the nominal one by at most (max latency + max compute)/cycles —
// and only upwards beyond that when periods were missed (a skipped slot lengthens a cycle).
void verify_average(const hil::rt::WaveformTimerResult& r) {
    const double slack_ns = static_cast<double>(r.timing.latency.max_ns + r.timing.compute.max_ns) /
                            static_cast<double>(r.cycles);
    const auto detail = QString("average %1 ns, nominal %2 ns, slack %3 ns, missed %4")
                            .arg(r.average_ns)
                            .arg(r.nominal_period_ns)
                            .arg(slack_ns)
                            .arg(r.timing.missed_periods);
    QVERIFY2(r.average_ns >= static_cast<double>(r.nominal_period_ns) - slack_ns,
             qPrintable(detail));
    if (r.timing.missed_periods == 0) {
        QVERIFY2(r.average_ns <= static_cast<double>(r.nominal_period_ns) + slack_ns,
                 qPrintable(detail));
    }
}

}  // namespace

using hil::rt::run_waveform_timer_test;
using hil::rt::Waveform;
using hil::rt::WaveformTimerConfig;

class TestWaveformTimer : public QObject {
    Q_OBJECT

  private slots:
    // Table 2, row 1: timer 1 ms, square wave of period 2 ms.
    void squareWaveHasTwicetheTimerPeriod() {
        WaveformTimerConfig c;
        c.rt = test_rt_config(1'000'000);
        c.waveform = Waveform::square;
        c.duration_ns = 500'000'000;
        std::uint64_t writes = 0, toggles_wrong = 0;
        double last = 0.0;
        c.write_output = [&](double v) {
            if (writes > 0 && v == last) ++toggles_wrong;
            last = v;
            ++writes;
        };
        const auto r = run_waveform_timer_test(c);
        qInfo("%s", r.text().c_str());
        QCOMPARE(r.nominal_period_ns, std::int64_t{2'000'000});
        QCOMPARE(writes, r.timing.periods_run);
        QCOMPARE(toggles_wrong, std::uint64_t{0});
        QCOMPARE(r.cycles, (r.timing.periods_run - 1) / 2);  // rising edges at steps 0, 2, 4, ...
        QVERIFY(r.cycles >= 200);
        QVERIFY(r.min_ns > 0 && r.min_ns <= r.average_ns && r.average_ns <= r.max_ns);
        verify_average(r);
        if (r.timing.missed_periods == 0) {
            // no miss means every step started less than one period late: a cycle is 2 ms ± 1 ms
            QVERIFY(r.max_ns < 3'000'000 && r.min_ns > 1'000'000);
        }
    }

    // Table 2, last row: timer 1 ms, sine of 56 samples, period 56 ms.
    void sineWaveOf56SamplesHas56TimesThePeriod() {
        WaveformTimerConfig c;
        c.rt = test_rt_config(1'000'000);
        c.waveform = Waveform::sine;
        c.duration_ns = 600'000'000;
        double min_v = 1, max_v = -1;
        c.write_output = [&](double v) {
            min_v = std::min(min_v, v);
            max_v = std::max(max_v, v);
        };
        const auto r = run_waveform_timer_test(c);
        qInfo("%s", r.text().c_str());
        QCOMPARE(r.nominal_period_ns, std::int64_t{56'000'000});
        QCOMPARE(r.cycles, (r.timing.periods_run - 1) / 56);
        QVERIFY(r.cycles >= 9);
        QVERIFY(max_v > 0.99 && min_v < -0.99);
        verify_average(r);
        QVERIFY(r.min_ns <= r.average_ns && r.average_ns <= r.max_ns);
        const QString json = "{" + QString::fromStdString(r.json_fields()) + "}";
        QJsonParseError error{};
        const auto o = QJsonDocument::fromJson(json.toUtf8(), &error).object();
        QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(json));
        QCOMPARE(o["waveform"].toString(), QString("sine"));
        QCOMPARE(o["cycles"].toInteger(), static_cast<qint64>(r.cycles));
    }

    // Table 2, row 2: "square wave (calculated load)": the load runs once per period, before
    // the write, and the generated period stays 2T.
    void loadRunsOncePerPeriodBeforeTheWrite() {
        WaveformTimerConfig c;
        c.rt = test_rt_config(1'000'000);
        c.waveform = Waveform::square;
        c.duration_ns = 300'000'000;
        std::uint64_t loads = 0, writes = 0, out_of_order = 0, index_jumps = 0;
        std::uint64_t last_index = 0;
        c.load = [&](std::uint64_t period_index) {
            if (loads != writes) ++out_of_order;
            if (loads > 0 && period_index <= last_index) ++index_jumps;
            last_index = period_index;
            ++loads;
            volatile double work = 0.0;  // a little work, as a model step would do
            for (int i = 0; i < 1000; ++i) work = work + 1e-3;
        };
        c.write_output = [&](double) {
            ++writes;
            if (writes != loads) ++out_of_order;
        };
        const auto r = run_waveform_timer_test(c);
        qInfo("%s", r.text().c_str());
        QVERIFY(r.loaded);
        QCOMPARE(r.waveform_label(), std::string("Square wave (calculated load)"));
        QCOMPARE(loads, r.timing.periods_run);
        QCOMPARE(writes, loads);
        QCOMPARE(out_of_order, std::uint64_t{0});
        QCOMPARE(index_jumps, std::uint64_t{0});  // period_index grows with every step
        QCOMPARE(r.nominal_period_ns, std::int64_t{2'000'000});
        QVERIFY(r.cycles >= 100);
        verify_average(r);
        const QString json = "{" + QString::fromStdString(r.json_fields()) + "}";
        QCOMPARE(QJsonDocument::fromJson(json.toUtf8()).object()["load"].toBool(), true);
    }

    void badConfigurationsAreRefused() {
        WaveformTimerConfig c;
        c.rt = test_rt_config(1'000'000);
        c.duration_ns = 0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, run_waveform_timer_test(c));
        c.duration_ns = 10'000'000;
        c.waveform = Waveform::sine;
        c.sine_samples_per_cycle = 3;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, run_waveform_timer_test(c));
        c.sine_samples_per_cycle = 56;
        c.rt.period_ns = 1;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, run_waveform_timer_test(c));
    }
};

QTEST_GUILESS_MAIN(TestWaveformTimer)
#include "tst_rt_waveform_timer.moc"
