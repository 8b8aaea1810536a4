// The comedi backend's pieces in-process: the wiring checked against a board description (no
// board needed), and, against the emulated board (LD_PRELOAD, set by CTest), the one-process
// path's exchanges: values back through two 16-bit conversions, clipping counted, and no
// allocation in sense()/actuate().
#include <QtTest>
#include <cmath>
#include <memory>

#include "alloc_counter.h"
#include "core/units.h"
#include "daq/comedi_signal_path.h"
#include "daq/comedi_wiring.h"

using namespace hil;
using namespace hil::daq;

namespace {

ComediBoardInfo two_range_board() {
    ComediBoardInfo b;
    b.device = "/dev/comedi9";
    b.board = "paper";
    ComediSubdeviceInfo ai;
    ai.index = 0;
    ai.type = 1;  // COMEDI_SUBD_AI
    ai.type_name = "ai";
    ai.channels = 4;
    ai.maxdata = 65535;
    ai.ranges = {{-10, 10, "V"}, {-5, 5, "V"}, {0, 10, "V"}};
    ComediSubdeviceInfo ao = ai;
    ao.index = 1;
    ao.type = 2;  // COMEDI_SUBD_AO
    ao.type_name = "ao";
    ao.channels = 2;
    b.subdevices = {ai, ao};
    return b;
}

WireSpec spec(const char* signal, WireDirection d, int channel) {
    WireSpec w;
    w.signal = *WireSignal::from_name(signal);
    w.direction = d;
    w.channel = channel;
    return w;
}

constexpr std::uint8_t kTheta = 1u << static_cast<unsigned>(Sensor::theta);

}  // namespace

class TestComediIo : public QObject {
    Q_OBJECT

  private slots:
    // The narrowest range that carries the scale, the first subdevice of the right type, the
    // safe volts of value 0.
    void wiring_defaults() {
        ComediSpec s;
        s.wires = {spec("theta", WireDirection::in, 1), spec("u", WireDirection::out, 0)};
        SignalScale narrow{{-4, 4}, {-1, 1}};
        s.wires[0].scale = narrow;
        const auto wires =
            resolve_wiring(two_range_board(), s, WiringParams{}, WireRole::controller, kTheta);
        QCOMPARE(int(wires.size()), 2);
        QCOMPARE(wires[0].subdevice, 0);
        QCOMPARE(wires[0].range, 1);  // ±5 V carries ±4 V; ±10 V would too, coarser
        QCOMPARE(wires[1].subdevice, 1);
        QCOMPARE(wires[1].range, 0);
        QCOMPARE(wires[1].safe_v, 0.0);
        // p1's 0–10 V scale takes the unipolar range.
        ComediSpec p;
        p.wires = {spec("p1", WireDirection::in, 0), spec("theta", WireDirection::in, 1),
                   spec("u", WireDirection::out, 0)};
        const auto pw = resolve_wiring(two_range_board(), p, WiringParams{}, WireRole::controller,
                                       kTheta | (1u << static_cast<unsigned>(Sensor::p1)));
        QCOMPARE(pw[0].range, 2);
    }

    // Every problem is said at once, naming the wire.
    void wiring_problems_are_said_together() {
        ComediSpec s;
        s.wires = {spec("theta", WireDirection::out, 0), spec("u", WireDirection::out, 5),
                   spec("u", WireDirection::out, 1)};
        try {
            resolve_wiring(two_range_board(), s, WiringParams{}, WireRole::controller, kTheta);
            QFAIL("accepted");
        } catch (const ComediError& e) {
            const QString text = e.what();
            QVERIFY(e.bad_input());
            QVERIFY2(text.contains("channels[0] (theta out): the controller side"), e.what());
            QVERIFY2(text.contains("channels[1] (u out): channel 5 does not exist"), e.what());
            QVERIFY2(text.contains("channels[2] (u out): u out is wired already"), e.what());
            QVERIFY2(text.contains("theta is not wired 'in'"), e.what());
        }
    }

    // Through the emulated loopback board: θ and u come back within a 16-bit step of each
    // conversion, a θ beyond the scale's ±90° clips and is counted, and the exchanges allocate
    // nothing.
    void loopback_path_reads_back_and_does_not_allocate() {
        ComediSpec s;
        s.device = HIL_EMU_DEVICE;
        s.wires = {spec("theta", WireDirection::out, 0), spec("theta", WireDirection::in, 0),
                   spec("u", WireDirection::out, 1), spec("u", WireDirection::in, 1)};
        auto board = std::make_unique<ComediBoard>(s.device);
        auto wires = resolve_wiring(board->info(), s, WiringParams{}, WireRole::loopback, kTheta);
        ComediSignalPath path(std::make_unique<ComediIo>(std::move(board), std::move(wires)), 0.75);
        Measurement truth;
        truth.theta_rad = 0.3;
        const double step_rad = (kPi / 2) / 32767.5;  // one 16-bit step of ±90° on ±10 V
        QVERIFY(std::fabs(path.sense(truth).theta_rad - 0.3) <= 2 * step_rad);
        QVERIFY(std::isnan(path.sense(truth).p1_pa));  // not wired
        QVERIFY(std::fabs(path.actuate(0.004) - 0.004) <= 2 * 0.010 / 32767.5);
        truth.theta_rad = 2.0;  // beyond +90°: the AO clips at +10 V and the AI reads its top
        QVERIFY(std::fabs(path.sense(truth).theta_rad - kPi / 2) <= 2 * step_rad);
        QVERIFY(path.io().clipped_outputs() >= 1);
        std::uint64_t allocations = 0;
        {
            hil::test::AllocationCounter counter;
            for (int k = 0; k < 1000; ++k) {
                truth.theta_rad = 0.001 * k;
                path.sense(truth);
                path.actuate(1e-5 * k);
            }
            allocations = counter.count();
        }
        QCOMPARE(allocations, std::uint64_t{0});
        QVERIFY(!path.failed());
        QCOMPARE(path.io().exchanges(), std::uint64_t{2 * 1000 + 4});
    }
};

QTEST_GUILESS_MAIN(TestComediIo)
#include "tst_daq_comedi_io.moc"
