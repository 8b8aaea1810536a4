// `hilbench bench`: the cost of one control period for each plant model with each controller.
// Best of several repeats (the machine is shared, the minimum is the least disturbed figure).
#include <algorithm>
#include <cstdio>

#include "batch_run.h"
#include "cli_args.h"
#include "commands.h"
#include "config_json.h"
#include "core/controllers/replay.h"
#include "core/simulation.h"
#include "daq/comedi_board.h"
#include "daq_setup.h"
#include "rt_worker/monotonic_clock.h"

namespace hil::app {

namespace {

double microseconds_per_period(const RunConfig& config, long periods, int repeats,
                               bool wired = false) {
    double best = 1e300;
    for (int r = 0; r < repeats; ++r) {
        Simulation simulation(wired ? make_wired_setup(config) : make_setup(config));
        Sample sample;
        const std::int64_t start_ns = rt::monotonic_now_ns();
        for (long k = 0; k < periods; ++k) {
            if (simulation.run_period(sample) != PeriodStatus::Ok) simulation.reset();
        }
        const double elapsed = static_cast<double>(rt::monotonic_now_ns() - start_ns) * 1e-9;
        best = std::min(best, elapsed * 1e6 / static_cast<double>(periods));
    }
    return best;
}

// `bench --comedi CONFIG`: a period of the config's one-process loop on its board (every signal
// out and back in) beside the same loop through the simulated 16-bit card and ideal wires.
int bench_board(const QString& path, long periods) {
    QStringList errors;
    auto config = load_config(path, {}, &errors);
    if (!config || config->daq.backend != daq::Backend::Comedi) {
        for (const QString& line : errors) error_line(line);
        if (config) error_line(path + ": bench --comedi needs daq.backend \"comedi\"");
        return kExitBadInput;
    }
    const int repeats = 5;
    double board_us = 0.0;
    try {
        board_us = microseconds_per_period(*config, periods, repeats, true);
    } catch (const daq::ComediError& error) {
        error_line(QString::fromStdString(error.what()));
        return error.bad_input() ? kExitBadInput : kExitFailure;
    }
    RunConfig sim = *config;
    sim.daq.backend = daq::Backend::Sim;
    sim.daq.profile = "sim";
    const double sim_us = microseconds_per_period(sim, periods, repeats, true);
    sim.daq.backend = daq::Backend::Ideal;
    const double ideal_us = microseconds_per_period(sim, periods, repeats, true);
    std::printf("One control period of %s, best of %d runs of %ld periods:\n", qPrintable(path),
                repeats, periods);
    std::printf("  on %s (two insnlists a period): %.3f us\n", config->daq.comedi.device.c_str(),
                board_us);
    std::printf("  through the simulated 16-bit card:      %.3f us (board %.2fx)\n", sim_us,
                board_us / sim_us);
    std::printf("  ideal wires:                            %.3f us (board %+.3f us)\n", ideal_us,
                board_us - ideal_us);
    return kExitOk;
}

}  // namespace

int bench_command(const QStringList& args) {
    if (args.size() >= 2 && args[0] == "--comedi") {
        long periods = 20000;
        if (args.size() == 4 && args[2] == "--periods") periods = args[3].toLong();
        if (periods < 100 || periods > 100000000 || (args.size() != 2 && args.size() != 4)) {
            error_line("usage: bench --comedi CONFIG [--periods N], N in [100, 100000000]");
            return kExitBadInput;
        }
        return bench_board(args[1], periods);
    }
    if (args.contains("--sweep")) {
        QStringList rest = args;
        rest.removeAll("--sweep");
        return bench_sweep(rest);
    }
    long periods = 20000;
    const auto refuse = [&args](int from) {
        std::fprintf(stderr,
                     "hilbench: bench takes --periods N with N in [100, 100000000]; got %s\n",
                     qPrintable(args.mid(from).join(' ')));
        return kExitBadInput;
    };
    const CliArgs parsed = parse_cli(args, {{}, {"--periods"}});
    for (const CliItem& item : parsed.items) {
        bool ok = false;
        if (!item.is_positional()) periods = item.value.toLong(&ok);
        if (!ok || periods < 100 || periods > 100000000) return refuse(item.value_index);
    }
    if (parsed.error) return refuse(parsed.error->index);
    const int repeats = 5;
    std::printf(
        "Cost of one 1 ms control period (controller + %s RK4 sub-steps + metrics-free step),\n"
        "best of %d runs of %ld periods each:\n\n",
        "10", repeats, periods);
    std::printf("%-12s %-21s %12s %14s\n", "plant", "controller", "us/period", "x real time");
    double target_us = 0.0;
    for (PlantKind plant : {PlantKind::TwoChamber, PlantKind::Reduced}) {
        for (const ControllerInfo& row : controller_table()) {
            const ControllerKind controller = row.kind;
            RunConfig config;
            config.plant_model = plant;
            config.controller = controller;
            config.stimulus.shape.amplitude = 1e-4;
            if (row.uses_replay) {  // a recording of the stimulus's size, as long as the run
                auto track = std::make_shared<ReplayTrack>();
                track->u_a.assign(static_cast<std::size_t>(periods), 1e-4);
                config.replay.track = std::move(track);
            }
            const double us = microseconds_per_period(config, periods, repeats);
            if (plant == PlantKind::TwoChamber && controller == ControllerKind::Backstepping)
                target_us = us;
            std::printf("%-12s %-21s %12.3f %14.0f\n", std::string(name_of(plant)).c_str(),
                        std::string(name_of(controller)).c_str(), us, 1000.0 / us);
        }
    }
    RunConfig observed;  // the EKF on the RT path (six sensors), beside the line above
    observed.observer.sensed = sensed_channels(observed);
    observed.observer.kind = ObserverKind::Ekf;
    const double ekf_us = microseconds_per_period(observed, periods, repeats);
    std::printf(
        "\ntwo_chamber + backstepping + EKF observer (6 sensors): %.3f us/period "
        "(%.3f us more; target <= 10 us: %s)\n",
        ekf_us, ekf_us - target_us, ekf_us <= 10.0 ? "met" : "NOT met");

    RunConfig gsl;
    gsl.integrator.kind = IntegratorKind::GslRk4;
    const double gsl_us = microseconds_per_period(gsl, periods, repeats);
    std::printf(
        "\nGSL's rk4 stepper (step doubling) instead of plain RK4, two_chamber + backstepping: "
        "%.3f us/period (%.2fx plain RK4)\n",
        gsl_us, gsl_us / target_us);

    bench_fmu_plant(periods, repeats);

    RunConfig paper;  // Table 6, 5 s, as `--batch` runs it
    const RunSummary batch = run_batch(paper, {});
    std::printf(
        "Batch run of the Table 6 preset (5 s simulated): %.4f s wall, realtime factor %.0f\n",
        batch.engine.wall_time_s, batch.realtime_factor);
    const bool met = target_us <= 5.0;
    std::printf(
        "Target: two_chamber + backstepping <= 5 us per period: %s (%.3f us, %.0fx real time)\n",
        met ? "met" : "NOT met", target_us, 1000.0 / target_us);
    return kExitOk;
}

}  // namespace hil::app
