// hilbench: the command line. Without arguments it opens the workbench window (ui/).
#include <QCoreApplication>
#include <cstdio>
#include <cstring>
#include <exception>

#include "commands.h"
#include "config_json.h"
#include "stop_signals.h"
#ifdef HILBENCH_HAS_GUI
#include "ui/results_plot.h"
#include "ui/workbench.h"
#endif

namespace hil::app {

void print_usage() {
    std::printf(
        "usage:\n"
        "  hilbench [--config CONFIG.json]   the workbench window (the Table 6 case without "
        "--config)\n"
        "  hilbench --screenshot FILE.png [--config CONFIG.json] [--overlay RUN.csv]\n"
        "                    [--run-for SECONDS] [--view T0:T1]\n"
        "      open the window, run for that much simulated time, render it into FILE.png\n"
        "      (--overlay: a run's CSV drawn faded under it; --view: the plots' time range)\n"
        "  hilbench gui-bench [--seconds N]   the window's redraw rate, RT latency and memory\n"
        "  hilbench --batch [CONFIG.json] [--csv OUT.csv] [--set key.path=value ...]\n"
        "      run without a display; prints one line of JSON. Without CONFIG: the Table 6 "
        "preset.\n"
        "  hilbench paper      the paper's three cases against what the paper reports\n"
        "  hilbench bench [--periods N]   cost of one control period per model and controller\n"
        "  hilbench bench --sweep [--runs N]   the sweep engine: runs/s with 1 and all jobs\n"
        "  hilbench study noise [--set k=v]...   ss/rms error vs AI noise for each derivative "
        "option\n"
        "  hilbench timer-test [--period 1ms] [--wave square|sine] [--load none|model] [--duration "
        "S]\n"
        "      [--priority P] [--cpu C] [--no-lock] [--json]   the paper's real-time test (Tables "
        "1-2)\n"
        "  hilbench presets    list the built-in presets (usable as :/presets/NAME.json)\n"
        "  hilbench plant-node CONFIG [--set k=v]... [--duration S] [--csv OUT.csv]\n"
        "  hilbench controller-node CONFIG [--set k=v]... [--duration S]\n"
        "      the split HIL over UDP (daq.backend \"udp\"): each half of the loop in its own "
        "process\n"
        "  hilbench sweep SPEC.json [--jobs N|all] [--shard I/N] [--out RESULTS.csv] [--progress]\n"
        "      many runs (grid and Monte Carlo) on a thread pool; one row per point\n"
        "  hilbench merge OUT.csv SHARD.csv...   the shards of one sweep in index order\n"
        "  hilbench tune CONFIG [--gains k_1,...] --objective ise|itae|rms|ss_max [--robust "
        "SPEC.json]\n"
        "      [--aggregate worst|mean] [--max-evals N] [--max-clipped S] [--step S] [--jobs N]\n"
        "      [--out TUNED.json] [--set k=v]...   tune the gains (Nelder-Mead in ln gain)\n"
        "  hilbench plot RESULTS.csv --x KEY [--y METRIC] [--group KEY] [--log] [--bins N]\n"
        "      [--size WxH] [--title T] -o FIG.png|FIG.pdf   a sweep's results, drawn offscreen\n"
        "exit status: 0 ok, 1 failure, 2 bad input, 3 the run turned non-finite\n");
}

namespace {

int presets_command(const QStringList& args) {
    if (!args.isEmpty()) {
        std::fprintf(stderr, "hilbench: presets takes no arguments (got %s)\n",
                     qPrintable(args.join(' ')));
        return kExitBadInput;
    }
    for (const QString& name : preset_names()) std::printf(":/presets/%s.json\n", qPrintable(name));
    return kExitOk;
}

int dispatch(QStringList args) {
    if (args.isEmpty() || args[0] == "--help" || args[0] == "-h") {
        print_usage();
        return args.isEmpty() ? kExitBadInput : kExitOk;
    }
    const QString command = args.takeFirst();
    if (command == "--batch") return batch_command(args);
    if (command == "paper") return paper_command(args);
    if (command == "bench") return bench_command(args);
    if (command == "study") return study_command(args);
    if (command == "timer-test") return timer_test_command(args);
    if (command == "plant-node") return plant_node_command(args);
    if (command == "controller-node") return controller_node_command(args);
    if (command == "sweep") return sweep_command(args);
    if (command == "merge") return merge_command(args);
    if (command == "tune") return tune_command(args);
    if (command == "plot") {
        std::fprintf(stderr,
                     "hilbench: plot needs the window's libraries (QCustomPlot): this "
                     "binary was built with HILBENCH_BUILD_GUI=OFF\n");
        return kExitFailure;
    }
    if (command == "presets") return presets_command(args);
    std::fprintf(stderr, "hilbench: unknown command %s\n", qPrintable(command));
    print_usage();
    return kExitBadInput;
}

}  // namespace

}  // namespace hil::app

int main(int argc, char** argv) {
    using namespace hil::app;
    // Whatever a command throws ends here, in words, with exit 1: never an abort (134). The
    // stack unwinds first, so a CSV being written is flushed and closed with what it has.
    try {
#ifdef HILBENCH_HAS_GUI
        // The window (no arguments, --config, --screenshot, gui-bench) needs a QApplication and
        // keeps Ctrl-C's default; every other command runs on a QCoreApplication, no display.
        if (hil::ui::is_workbench_command(argc, argv)) return hil::ui::run_workbench(argc, argv);
        // plot draws with QCustomPlot (widgets) on the offscreen platform: no display needed.
        if (argc > 1 && std::strcmp(argv[1], "plot") == 0) return hil::ui::plot_command(argc, argv);
#endif
        // First of all: a SIGINT/SIGTERM from here on stops a run at a period boundary with its
        // summary (before, a signal while the config loads killed the process without one).
        install_stop_signals();
        QCoreApplication application(argc, argv);
        return dispatch(QCoreApplication::arguments().mid(1));
    } catch (const std::exception& error) {
        std::fflush(stdout);
        std::fprintf(stderr, "hilbench: failed: %s\n", error.what());
    } catch (...) {
        std::fflush(stdout);
        std::fprintf(stderr, "hilbench: failed: an unknown error\n");
    }
    return kExitFailure;
}
