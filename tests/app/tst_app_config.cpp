// The config layer in-process: save → load gives the same run; --set paths; presets.
#include <QTemporaryDir>
#include <QtTest>

#include "app/batch_run.h"
#include "app/config_json.h"
#include "app/json_reader.h"
#include "app/run_summary.h"
#include "core/controllers/backstepping.h"
#include "core/controllers/pid.h"
#include "daq/backend.h"

using namespace hil;
using namespace hil::app;

class TestConfig : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

  private slots:
    void presets_are_there_and_valid() {
        const QStringList names = preset_names();
        for (const char* name :
             {"paper_pid", "paper_backstepping_1", "paper_backstepping_2", "open_loop_sine"}) {
            QVERIFY2(names.contains(name), name);
            QStringList errors;
            QVERIFY2(load_config(preset_path(name), {}, &errors), qPrintable(errors.join('\n')));
        }
        QStringList errors;
        const auto pid = load_config(preset_path("paper_pid"), {}, &errors);
        QCOMPARE(pid->controller, ControllerKind::Pid);
        QCOMPARE(pid->gains.get(ControllerKind::Pid)[PidGain::k_I], 265.0);
        const auto t5 = load_config(preset_path("paper_backstepping_1"), {}, &errors);
        QCOMPARE(t5->gains.get(ControllerKind::Backstepping)[BacksteppingGain::k_4], 280.0);
        const auto open = load_config(preset_path("open_loop_sine"), {}, &errors);
        QCOMPARE(open->stimulus.shape.amplitude, 1e-4);
        QCOMPARE(open->duration_s, 5.0);
    }

    // Every name of every enum's table is read by --set and written back by save, and a bad
    // one is refused listing exactly the table's names (udp included for the DAQ backend).
    void every_enum_name_reads_and_saves() {
        const auto write_recording = [this] {
            const QString path = dir_.filePath("replay.csv");
            QFile file(path);
            if (file.open(QIODevice::WriteOnly)) file.write("t_s,u_A\n0,0\n5,0\n");
            return path;
        };
        const QString empty = dir_.filePath("empty.json");
        QFile file(empty);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("{}");
        file.close();
        auto check = [&](const QString& key, const QStringList& names, auto value_of_config) {
            for (const QString& name : names) {
                QStringList errors, sets{key + "=" + name};
                // A replay needs its recording (two rows 5 s apart: the run's 5 s covered).
                if (key == "controller.type" && name == "replay")
                    sets << "controller.replay.path=" + write_recording();
                const auto config = load_config(empty, sets, &errors);
                QVERIFY2(config, qPrintable(key + "=" + name + ": " + errors.join('\n')));
                QCOMPARE(value_of_config(*config), name);
                const QString path = dir_.filePath("names.json");
                QString error;
                QVERIFY2(save_config(*config, path, &error), qPrintable(error));
                const auto again = load_config(path, {}, &errors);
                QVERIFY2(again, qPrintable(errors.join('\n')));
                QCOMPARE(value_of_config(*again), name);
            }
            QStringList errors;
            QVERIFY(!load_config(empty, {key + "=nope"}, &errors));
            QVERIFY2(errors.join('\n').contains("is not one of: " + names.join(", ")),
                     qPrintable(errors.join('\n')));
        };
        check("plant.model", qt_names<PlantKind>(),
              [](const RunConfig& c) { return qt_name(c.plant_model); });
        check("controller.type", qt_names<ControllerKind>(),
              [](const RunConfig& c) { return qt_name(c.controller); });
        check("simulation.integrator", qt_names<IntegratorKind>(),
              [](const RunConfig& c) { return qt_name(c.integrator.kind); });
        // comedi needs its wires (daq.comedi.channels): its round trip is its own case below.
        check("daq.backend", QStringList{"ideal", "sim", "udp"},
              [](const RunConfig& c) { return qt_name(c.daq.backend); });
        QCOMPARE(qt_names<daq::Backend>(), (QStringList{"ideal", "sim", "udp", "comedi"}));
        QCOMPARE(qt_names<WaveKind>(), (QStringList{"sine", "step", "square", "chirp", "csv"}));
    }

    // A comedi wiring reads and saves back the same, every optional field included, and one
    // without wires is refused saying what to give.
    void a_comedi_wiring_reads_and_saves_back() {
        const QString path = dir_.filePath("comedi.json");
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(R"({"daq": {"backend": "comedi", "comedi": {"device": "/dev/comedi3",
            "channels": [
              {"signal": "theta", "direction": "in", "channel": 2, "subdevice": 0,
               "range": {"min_V": -5, "max_V": 5}, "aref": "diff",
               "scale": {"volts": [-5, 5], "value": [-1, 1]},
               "calibration": {"gain": 1.01, "offset_V": -0.002}},
              {"signal": "u", "direction": "out", "channel": 1, "range": 0, "safe_V": 0.25}]}}})");
        file.close();
        QStringList errors;
        const auto config = load_config(path, {}, &errors);
        QVERIFY2(config, qPrintable(errors.join('\n')));
        const daq::ComediSpec& c = config->daq.comedi;
        QCOMPARE(QString::fromStdString(c.device), QString("/dev/comedi3"));
        QCOMPARE(int(c.wires.size()), 2);
        QCOMPARE(c.wires[0].aref, daq::WireAref::diff);
        QCOMPARE(c.wires[0].range_min_v, -5.0);
        QCOMPARE(c.wires[0].gain, 1.01);
        QCOMPARE(c.wires[1].range, 0);
        QCOMPARE(*c.wires[1].safe_v, 0.25);
        const QString saved = dir_.filePath("comedi_saved.json");
        QString error;
        QVERIFY2(save_config(*config, saved, &error), qPrintable(error));
        const auto again = load_config(saved, {}, &errors);
        QVERIFY2(again, qPrintable(errors.join('\n')));
        QCOMPARE(config_to_json(*again), config_to_json(*config));
        QVERIFY(!load_config(dir_.filePath("empty.json"), {"daq.backend=comedi"}, &errors));
        QVERIFY2(errors.join('\n').contains("daq.comedi.channels: missing"),
                 qPrintable(errors.join('\n')));
    }

    void save_and_load_give_the_same_run() {
        QStringList errors;
        const QString source = dir_.filePath("chirp.json");
        QFile file(source);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(
            R"({"reference": {"type": "chirp", "amplitude_deg": 5, "f0_hz": 0.2, "f1_hz": 3, "sweep_duration_s": 1}})");
        file.close();
        auto config = load_config(source,
                                  {"plant.parameters.m=7.5", "controller.model_overrides.m=6.4",
                                   "simulation.duration_s=1", "simulation.t_ss_s=0.5"},
                                  &errors);
        QVERIFY2(config, qPrintable(errors.join('\n')));
        QCOMPARE(config->plant.m, 7.5);
        QCOMPARE(controller_model(*config).m, 6.4);
        const QString path = dir_.filePath("saved.json");
        QString error;
        QVERIFY2(save_config(*config, path, &error), qPrintable(error));
        const auto again = load_config(path, {}, &errors);
        QVERIFY2(again, qPrintable(errors.join('\n')));
        const RunSummary a = run_batch(*config, {}), b = run_batch(*again, {});
        QCOMPARE(b.metrics().samples, a.metrics().samples);
        QCOMPARE(b.metrics().rms_error_deg, a.metrics().rms_error_deg);
        QCOMPARE(b.metrics().ss_max_error_deg, a.metrics().ss_max_error_deg);
        QCOMPARE(again->reference.shape.kind, WaveKind::Chirp);
        QCOMPARE(again->controller_model_overrides.size(), size_t(1));
    }

    void changing_the_waveform_type_leaves_its_keys_to_check() {
        QStringList errors;
        QVERIFY(
            !load_config(preset_path("paper_backstepping_2"), {"reference.type=chirp"}, &errors));
        QVERIFY2(
            errors.join('\n').contains("reference.frequency_hz: unknown key for a chirp waveform"),
            qPrintable(errors.join('\n')));
    }

    void errors_name_the_set_origin() {
        QStringList errors;
        QVERIFY(!load_config(preset_path("paper_pid"), {"controller.gains.k_P=-1"}, &errors));
        QCOMPARE(errors.size(), 1);
        QVERIFY2(
            errors[0].startsWith("--set controller.gains.k_P=-1: controller.gains.k_P: value -1"),
            qPrintable(errors[0]));
        QVERIFY(errors[0].contains("[0, 1e+06]"));
    }

    void every_problem_is_reported_at_once() {
        QStringList errors;
        QVERIFY(!load_config(
            preset_path("paper_pid"),
            {"plant.parameters.m=-1", "plant.parameters.g=99", "simulation.substeps=0.5"},
            &errors));
        QCOMPARE(errors.size(), 3);
    }

    // docs/model.md §6's keys: saved and read back, the same run to the last digit.
    // The observer's default process noise follows the model's states: the reduced model's
    // x_v and x_v_dot took the two-chamber p2's and x_v's (2e3 m, 1e-8 m/s) before.
    void the_reduced_observer_has_its_own_states_default_noise() {
        QStringList errors;
        const auto reduced =
            load_config(preset_path("paper_backstepping_2"),
                        {"plant.model=reduced", R"(observer={"type":"ekf"})"}, &errors);
        QVERIFY2(reduced, qPrintable(errors.join('\n')));
        const std::array<double, 6> expected{1e-7, 1e-4, 2e3, 1e-8, 1e-5, 0.0};
        for (std::size_t i = 0; i < 5; ++i)
            QCOMPARE(reduced->observer.process_noise[i], expected[i]);
        const QJsonObject saved = config_to_json(*reduced)["observer"].toObject();
        QCOMPARE(saved["process_noise"].toObject()["x_v"].toDouble(), 1e-8);
        QCOMPARE(saved["process_noise"].toObject()["x_v_dot"].toDouble(), 1e-5);
        const auto chambers = load_config(preset_path("paper_backstepping_2"),
                                          {R"(observer={"type":"ekf"})"}, &errors);
        QVERIFY2(chambers, qPrintable(errors.join('\n')));
        QCOMPARE(chambers->observer.process_noise[3], 2e3);   // p2
        QCOMPARE(chambers->observer.process_noise[4], 1e-8);  // x_v
    }

    void rig_keys_save_and_load_give_the_same_run() {
        QStringList errors;
        auto config = load_config(
            preset_path("paper_backstepping_2"),
            {"simulation.duration_s=1", "simulation.t_ss_s=0.5",
             R"(disturbance={"torque":{"type":"sine","amplitude_Nm":3,"frequency_hz":2},)"
             R"("supply_pressure":{"type":"step","step_time_s":0.5,"amplitude_Pa":-2e6}})",
             R"(faults=[{"at_s":0.2,"target":"sensor.theta","kind":"noise","value":1e-5},)"
             R"({"at_s":0.3,"until_s":0.6,"target":"valve","kind":"blockage","value":0.7}])",
             "faults_seed=42",
             R"(safety={"max_error_deg":0.01,"arm_after_s":0.1,"reaction":"report"})"},
            &errors);
        QVERIFY2(config, qPrintable(errors.join('\n')));
        QCOMPARE(config->disturbance.supply.shape.initial, 21e6);  // from p_s unless told
        QCOMPARE(config->faults.count, std::size_t(2));
        const QString path = dir_.filePath("rig.json");
        QString error;
        QVERIFY2(save_config(*config, path, &error), qPrintable(error));
        const auto again = load_config(path, {}, &errors);
        QVERIFY2(again, qPrintable(errors.join('\n')));
        QCOMPARE(again->faults.items[1].until_s, 0.6);
        QCOMPARE(again->faults_seed, 42ull);
        QCOMPARE(again->safety.reaction, SafetyReaction::Report);
        QVERIFY(std::isnan(again->safety.max_speed_rad_s));
        const RunSummary a = run_batch(*config, {}), b = run_batch(*again, {});
        QCOMPARE(b.metrics().rms_error_deg, a.metrics().rms_error_deg);
        QCOMPARE(b.metrics().measured_rms_error_deg, a.metrics().measured_rms_error_deg);
        QCOMPARE(b.engine.safety.total, a.engine.safety.total);
        QVERIFY(a.engine.safety.total > 0);
        // The rig's fields (faults and events), as written, are the same too.
        auto rig_part = [](const std::string& json) {
            const auto from = json.find("\"faults\":[");
            return json.substr(from, json.find(",\"safety_events_total\"") - from);
        };
        QCOMPARE(rig_part(summary_json(*again, b)), rig_part(summary_json(*config, a)));
        // A config without them writes none of them.
        const QJsonObject plain =
            config_to_json(*load_config(preset_path("paper_pid"), {}, &errors));
        for (const char* key : {"disturbance", "faults", "faults_seed", "safety"})
            QVERIFY2(!plain.contains(key), key);
    }
};

QTEST_GUILESS_MAIN(TestConfig)
#include "tst_app_config.moc"
