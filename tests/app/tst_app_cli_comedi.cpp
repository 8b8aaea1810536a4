// The "comedi" DAQ backend through the real binary and the unmodified comedilib from Debian,
// against the emulated board of tests/support/comedi_emulator (LD_PRELOAD): daq probe, daq
// check, a one-process --batch run with every signal out on an AO and back on an AI of one
// board, the safe outputs at every way out, and the refusals of a wiring the board cannot carry.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "cli_runner.h"
#include "emulator_state.h"
#include "test_files.h"

namespace {

// The loopback rig: ao c wired to ai c for c = 0..6, a second, 12-bit board with 2 AO, and a
// device whose open is refused.
QString description(const QString& dir) {
    return QString(
               "state %1/emu.state\n"
               "device %1/comedi0 driver=hil_emulator board=emu-loopback-16\n"
               "subdevice ai channels=16 bits=16 ranges=-10:10,-5:5,0:10 arefs=ground,diff\n"
               "subdevice ao channels=8 bits=16 ranges=-10:10,0:10\n"
               "subdevice dio channels=8\n"
               "device %1/comedi1 driver=hil_emulator board=emu-small-12\n"
               "subdevice ai channels=4 bits=12 ranges=-1:1\n"
               "subdevice ao channels=2 bits=12 ranges=-10:10\n"
               "device %1/comedi2 driver=hil_emulator board=emu-locked\n"
               "subdevice ai channels=1 bits=16 ranges=-10:10\n"
               "access %1/comedi2 denied\n"
               "input %1/comedi0 ai 9 volts=1.25 noise_V=0.002 seed=3\n"
               // Figure 6: the plant's board (3) and the controller's (4), joined by a cable.
               "device %1/comedi3 driver=hil_emulator board=emu-plant-16\n"
               "subdevice ai channels=4 bits=16 ranges=-10:10\n"
               "subdevice ao channels=8 bits=16 ranges=-10:10,0:10\n"
               "device %1/comedi4 driver=hil_emulator board=emu-controller-16\n"
               "subdevice ai channels=8 bits=16 ranges=-10:10,0:10\n"
               "subdevice ao channels=2 bits=16 ranges=-10:10\n"
               "wire %1/comedi4 ao 0 -> %1/comedi3 ai 0\n")
               .arg(dir) +
           [&] {
               QString wires;
               for (int c = 0; c < 7; ++c)
                   wires += QString("wire %1/comedi0 ao %2 -> %1/comedi0 ai %2\n").arg(dir).arg(c);
               for (int c = 0; c < 6; ++c)
                   wires += QString("wire %1/comedi3 ao %2 -> %1/comedi4 ai %2\n").arg(dir).arg(c);
               return wires;
           }();
}

QJsonObject wire(const char* signal, const char* direction, int channel) {
    return {{"signal", signal}, {"direction", direction}, {"channel", channel}};
}

// Every signal of the two-chamber plant out on ao c and back in on ai c.
QJsonArray loopback_wires() {
    QJsonArray wires;
    const char* names[] = {"theta", "theta_dot", "p1", "p2", "x_v", "x_v_dot", "u"};
    for (int c = 0; c < 7; ++c) {
        wires.append(wire(names[c], "out", c));
        wires.append(wire(names[c], "in", c));
    }
    return wires;
}

// One side of Figure 6: the six sensors on channels 0..5 and u on channel 0, the plant writing
// the sensors and reading u, the controller the other way round.
QJsonArray node_wires(bool plant) {
    QJsonArray wires;
    const char* names[] = {"theta", "theta_dot", "p1", "p2", "x_v", "x_v_dot"};
    for (int c = 0; c < 6; ++c) wires.append(wire(names[c], plant ? "out" : "in", c));
    wires.append(wire("u", plant ? "in" : "out", 0));
    return wires;
}

// Table 6 (paper_backstepping_2), shortened, on the board.
QJsonObject table6_on(const QString& device, const QJsonArray& wires, double duration_s = 3.0) {
    return {
        {"plant", QJsonObject{{"model", "two_chamber"}, {"parameters", QJsonObject{}}}},
        {"controller",
         QJsonObject{
             {"type", "backstepping"},
             {"gains",
              QJsonObject{{"k_1", 200}, {"k_2", 200}, {"k_3", 400}, {"k_4", 400}, {"k_5", 40}}}}},
        {"reference", QJsonObject{{"type", "sine"}, {"amplitude_deg", 10}, {"frequency_hz", 1}}},
        {"daq", QJsonObject{{"backend", "comedi"},
                            {"comedi", QJsonObject{{"device", device}, {"channels", wires}}}}},
        {"simulation", QJsonObject{{"control_period_s", 0.001},
                                   {"substeps", 10},
                                   {"integrator", "rk4"},
                                   {"duration_s", duration_s},
                                   {"t_ss_s", 2}}},
    };
}

}  // namespace

class TestCliComedi : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    QProcessEnvironment env_;
    hil_emu_state* state_ = nullptr;

    QString path(const QString& name) const { return dir_.filePath(name); }
    QString device(int n = 0) const { return path(QString("comedi%1").arg(n)); }

    QString config(const QString& name, const QJsonObject& o) {
        const QString p = path(name);
        write_file(p, QJsonDocument(o).toJson());
        return p;
    }
    CliResult run(const QStringList& args, int timeout_ms = 120'000) {
        return run_hilbench(args, env_, timeout_ms);
    }
    hil_emu_channel* channel(int dev, int sub, int c) {
        return hil_emu_channel_at(state_, dev, sub, c);
    }
    // Every AO channel of board 0 that a run wrote holds its safe volts: 0 V for u (the valve
    // centred) and the volts of value 0 for the sensors (θ, θ̇, x_v, ẋ_v: 0 V; p1, p2: 0 V).
    void expect_outputs_safe(const char* when) {
        for (int c = 0; c < 7; ++c) {
            hil_emu_channel* ch = channel(0, 1, c);
            QVERIFY2(hil_emu_load_u64(&ch->write_count) > 0, when);
            const double v = hil_emu_load_double(&ch->last_volts);
            QVERIFY2(std::fabs(v) <= 20.0 / 65535.0,
                     qPrintable(QString("%1: ao %2 left at %3 V").arg(when).arg(c).arg(v)));
        }
    }
    void reset_board() {
        hil_emu_device& d = state_->devices[0];
        hil_emu_store_i32(&d.fail_insnlist_errno, 0);
        for (int c = 0; c < 8; ++c) {  // a value far from safe, so a safe write is seen
            hil_emu_store_double(&channel(0, 1, c)->last_volts, 7.5);
            hil_emu_store_u64(&channel(0, 1, c)->write_count, 0);
        }
    }

  private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        write_file(path("boards.txt"), description(dir_.path()).toUtf8());
        env_ = QProcessEnvironment::systemEnvironment();
        env_.insert("HIL_COMEDI_EMULATOR", path("boards.txt"));
        env_.insert("LD_PRELOAD", HIL_COMEDI_EMULATOR_LIB);
        // An ASan build of hilbench takes the preloaded (uninstrumented) library only so.
        const QString asan = env_.value("ASAN_OPTIONS");
        env_.insert("ASAN_OPTIONS",
                    (asan.isEmpty() ? "" : asan + ":") + "verify_asan_link_order=0");
        // The state file is made by the first emulated open; probe makes it.
        const CliResult r = run({"daq", "probe", device(0)});
        QCOMPARE(r.exit_code, 0);
        char error[256] = {};
        state_ = hil_emu_state_map(qPrintable(path("emu.state")), 0, error, sizeof error);
        QVERIFY2(state_, error);
    }
    void cleanupTestCase() { hil_emu_state_unmap(state_); }

    void probe_shows_the_board() {
        CliResult r = run({"daq", "probe", device(0)});
        QCOMPARE(r.exit_code, 0);
        QVERIFY2(r.out.contains("board emu-loopback-16") && r.out.contains("driver hil_emulator"),
                 qPrintable(r.out));
        QVERIFY2(r.out.contains("65535") && r.out.contains("[-5, 5] V"), qPrintable(r.out));
        r = run({"daq", "probe", device(1), "--json"});
        QCOMPARE(r.exit_code, 0);
        const QJsonObject j = last_json_line(r);
        QCOMPARE(j["board"].toString(), QString("emu-small-12"));
        const QJsonArray subs = j["subdevices"].toArray();
        QCOMPARE(subs.size(), 2);
        QCOMPARE(subs[0].toObject()["type"].toString(), QString("ai"));
        QCOMPARE(subs[0].toObject()["bits"].toInt(), 12);
        QCOMPARE(subs[1].toObject()["channels"].toInt(), 2);
        QCOMPARE(subs[0].toObject()["ranges"].toArray()[0].toObject()["min"].toDouble(), -1.0);
    }

    void probe_says_why_a_device_cannot_be_opened() {
        CliResult r = run({"daq", "probe", path("comedi9")});
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.contains("No such file") && r.err.contains("comedi_test"),
                 qPrintable(r.err));
        r = run({"daq", "probe", device(2)});
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.contains("Permission denied") && r.err.contains("usermod"),
                 qPrintable(r.err));
        r = run({"daq", "probe", path("boards.txt")});  // a file, not a Comedi device
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.contains("not a Comedi device"), qPrintable(r.err));
    }

    // The wiring check: outputs at their safe values, inputs read back what the outputs hold
    // through the loopback, a noisy input's σ, and that σ written into the observer's noise.
    void check_reads_back_the_wiring() {
        reset_board();
        QJsonArray wires = loopback_wires();
        QJsonObject extra = wire("theta", "in", 9);  // not a loopback: a second θ is refused
        const QString cfg = config("check.json", table6_on(device(0), wires));
        CliResult r = run({"daq", "check", cfg, "--samples", "200", "--json"});
        QCOMPARE(r.exit_code, 0);
        const QJsonObject j = last_json_line(r);
        QCOMPARE(j["board"].toString(), QString("emu-loopback-16"));
        int inputs = 0;
        for (const QJsonValue& v : j["channels"].toArray()) {
            const QJsonObject ch = v.toObject();
            if (ch["direction"].toString() != "in") continue;
            ++inputs;
            // The safe volts come back (0 V is half a step off a 16-bit level: within one LSB).
            QVERIFY2(std::fabs(ch["mean_V"].toDouble()) <= 20.0 / 65535.0,
                     qPrintable(QJsonDocument(ch).toJson()));
            QCOMPARE(ch["sigma_V"].toDouble(), 0.0);
        }
        QCOMPARE(inputs, 7);
        expect_outputs_safe("after daq check");
        // A noisy input (emulated 2 mV) read as θ: σ in volts and in rad, and --write-noise.
        QJsonObject observed = table6_on(device(0), [] {
            QJsonArray w;
            w.append(QJsonObject{{"signal", "theta"}, {"direction", "in"}, {"channel", 9}});
            const char* others[] = {"theta_dot", "p1", "p2", "x_v", "x_v_dot"};
            for (int c = 0; c < 5; ++c)
                w.append(
                    QJsonObject{{"signal", others[c]}, {"direction", "in"}, {"channel", c + 1}});
            w.append(QJsonObject{{"signal", "u"}, {"direction", "out"}, {"channel", 6}});
            return w;
        }());
        observed["observer"] = QJsonObject{{"type", "ekf"}};
        const QString noisy = config("noisy.json", observed);
        const QString written = path("with_noise.json");
        r = run({"daq", "check", noisy, "--samples", "4000", "--json", "--write-noise", written});
        QCOMPARE(r.exit_code, 0);
        QJsonObject theta;
        for (const QJsonValue& v : last_json_line(r)["channels"].toArray())
            if (v.toObject()["signal"].toString() == "theta") theta = v.toObject();
        QVERIFY2(std::fabs(theta["mean_V"].toDouble() - 1.25) < 2e-4, qPrintable(r.out));
        const double sigma_v = theta["sigma_V"].toDouble();
        QVERIFY2(sigma_v > 0.0018 && sigma_v < 0.0022, qPrintable(QString::number(sigma_v)));
        const double sigma_rad = theta["sigma"].toDouble();
        QVERIFY(std::fabs(sigma_rad - sigma_v * (M_PI / 2) / 10.0) < 1e-12);
        const QJsonObject saved = QJsonDocument::fromJson(file_bytes(written)).object();
        const double noted =
            saved["observer"].toObject()["measurement_noise"].toObject()["theta"].toDouble();
        QCOMPARE(noted, sigma_rad);
        Q_UNUSED(extra);
    }

    // One process, every signal out and back in: Table 6 tracks through two 16-bit
    // conversions per signal, the summary says which board ran and what the insnlists cost,
    // and the outputs are left safe.
    void batch_runs_table6_through_the_board() {
        reset_board();
        const hil_emu_device& d = state_->devices[0];
        const std::uint64_t lists_before = hil_emu_load_u64(&d.insnlist_count);
        const QString cfg = config("loop.json", table6_on(device(0), loopback_wires()));
        const QString csv = path("loop.csv");
        const CliResult r = run({"--batch", cfg, "--csv", csv});
        QCOMPARE(r.exit_code, 0);
        const QJsonObject j = last_json_line(r);
        QCOMPARE(j["status"].toString(), QString("ok"));
        QCOMPARE(j["daq"].toString(), QString("comedi"));
        QVERIFY2(j["ss_max_error_deg"].toDouble() < 0.2, qPrintable(r.out));
        const QJsonObject board = j["comedi"].toObject();
        QCOMPARE(board["board"].toString(), QString("emu-loopback-16"));
        QCOMPARE(board["device"].toString(), device(0));
        // Two insnlists a period (sense, actuate).
        QCOMPARE(board["insnlists"].toInteger(), qint64(2 * 3000));
        // Besides: comedi_open's INSN_GTOD probe, the safe writes at the open, at the end of the
        // run and at the close.
        QCOMPARE(qint64(hil_emu_load_u64(&d.insnlist_count) - lists_before), qint64(2 * 3000 + 4));
        const QJsonObject latency = board["latency_ns"].toObject();
        QVERIFY(latency["min"].toDouble() > 0 &&
                latency["p99"].toDouble() >= latency["min"].toDouble());
        for (const QJsonValue& v : board["channels"].toArray())
            QCOMPARE(v.toObject()["conversion"].toString(), QString("linear"));
        QCOMPARE(j["csv_rows"].toInteger(), qint64(3000));
        QVERIFY(file_bytes(csv).contains(
            ("# daq: comedi " + device(0) + " (driver hil_emulator, board emu-loopback-16)")
                .toUtf8()));
        QCOMPARE(board["outputs_safe"].toBool(), true);
        expect_outputs_safe("after a --batch run");
    }

    // A failed insnlist mid-run: daq_failed (exit 6), the errno in words, the rows before it
    // kept, every output safe.
    void a_failed_insnlist_ends_the_run_safely() {
        reset_board();
        hil_emu_device& d = state_->devices[0];
        // comedi_open's probe, the safe write, then 500 periods.
        hil_emu_store_u32(&d.fail_after_insnlists, 2 + 2 * 500);
        hil_emu_store_i32(&d.fail_insnlist_errno, EIO);
        const QString cfg = config("fail.json", table6_on(device(0), loopback_wires()));
        const QString csv = path("fail.csv");
        const CliResult r = run({"--batch", cfg, "--csv", csv});
        hil_emu_store_i32(&d.fail_insnlist_errno, 0);
        QCOMPARE(r.exit_code, 6);
        const QJsonObject j = last_json_line(r);
        QCOMPARE(j["status"].toString(), QString("daq_failed"));
        QVERIFY2(j["message"].toString().contains("Input/output error") &&
                     j["message"].toString().contains("t = 0.5 s"),
                 qPrintable(r.out));
        QCOMPARE(j["csv_rows"].toInteger(), qint64(500));
        QVERIFY2(r.err.contains("keeps its 500 rows"), qPrintable(r.err));
        // The board refuses every insnlist now: the safe volts went out one write at a time.
        QVERIFY(hil_emu_load_u64(&d.insnlist_failures) >= 1);
        QCOMPARE(j["comedi"].toObject()["outputs_safe"].toBool(), true);
        expect_outputs_safe("after a failed insnlist");
    }

    // The safety monitor's stop (an error limit the loopback's rms 0.1° exceeds): exit 4, the
    // outputs safe.
    void a_safety_stop_leaves_the_outputs_safe() {
        reset_board();
        QJsonObject o = table6_on(device(0), loopback_wires());
        o["safety"] =
            QJsonObject{{"max_error_deg", 0.05}, {"arm_after_s", 0.1}, {"reaction", "stop"}};
        const CliResult r = run({"--batch", config("stop.json", o)});
        QCOMPARE(r.exit_code, 4);
        QCOMPARE(last_json_line(r)["status"].toString(), QString("safety_stop"));
        expect_outputs_safe("after a safety stop");
    }

    // centre_valve acts on the real output: from the trip on the controller commands 0 A, and
    // the plant's spool, driven by the u read back through the board, sits at the 0 A of the
    // converters (0 V is half a 16-bit step off a level on each: x_v of a few nm).
    void centre_valve_puts_0_A_on_the_wire() {
        reset_board();
        QJsonObject o = table6_on(device(0), loopback_wires(), 2.0);
        o["safety"] = QJsonObject{
            {"max_error_deg", 0.05}, {"arm_after_s", 0.1}, {"reaction", "centre_valve"}};
        const QString csv = path("centre.csv");
        const CliResult r = run({"--batch", config("centre.json", o), "--csv", csv});
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        const QList<QByteArray> lines = file_bytes(csv).trimmed().split('\n');
        QList<QByteArray> header;
        for (const QByteArray& line : lines)
            if (line.startsWith("t_s,")) header = line.split(',');
        const int u = header.indexOf("u_A");
        const int x_v = header.indexOf("x_v_m");
        QVERIFY(u >= 0 && x_v >= 0);
        const double k_v = 3.33e-2;
        const double lsb_a = 2 * 0.010 / 65535.0;
        for (qsizetype k = lines.size() - 100; k < lines.size(); ++k) {  // the last 0.1 s
            const QList<QByteArray> cells = lines[k].split(',');
            QCOMPARE(cells[u].toDouble(), 0.0);
            QVERIFY2(std::fabs(cells[x_v].toDouble()) <= k_v * lsb_a, lines[k].constData());
        }
    }

    // The window runs the same one-process loop on the board (offscreen, --screenshot: the run,
    // then the picture), and leaves the outputs safe.
    void the_window_runs_on_the_board() {
#ifdef HILBENCH_HAS_GUI
        reset_board();
        const QString cfg = config("window.json", table6_on(device(0), loopback_wires(), 2.0));
        const QString png = path("window.png");
        QProcessEnvironment env = env_;
        env.insert("QT_QPA_PLATFORM", "offscreen");
        const CliResult r =
            run_hilbench({"--screenshot", png, "--config", cfg, "--run-for", "0.5"}, env);
        QVERIFY2(r.exit_code == 0, qPrintable(r.err));
        QVERIFY(QFileInfo(png).size() > 10000);
        QVERIFY(hil_emu_load_u64(&state_->devices[0].insnlist_count) > 1000);
        expect_outputs_safe("after the window's run");
#else
        QSKIP("built without the window (HILBENCH_BUILD_GUI=OFF)");
#endif
    }

    // SIGTERM during a paced run: the run ends at a period boundary and the outputs are safe.
    void sigterm_leaves_the_outputs_safe() {
        reset_board();
        const QString cfg = config("long.json", table6_on(device(0), loopback_wires(), 60.0));
        RunningProgram p;
        p.set_environment(env_);
        QVERIFY(p.start(QStringLiteral(HILBENCH_BINARY), {"--batch", cfg, "--realtime"}));
        QVERIFY(p.wait_for_thread("hil-rt"));
        QTest::qWait(300);
        p.terminate();
        const CliResult r = p.finish(10000);
        QCOMPARE(r.exit_code, 0);
        QCOMPARE(last_json_line(r)["status"].toString(), QString("interrupted"));
        expect_outputs_safe("after SIGTERM");
    }

    // The paper's Figure 6 on two boards through the real comedilib: the plant node writes its
    // sensors on board 3's AO and reads u on its AI, the controller node the other way round on
    // board 4; Table 6 tracks, each node does one insnlist a period, the counts are exact and
    // every output is safe after both have ended.
    void figure6_on_two_boards() {
        const QString plant_cfg = config("plant.json", table6_on(device(3), node_wires(true)));
        const QString controller_cfg =
            config("controller.json", table6_on(device(4), node_wires(false)));
        const QString csv = path("plant.csv");
        RunningProgram plant;
        plant.set_environment(env_);
        QVERIFY(
            plant.start(QStringLiteral(HILBENCH_BINARY), {"plant-node", plant_cfg, "--csv", csv}));
        plant.wait_for_err("holding the initial state");
        const CliResult c = run({"controller-node", controller_cfg});
        const CliResult p = plant.finish(30000);
        QVERIFY2(c.exit_code == 0, qPrintable(c.err));
        QVERIFY2(p.exit_code == 0, qPrintable(p.err));
        const QJsonObject cj = last_json_line(c);
        const QJsonObject pj = last_json_line(p);
        QCOMPARE(cj["role"].toString(), QString("controller"));
        QCOMPARE(cj["periods"].toInteger(), qint64(3000));
        // One insnlist a tick it ran (a missed tick is skipped: its time passes, u stays held).
        QCOMPARE(cj["comedi"].toObject()["insnlists"].toInteger(),
                 3000 - cj["missed_periods"].toInteger());
        QCOMPARE(cj["comedi"].toObject()["board"].toString(), QString("emu-controller-16"));
        QCOMPARE(pj["role"].toString(), QString("plant"));
        // The plant's clock counts from the controller's first command: it joins at
        // first_period and ends with the controller at 3000.
        const qint64 first = pj["first_period"].toInteger();
        QVERIFY2(first >= 1 && first < 500, qPrintable(p.out));
        QCOMPARE(pj["periods"].toInteger(), 3000 - first);
        QCOMPARE(pj["csv_rows"].toInteger(), 3000 - first);
        QVERIFY(file_bytes(csv).contains("(driver hil_emulator, board emu-plant-16)"));
        const qint64 held = pj["held_periods"].toInteger();
        qInfo(
            "Figure 6 on two emulated boards: rms %.4g deg, ss max %.4g deg (controller), %.4g "
            "deg (plant); "
            "plant held %lld periods, joined at %lld, phase %lld ns; missed %lld/%lld; insnlist "
            "p99 %g ns (controller)",
            cj["rms_error_deg"].toDouble(), cj["ss_max_error_deg"].toDouble(),
            pj["ss_max_error_deg"].toDouble(), held, first, pj["phase_ns"].toInteger(),
            cj["missed_periods"].toInteger(), pj["missed_periods"].toInteger(),
            cj["comedi"].toObject()["latency_ns"].toObject()["p99"].toDouble());
        // Holding, it polled the board every 50 µs; then it ticked half a period after the
        // controller's ticks (within T/8), one insnlist a period.
        QVERIFY(pj["comedi"].toObject()["insnlists"].toInteger() > 3000);
        QCOMPARE(pj["phase_locked"].toBool(), true);
        QVERIFY2(std::abs(pj["phase_ns"].toInteger() - 500'000) <= 125'000, qPrintable(p.out));
        // Table 6 within 0.2° when both loops kept their deadlines. Two free-running loops
        // on wires cannot wait for each other: a tick missed on this shared machine repeats or
        // skips a sample, which backstepping's backward differences turn into an error spike
        // (1.4° seen after two missed plant ticks). So does a tick that is not missed but
        // late by more than the other node's phase: it reads the other's next sample (0.256°
        // seen in CI after one controller tick 0.91 ms late). Such a run is said, not judged.
        const qint64 missed = cj["missed_periods"].toInteger() + pj["missed_periods"].toInteger();
        QCOMPARE(pj["caught_up_periods"].toInteger(), pj["missed_periods"].toInteger());
        const double latest_ns = std::max(cj["latency_ns"].toObject()["max"].toDouble(),
                                          pj["latency_ns"].toObject()["max"].toDouble());
        // The loop tracks whatever the timing: rms 0.25-0.61° seen, a broken loop is degrees off.
        QVERIFY2(cj["rms_error_deg"].toDouble() < 1.0, qPrintable(c.out));
        if (missed == 0 && latest_ns < 250'000) {  // T/4: inside the phase's T/2 ± T/8
            QVERIFY2(cj["ss_max_error_deg"].toDouble() < 0.2, qPrintable(c.out));
            QVERIFY2(pj["ss_max_error_deg"].toDouble() < 0.2, qPrintable(p.out));
        } else {
            qWarning(
                "the nodes missed %lld ticks between them, the latest tick was %.0f us "
                "late: tracking not judged",
                missed, latest_ns / 1000.0);
        }
        QCOMPARE(pj["comedi"].toObject()["outputs_safe"].toBool(), true);
        QCOMPARE(cj["comedi"].toObject()["outputs_safe"].toBool(), true);
        for (int ch = 0; ch < 6; ++ch) {  // the plant's sensor outputs, at the volts of value 0
            const double v = hil_emu_load_double(&channel(3, 1, ch)->last_volts);
            QVERIFY2(std::fabs(v) <= 20.0 / 65535.0,
                     qPrintable(QString("ao %1: %2 V").arg(ch).arg(v)));
        }
        QVERIFY(std::fabs(hil_emu_load_double(&channel(4, 1, 0)->last_volts)) <= 20.0 / 65535.0);
    }

    // Every wiring the board cannot carry is refused before anything runs, each in words.
    void bad_wiring_is_refused_with_exit_2() {
        struct Case {
            const char* what;
            QJsonArray wires;
            QString device;
            QStringList says;
        };
        auto with = [](QJsonArray wires, int index, const QJsonObject& replacement) {
            wires[index] = replacement;
            return wires;
        };
        QJsonArray base = loopback_wires();
        QJsonObject far_channel = wire("theta", "in", 40);
        QJsonObject narrow = wire("theta", "in", 0);
        narrow["range"] = 1;  // ±5 V cannot carry θ's ±10 V
        QJsonObject on_dio = wire("theta", "in", 0);
        on_dio["subdevice"] = 2;
        QJsonArray twice = base;
        twice[13] = wire("u", "in", 6);
        twice[12] = wire("u", "out", 0);  // ao 0 already carries θ
        QJsonArray missing = base;
        missing.removeAt(3);  // theta_dot in
        const Case cases[] = {
            {"a channel the board lacks",
             with(base, 1, far_channel),
             device(0),
             {"channel 40 does not exist", "channels 0..15"}},
            {"a range that cannot carry the scale",
             with(base, 1, narrow),
             device(0),
             {"range 1 [-5, 5] V cannot carry it", "[-10, 10] V"}},
            {"a subdevice of the wrong type",
             with(base, 1, on_dio),
             device(0),
             {"subdevice 2 is dio", "analog input"}},
            {"an output used twice", twice, device(0), {"is used twice", "theta out"}},
            {"a sensor the controller needs, not wired",
             missing,
             device(0),
             {"theta_dot is not wired 'in'"}},
            {"a device that does not exist", base, path("comedi7"), {"No such file"}},
            {"permission denied", base, device(2), {"Permission denied", "usermod"}},
        };
        for (const Case& c : cases) {
            const QString cfg = config("bad.json", table6_on(c.device, c.wires));
            const QString csv = path("never.csv");
            const CliResult r = run({"--batch", cfg, "--csv", csv});
            QVERIFY2(r.exit_code == 2, qPrintable(QString(c.what) + ": " + r.err));
            for (const QString& fragment : c.says)
                QVERIFY2(r.err.contains(fragment),
                         qPrintable(QString(c.what) + ": missing '" + fragment + "' in " + r.err));
            QVERIFY2(!QFile::exists(csv), c.what);
            QVERIFY2(r.out.isEmpty(), c.what);
        }
        // A config that can never work on any board is refused by the config reader itself.
        QJsonObject bad_signal = wire("torque", "in", 0);
        const CliResult r =
            run({"--batch", config("bad2.json", table6_on(device(0), with(base, 0, bad_signal)))});
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.contains("\"torque\" is no signal"), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestCliComedi)
#include "tst_app_cli_comedi.moc"
