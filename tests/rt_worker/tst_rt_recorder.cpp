#include <QtTest>
#include <stdexcept>
#include <thread>
#include <vector>

#include "rt_worker/recorder.h"

using hil::Sample;
using hil::rt::Recorder;
using hil::rt::SampleRing;

class TestRecorder : public QObject {
    Q_OBJECT

  private slots:
    // A producer that never overfills the ring: every row reaches the sink, in order.
    void deliversEveryRowInOrder() {
        constexpr int kRows = 30'000;
        SampleRing ring(1024);
        std::vector<double> seen;
        seen.reserve(kRows);
        Recorder recorder(ring, [&](const Sample& s) { seen.push_back(s.t_s); });
        recorder.start();
        QVERIFY(recorder.running());
        for (int i = 0; i < kRows; ++i) {
            while (ring.write_available() == 0)
                std::this_thread::sleep_for(std::chrono::microseconds(200));
            Sample s;
            s.t_s = i;
            QVERIFY(ring.push(s));
        }
        const auto report = recorder.stop();  // drains what is still in the ring
        QVERIFY(!recorder.running());
        QCOMPARE(report.rows, std::uint64_t{kRows});
        QCOMPARE(report.lost, std::uint64_t{0});
        QVERIFY(report.continuous);
        QCOMPARE(QString::fromStdString(report.text()), QString("30000 rows, continuous"));
        QCOMPARE(seen.size(), std::size_t{kRows});
        for (int i = 0; i < kRows; ++i)
            QCOMPARE(seen[static_cast<std::size_t>(i)], static_cast<double>(i));
    }

    // Stop drains fully: rows pushed just before stop() are not left behind.
    void stopDrainsWhatIsLeft() {
        SampleRing ring(5000);
        std::uint64_t sunk = 0;
        Recorder recorder(
            ring, [&](const Sample&) { ++sunk; }, std::chrono::milliseconds(50));
        recorder.start();
        for (int i = 0; i < 4000; ++i) QVERIFY(ring.push(Sample{}));
        const auto report = recorder.stop();
        QCOMPARE(report.rows, std::uint64_t{4000});
        QCOMPARE(sunk, std::uint64_t{4000});
        QVERIFY(report.continuous);
        QCOMPARE(ring.read_available(), std::size_t{0});
    }

    // A ring that overflowed before the recorder ran, and again at the tail: both losses counted.
    void reportsLostRows() {
        SampleRing ring(16);
        for (int i = 0; i < 1000; ++i) ring.push(Sample{});  // 16 kept, 984 dropped
        Recorder recorder(ring, nullptr);
        recorder.start();
        while (ring.read_available() > 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        for (int i = 0; i < 40; ++i) ring.push(Sample{});  // may overflow again, at the tail
        const auto report = recorder.stop();
        QCOMPARE(report.ring_overruns, ring.overruns());
        QVERIFY(report.ring_overruns >= 984);
        QCOMPARE(report.rows + report.lost, std::uint64_t{1040});
        QCOMPARE(report.lost, report.ring_overruns);
        QVERIFY(!report.continuous);
        QVERIFY2(
            QString::fromStdString(report.text()).contains(QString("%1 lost").arg(report.lost)),
            report.text().c_str());
    }

    void sinkFailureIsReportedAndDrainingGoesOn() {
        SampleRing ring(64);
        int calls = 0;
        Recorder recorder(ring, [&](const Sample& s) {
            ++calls;
            if (s.sequence == 5) throw std::runtime_error("disk full");
        });
        recorder.start();
        for (int i = 0; i < 20; ++i) QVERIFY(ring.push(Sample{}));
        const auto report = recorder.stop();
        QCOMPARE(calls, 6);  // the sink is not called again after it failed
        QCOMPARE(report.rows, std::uint64_t{20});
        QCOMPARE(report.lost, std::uint64_t{0});
        QVERIFY(!report.continuous);
        QCOMPARE(QString::fromStdString(report.sink_error), QString("disk full"));
        QVERIFY(QString::fromStdString(report.text()).contains("sink failed: disk full"));
    }

    void startsOnce() {
        SampleRing ring(4);
        Recorder recorder(ring, nullptr);
        recorder.start();
        QVERIFY_THROWS_EXCEPTION(std::logic_error, recorder.start());
        QVERIFY(recorder.stop().continuous);
    }
};

QTEST_GUILESS_MAIN(TestRecorder)
#include "tst_rt_recorder.moc"
