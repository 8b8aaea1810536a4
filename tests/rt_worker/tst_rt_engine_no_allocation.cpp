// The running RunEngine allocates nothing on its RT thread: the whole real loop — the two-chamber
// plant, backstepping, the `sim` DAQ path through the paper's 16-bit cards, the metrics, the
// record ring drained by a recorder thread, a live ring, and LiveSettings arriving through the
// mailbox while it runs — paced at 1 ms, with the counting allocator of alloc_counter.h. The
// RT thread marks itself through EngineOptions::on_rt_thread_start.
#include <QtTest>
#include <atomic>
#include <chrono>
#include <thread>

#include "alloc_counter.h"
#include "app/daq_setup.h"
#include "app/run_config.h"
#include "core/controllers/backstepping.h"
#include "rt_test_config.h"
#include "rt_worker/run_engine.h"

namespace counter = hil::test;
using namespace std::chrono_literals;

namespace {

hil::RunConfig wired_config() {
    hil::RunConfig config;  // two_chamber, backstepping (Table 6), the paper's sine
    config.daq.backend = hil::daq::Backend::Sim;
    config.daq.profile = "usb-5817+usb-5817+usb-5820";
    config.daq.ai_noise_v = 1e-3;  // the noise generator runs in the loop too
    config.daq.ao_noise_v = 1e-3;
    config.duration_s = 60.0;
    return config;
}

hil::rt::EngineOptions paced_options() {
    hil::rt::EngineOptions options;
    options.rt = test_rt_config(1'000'000);
    options.periods = 0;  // until stopped
    options.record = true;
    options.live_ring_capacity = 4096;
    options.on_rt_thread_start = [] { counter::mark_rt_thread(true); };
    return options;
}

struct Observed {
    std::atomic<std::uint64_t> rows{0};
    std::atomic<std::uint32_t> last_generation{0};
};

}  // namespace

class TestEngineNoAllocation : public QObject {
    Q_OBJECT

  private slots:
    // The control: the hook runs on the RT thread and what it allocates there is counted.
    void hookMarksTheRtThreadAndItsAllocationsCount() {
        auto options = paced_options();
        options.on_rt_thread_start = [] {
            counter::mark_rt_thread(true);
            void* volatile p = ::operator new(32);
            ::operator delete(p);
        };
        options.record = false;
        counter::open_window();
        hil::rt::RunEngine engine(hil::app::make_wired_setup(wired_config()), options);
        engine.start();
        while (engine.periods_done() < 5) std::this_thread::sleep_for(1ms);
        counter::close_window();
        engine.request_stop();
        engine.wait();
        QVERIFY2(counter::rt_allocations() >= 1, "the hook's allocation was not counted");
        QVERIFY(!counter::is_rt_thread());  // the mark is the RT thread's alone
    }

    // Backstepping, and the adaptive design (its estimates learning, through the command
    // filters too) with its gains changing live.
    void runningEngineAllocatesNothing_data() {
        QTest::addColumn<hil::ControllerKind>("controller");
        QTest::addColumn<bool>("command_filter");
        QTest::newRow("backstepping") << hil::ControllerKind::Backstepping << false;
        QTest::newRow("adaptive") << hil::ControllerKind::AdaptiveBackstepping << false;
        QTest::newRow("adaptive, command filter")
            << hil::ControllerKind::AdaptiveBackstepping << true;
    }

    void runningEngineAllocatesNothing() {
        QFETCH(hil::ControllerKind, controller);
        QFETCH(bool, command_filter);
        hil::RunConfig config = wired_config();
        config.controller = controller;
        if (command_filter) config.derivatives.kind = hil::DerivativeKind::CommandFilter;
        hil::rt::RunEngine engine(hil::app::make_wired_setup(config), paced_options());
        Observed seen;
        engine.start();
        engine.attach_recorder([&seen](const hil::Sample& s) {
            seen.rows.fetch_add(1, std::memory_order_relaxed);
            seen.last_generation.store(s.settings_generation, std::memory_order_relaxed);
        });
        hil::LiveSettings live = hil::live_settings(config);  // built outside the window
        std::this_thread::sleep_for(50ms);                    // warm up outside the window

        const std::uint64_t periods_before = engine.periods_done();
        const std::uint64_t rows_before = seen.rows.load();
        counter::open_window();
        int posts = 0;
        for (auto start = std::chrono::steady_clock::now();
             std::chrono::steady_clock::now() - start < 500ms; ++posts) {
            live.controller.gains[hil::BacksteppingGain::k_1] =
                200.0 + posts % 10;  // gains change while it runs
            live.reference.amplitude = (10.0 + (posts % 3)) * 3.14159265358979 / 180.0;
            engine.post(live);
            std::this_thread::sleep_for(5ms);
        }
        counter::close_window();
        const std::uint64_t periods_in_window = engine.periods_done() - periods_before;
        const std::uint64_t allocations = counter::rt_allocations();

        engine.request_stop();
        const hil::rt::EngineResult result = engine.wait();
        qInfo(
            "%llu periods and %d LiveSettings posts in the window, %llu allocator calls on the RT "
            "thread (malloc counted: %s); %s; %s",
            static_cast<unsigned long long>(periods_in_window), posts,
            static_cast<unsigned long long>(allocations),
            counter::kCountsMalloc ? "yes" : "no, sanitizer build", result.rt.text().c_str(),
            result.recorder.text().c_str());
        QVERIFY2(periods_in_window >= 400, "the loop must really run, paced, in the window");
        QVERIFY2(seen.rows.load() - rows_before >= 300, "the recorder must drain in the window");
        QVERIFY2(seen.last_generation.load() >= 50, "the mailbox must deliver settings");
        QVERIFY(result.state == hil::rt::EngineState::Stopped);
        QVERIFY(result.recorder.continuous);
        QCOMPARE(allocations, std::uint64_t{0});
    }

    // The same with the measurement filters and the EKF observer on (θ, p1, p2, x_v sensed,
    // so θ̇ and ẋ_v come from the estimate), and live settings arriving.
    void runningEngineWithFiltersAndObserverAllocatesNothing() {
        hil::RunConfig config = wired_config();
        config.filters[static_cast<std::size_t>(hil::Sensor::p1)] = {hil::LowPassKind::SecondOrder,
                                                                     200.0};
        config.filters[static_cast<std::size_t>(hil::Sensor::theta)] = {
            hil::LowPassKind::FirstOrder, 300.0};
        config.observer.kind = hil::ObserverKind::Ekf;
        for (hil::Sensor s :
             {hil::Sensor::theta, hil::Sensor::p1, hil::Sensor::p2, hil::Sensor::x_v})
            config.observer.sensed[static_cast<std::size_t>(s)] = true;
        config.observer.default_measurement_noise = hil::app::daq_measurement_noise(config);
        hil::rt::RunEngine engine(hil::app::make_wired_setup(config), paced_options());
        Observed seen;
        engine.start();
        engine.attach_recorder([&seen](const hil::Sample& s) {
            if (s.estimated) seen.rows.fetch_add(1, std::memory_order_relaxed);
        });
        hil::LiveSettings live = hil::live_settings(config);
        std::this_thread::sleep_for(50ms);

        const std::uint64_t periods_before = engine.periods_done();
        counter::open_window();
        for (auto start = std::chrono::steady_clock::now();
             std::chrono::steady_clock::now() - start < 500ms;) {
            live.controller.model.m = 6.4 + 0.01 * static_cast<double>(seen.rows.load() % 3);
            engine.post(live);  // the observer's model follows the controller's
            std::this_thread::sleep_for(5ms);
        }
        counter::close_window();
        const std::uint64_t periods_in_window = engine.periods_done() - periods_before;
        const std::uint64_t allocations = counter::rt_allocations();
        engine.request_stop();
        const hil::rt::EngineResult result = engine.wait();
        qInfo("%llu periods with the EKF in the window, %llu allocator calls on the RT thread",
              static_cast<unsigned long long>(periods_in_window),
              static_cast<unsigned long long>(allocations));
        QVERIFY2(periods_in_window >= 400, "the loop must really run, paced, in the window");
        QVERIFY2(seen.rows.load() >= 300, "the samples must carry the observer's estimate");
        QVERIFY(result.state == hil::rt::EngineState::Stopped);
        QCOMPARE(allocations, std::uint64_t{0});
    }
};

QTEST_GUILESS_MAIN(TestEngineNoAllocation)
#include "tst_rt_engine_no_allocation.moc"
