#include "command_table.h"

#include <QCoreApplication>
#include <QRegularExpression>
#include <cstdio>

#include "cli_args.h"
#include "commands.h"
#include "git_revision.h"
#include "stop_signals.h"
#ifdef HILBENCH_HAS_GUI
#include "ui/identify_figure.h"
#include "ui/results_plot.h"
#include "ui/workbench.h"
#endif

namespace hil::app {

namespace {

#ifdef HILBENCH_HAS_GUI
int window_command(int argc, char** argv) { return ui::run_workbench(argc, argv); }
int plot_window_command(int argc, char** argv) { return ui::plot_command(argc, argv); }
int identify_window_command(int argc, char** argv) { return ui::identify_command(argc, argv); }
#else
// A build without the window (HILBENCH_BUILD_GUI=OFF) keeps the rows, so help stays whole.
int no_gui(const char* what) {
    error_line(QString(what) +
               " needs the window's libraries (Qt Widgets, QCustomPlot): this binary was built "
               "with HILBENCH_BUILD_GUI=OFF");
    return kExitFailure;
}
int window_command(int, char**) { return no_gui("the workbench window"); }
int plot_window_command(int, char**) { return no_gui("plot"); }
// Without the GUI identify runs on a QCoreApplication; --plot is then refused in words.
int identify_window_command(int argc, char** argv) {
    install_stop_signals();
    QCoreApplication application(argc, argv);
    return identify_command(QCoreApplication::arguments().mid(2));
}
#endif

int help_command(const QStringList& args);
int version_command(const QStringList& args);

// The order is the order of `hilbench --help`: the window, one run, studies, split HIL, sweeps.
const CommandInfo kCommands[] = {
    {"window",
     {"--config", "--overlay", "--start"},
     "the workbench window (the Table 6 case ready to start without --config)",
     "hilbench [window] [--config CONFIG.json] [--overlay RUN.csv] [--start]\n"
     "  --config CONFIG.json  open this config (a file or :/presets/NAME.json)\n"
     "  --overlay RUN.csv     a run's CSV drawn faded under the current run\n"
     "  --start               press Start once the window is up",
     nullptr,
     window_command,
     true},
    {"--screenshot",
     {"--run-for", "--view"},
     "open the window, run, and render it into a PNG",
     "hilbench --screenshot FILE.png [--config CONFIG.json] [--overlay RUN.csv]\n"
     "         [--run-for SECONDS] [--view T0:T1]\n"
     "  --run-for SECONDS  simulated time to run before the picture is taken\n"
     "  --view T0:T1       the plots' time range, 0 <= T0 < T1 <= 86400 s\n"
     "  exit 1 when the run did not start (the PNG shows the window saying why)",
     nullptr,
     window_command,
     true},
    {"gui-bench",
     {},
     "the window's redraw rate, the RT latency beside it, and its memory",
     "hilbench gui-bench [--seconds N] [--headless-seconds M] [--tick-hz 30..60] [--overlay]\n"
     "                   [--config CONFIG.json]\n"
     "  --seconds N           paced run with the window drawing (>= 5, default 10)\n"
     "  --headless-seconds M  the same paced run without the window first, for comparison\n"
     "  --tick-hz 30..60      the window's drain-and-replot rate\n"
     "  --overlay             with a kept run overlaid",
     nullptr,
     window_command,
     true},
    {"--batch",
     {},
     "one run without a display; prints one line of JSON (docs/cli.md lists its fields)",
     "hilbench --batch [CONFIG.json] [--csv OUT.csv] [--set key.path=value ...] [--realtime]\n"
     "  CONFIG.json  a config file, a preset's name or :/presets/NAME.json (default: Table 6)\n"
     "  --csv FILE   every period's row (docs/csv.md)\n"
     "  --set K=V    one config key changed (docs/config.md lists the keys)\n"
     "  --realtime   paced at the control period on a SCHED_FIFO thread with locked memory",
     batch_command},
    {"paper",
     {},
     "the paper's three cases (Tables 4-6) against what the paper reports",
     "hilbench paper\n"
     "  runs :/presets/paper_pid, paper_backstepping_1 and paper_backstepping_2 and prints\n"
     "  each one's errors beside the paper's; exit 1 if the ordering or the headline differ",
     paper_command},
    {"bench",
     {},
     "cost of one control period per model and controller, or the sweep engine's rate",
     "hilbench bench [--periods N]\n"
     "hilbench bench --sweep [--runs N]\n"
     "hilbench bench --comedi CONFIG [--periods N]\n"
     "  --periods N  periods per timed run (best of several runs)\n"
     "  --sweep      runs per second of the sweep engine with 1 job and with all cores\n"
     "  --comedi     a period on the config's board beside the simulated card (docs/daq.md)",
     bench_command},
    {"study",
     {},
     "studies that print their tables: the noise robustness, fixed against adaptive backstepping",
     "hilbench study noise|adaptation [--set key.path=value ...]\n"
     "  noise       Table 6 through the USB cards at AI noise 0..3 mV "
     "(docs/noise-robust-control.md)\n"
     "  adaptation  fixed and adaptive backstepping on the same cases "
     "(docs/adaptive-backstepping.md)",
     study_command},
    {"timer-test",
     {},
     "the paper's real-time test (Tables 1-2): a waveform on a timer, its lateness measured",
     "hilbench timer-test [--period 1ms] [--wave square|sine] [--load none|model]\n"
     "                    [--duration S] [--priority P] [--cpu C] [--no-lock] [--json]\n"
     "  --period T      the timer's period (ns, us, ms or s)\n"
     "  --load model    the plant and controller run in each period too\n"
     "  --priority P    SCHED_FIFO priority; --cpu C pins the thread; --no-lock skips mlockall\n"
     "  --json          one line of JSON instead of the table (docs/realtime.md)",
     timer_test_command},
    {"presets",
     {},
     "list the built-in presets (usable as :/presets/NAME.json)",
     "hilbench presets",
     presets_command},
    {"plant-node",
     {},
     "split HIL: the plant half of the loop, over UDP or on a board (daq.backend udp|comedi)",
     "hilbench plant-node CONFIG [--set key.path=value ...] [--duration S] [--csv OUT.csv]\n"
     "  runs the plant model and its card, answering the controller node (docs/split-hil.md);\n"
     "  on a board: sensors out, u in (docs/daq.md)",
     plant_node_command},
    {"controller-node",
     {},
     "split HIL: the controller half of the loop, over UDP or on a board",
     "hilbench controller-node CONFIG [--set key.path=value ...] [--duration S]\n"
     "  runs the controller under test against a plant node (docs/split-hil.md);\n"
     "  on a board: sensors in, u out (docs/daq.md)",
     controller_node_command},
    {"daq",
     {},
     "a Comedi board: what it offers (probe), a config's wiring tried on it (check)",
     "hilbench daq probe [DEVICE] [--json]\n"
     "hilbench daq check CONFIG [--samples N] [--write-noise OUT.json] [--set k=v ...] [--json]\n"
     "  probe   the driver, the board and every subdevice (default device /dev/comedi0)\n"
     "  check   the wiring against the board, each input read N times (mean, sigma in volts\n"
     "          and units), each output written its safe value once: nothing moves\n"
     "  --write-noise  the config with observer.measurement_noise set to the sigmas read\n"
     "  (docs/daq.md)",
     daq_command},
    {"sweep",
     {},
     "many runs (grid and Monte Carlo) on a thread pool or Slurm; one row per point",
     "hilbench sweep SPEC.json [--jobs N|all] [--shard I/N] [--out RESULTS.csv] [--progress]\n"
     "                [--check]\n"
     "  --jobs N|all  worker threads (default: all usable cores)\n"
     "  --shard I/N   only the I-th of N slices of the points (a Slurm array task)\n"
     "  --check       validate every point without running (docs/sweeps-tuning.md)",
     sweep_command},
    {"merge",
     {},
     "the shards of one sweep into one file, in index order",
     "hilbench merge OUT.csv SHARD.csv...\n"
     "  refuses shards of different sweeps, a missing or repeated index",
     merge_command},
    {"tune",
     {},
     "tune the controller's gains (Nelder-Mead in ln gain), optionally over a robust set",
     "hilbench tune CONFIG [--gains k_1,...] --objective ise|itae|rms|ss_max\n"
     "              [--robust SPEC.json] [--aggregate worst|mean] [--max-evals N]\n"
     "              [--max-clipped S] [--step S] [--jobs N|all] [--out TUNED.json]\n"
     "              [--set key.path=value ...]\n"
     "  --gains      which gains to tune (default: all of the controller's)\n"
     "  --robust     a sweep spec whose points each run judges (docs/sweeps-tuning.md)\n"
     "  --out        the config with the tuned gains",
     tune_command},
    {"identify",
     {},
     "fit the plant's parameters to a recording (multiple shooting), with 95 % intervals",
     "hilbench identify RECORDING.csv [--config BASE.json] [--params LIST] [--validate OTHER.csv]\n"
     "                  [--out FITTED.json] [--report REPORT.json] [--segment S]\n"
     "                  [--column NAME=THEIRS[:SCALE] ...] [--sigma COLUMN=VALUE ...]\n"
     "                  [--max-iterations N] [--jobs N|all] [--set key.path=value ...]\n"
     "                  [--plot FIG.png|FIG.pdf]\n"
     "  --params     default beta_e,F_N,mu_c,c_li,k_v; also offset.CHANNEL and delay[:N]\n"
     "  --validate   a second recording simulated with the fitted parameters\n"
     "  --plot       per channel: measured and simulated, the residual, its histogram\n"
     "  exit 1: not converged (the report holds the last iterate); docs/identify.md",
     nullptr,
     identify_window_command},
    {"export-fmu",
     {},
     "the config's plant as an FMI 2.0 Co-Simulation FMU that other tools run",
     "hilbench export-fmu [CONFIG.json] -o FILE.fmu [--set key.path=value ...]\n"
     "  CONFIG.json  whose plant model and parameters (default: the Table 6 preset)\n"
     "  -o FILE.fmu  modelDescription.xml, binaries/linux64/hilbench_joint.so, documentation/\n"
     "  the FMU steps with RK4 at <= T/n_sub; plant.model \"fmu\" imports one (docs/fmi.md)",
     export_fmu_command},
    {"plot",
     {},
     "a sweep's results drawn offscreen into a PNG or PDF",
     "hilbench plot RESULTS.csv --x KEY [--y METRIC] [--group KEY] [--log] [--bins N]\n"
     "              [--size WxH] [--title TEXT] -o FIG.png|FIG.pdf\n"
     "  --x a grid key: METRIC against it (lines, one per --group value; a heat map with one\n"
     "  other grid key); a Monte Carlo key: one point per run; a metric: its histogram\n"
     "hilbench plot RUN.csv --x t_s --y COLUMN[,COLUMN...] -o FIG.png|FIG.pdf\n"
     "  a run's CSV (--csv): its columns against time, one line each",
     nullptr,
     plot_window_command},
    {"help",
     {"--help", "-h"},
     "this list, or one command's full usage",
     "hilbench help [COMMAND]\n"
     "hilbench --help\n"
     "  help --man and help --markdown print the whole table as a man page or as Markdown",
     help_command},
    {"--version",
     {},
     "the version and the git revision this binary was built from",
     "hilbench --version",
     version_command},
};

QString first_line(const char* text) { return QString(text).section('\n', 0, 0); }

// Text as roff takes it: backslashes and hyphens escaped, no line read as a request.
QString roff(const QString& text) {
    QString out = text;
    out.replace("\\", "\\e").replace("-", "\\-");
    out.replace(QRegularExpression("^([.'])", QRegularExpression::MultilineOption), "\\&\\1");
    return out;
}

// `hilbench help --man`: the man page hilbench(1), made from the table (installed by CMake).
QString man_page() {
    QString out = ".TH HILBENCH 1 \"\" \"" + roff(version_text()) +
                  "\" \"User Commands\"\n"
                  ".SH NAME\nhilbench \\- hardware-in-the-loop workbench for a hydraulic joint\n"
                  ".SH SYNOPSIS\n";
    for (const CommandInfo& c : command_table())
        out += ".nf\n" + roff(first_line(c.usage)) + "\n.fi\n";
    out +=
        ".SH DESCRIPTION\nHIL Bench runs a hydraulic exoskeleton joint's model (servo valve, "
        "single-rod cylinder, arm) in a real-time loop against PID or backstepping control, "
        "in a window, headless, or split over two processes.\n.SH COMMANDS\n";
    for (const CommandInfo& c : command_table()) {
        out += QString(".TP\n.B %1\n%2\n.nf\n%3\n.fi\n")
                   .arg(roff(c.name), roff(c.summary), roff(c.usage));
    }
    out += ".SH EXIT STATUS\n";
    for (const ExitStatusInfo& e : kExitStatuses)
        out += QString(".TP\n.B %1\n%2\n").arg(int(e.code)).arg(roff(e.meaning));
    out += ".SH SEE ALSO\nThe docs/ folder of the project: cli.md, config.md, csv.md, model.md.\n";
    return out;
}

// `hilbench help --markdown`: docs/cli.md's list of commands (tst_app_commands compares).
QString markdown_list() {
    QString out = "| command | what it does |\n|---|---|\n";
    for (const CommandInfo& c : command_table())
        out += QString("| `%1` | %2 |\n")
                   .arg(first_line(c.usage).replace("|", "\\|"), QString(c.summary));
    out += "\n| exit status | meaning |\n|---|---|\n";
    for (const ExitStatusInfo& e : kExitStatuses)
        out += QString("| %1 | %2 |\n").arg(int(e.code)).arg(e.meaning);
    return out;
}

int help_command(const QStringList& args) {
    if (args.isEmpty()) {
        std::fputs(qPrintable(help_text()), stdout);
        return kExitOk;
    }
    if (args.size() == 1 && args[0] == "--man") {
        std::fputs(qPrintable(man_page()), stdout);
        return kExitOk;
    }
    if (args.size() == 1 && args[0] == "--markdown") {
        std::fputs(qPrintable(markdown_list()), stdout);
        return kExitOk;
    }
    const CommandInfo* c = args.size() == 1 ? find_command(args[0]) : nullptr;
    if (!c) {
        error_line("help takes one command name (hilbench --help lists them); got " +
                   args.join(' '));
        return kExitBadInput;
    }
    std::printf("%s\n  %s\n", c->usage, c->summary);
    return kExitOk;
}

int version_command(const QStringList& args) {
    if (!args.isEmpty()) {
        error_line("--version takes no arguments (got " + args.join(' ') + ")");
        return kExitBadInput;
    }
    std::printf("%s\n", qPrintable(version_text()));
    return kExitOk;
}

}  // namespace

std::span<const CommandInfo> command_table() { return kCommands; }

const CommandInfo* find_command(const QString& first_argument, bool no_arguments) {
    for (const CommandInfo& c : kCommands) {
        if (no_arguments ? QString(c.name) == "window"
                         : first_argument == c.name || c.aliases.contains(first_argument))
            return &c;
    }
    return nullptr;
}

QString help_text() {
    QString out = "usage: hilbench COMMAND [ARGS...]   (no command: the workbench window)\n\n";
    for (const CommandInfo& c : kCommands)
        out += QString("  %1%2\n").arg(QString(c.name).leftJustified(17), c.summary);
    out += "\nhilbench help COMMAND prints a command's full usage.\n\nexit status:\n";
    for (const ExitStatusInfo& e : kExitStatuses)
        out += QString("  %1  %2\n").arg(int(e.code)).arg(e.meaning);
    return out;
}

QString version_text() {
    return QString("hilbench %1 (git %2)").arg(HILBENCH_VERSION, HILBENCH_GIT_REVISION);
}

}  // namespace hil::app
