// `hilbench identify RECORDING.csv [--config BASE.json] [--params LIST] [--validate OTHER.csv]
//  [--out FITTED.json] [--report REPORT.json] [--column NAME=THEIRS[:SCALE]]
//  [--segment S] [--sigma COLUMN=VALUE] [--max-iterations N] [--jobs N|all] [--set key=value]
//  [--plot FIG.png|FIG.pdf]`
#include <QDir>
#include <QFileInfo>
#include <cmath>
#include <cstdio>

#include "cli_args.h"
#include "commands.h"
#include "config_json.h"
#include "identify.h"
#include "json_reader.h"
#include "output_file.h"
#include "stop_signals.h"
#include "sweep_args.h"
#include "sweep_pool.h"

namespace hil::app {

namespace {

struct IdentifyArgs {
    IdentifyRequest request;
    QString config, out, report, plot;
    QStringList sets;
};

bool output_path_ok(const QString& option, const QString& path) {
    const QFileInfo info(path);
    if (path.isEmpty() || info.isDir() || !info.absoluteDir().exists()) {
        error_line(option + " \"" + path + "\": expected a file name in a folder that exists");
        return false;
    }
    return true;
}

std::optional<IdentifyArgs> parse_identify_args(const QStringList& args) {
    IdentifyArgs a;
    a.request.jobs = all_cores();
    QString recording;
    const CliArgs parsed = parse_cli(
        args, {{},
               {"--config", "--params", "--validate", "--out", "--report", "--column", "--segment",
                "--sigma", "--max-iterations", "--jobs", "--set", "--plot"}});
    for (const CliItem& item : parsed.items) {
        const QString &arg = item.name, &value = item.value;
        if (item.is_positional()) {
            if (!recording.isEmpty()) {
                error_line("only one RECORDING may be given; got " + recording + " and " + value);
                return std::nullopt;
            }
            recording = value;
            continue;
        }
        bool ok = false;
        if (arg == "--config") {
            a.config = config_argument(value);
        } else if (arg == "--plot") {
            if (!output_path_ok(arg, value)) return std::nullopt;
            if (!is_figure_path(value)) {
                error_line("--plot \"" + value + "\": expected a file ending in .png or .pdf");
                return std::nullopt;
            }
            a.plot = value;
        } else if (arg == "--params") {
            a.request.params = value.split(',');
        } else if (arg == "--validate") {
            a.request.validate = value;
        } else if (arg == "--out" || arg == "--report") {
            if (!output_path_ok(arg, value)) return std::nullopt;
            (arg == "--out" ? a.out : a.report) = value;
        } else if (arg == "--column") {
            QString error;
            const auto m = parse_column_mapping(value, &error);
            if (!m) {
                error_line(error);
                return std::nullopt;
            }
            a.request.columns.push_back(*m);
        } else if (arg == "--segment") {
            const double s = value.toDouble(&ok);
            if (!ok || !(s >= kSegmentRange.min && s <= kSegmentRange.max)) {
                error_line("--segment " + value + ": expected seconds in " +
                           range_text(kSegmentRange, "s"));
                return std::nullopt;
            }
            a.request.segment_s = s;
        } else if (arg == "--sigma") {
            const QString column = value.section('=', 0, 0);
            const double s = value.section('=', 1).toDouble(&ok);
            bool found = false;
            for (ident::Channel c : ident::all_channels()) {
                const ident::ChannelInfo& info = ident::channel_info(c);
                if (column != info.column) continue;
                found = true;
                if (!ok || !(s > 0.0) || !std::isfinite(s)) {
                    error_line("--sigma " + value +
                               ": expected COLUMN=VALUE with a positive "
                               "value in the column's unit (" +
                               info.display_unit + ")");
                    return std::nullopt;
                }
                a.request.sigma[static_cast<std::size_t>(c)] = s / info.display_scale;
            }
            if (!found) {
                error_line("--sigma " + value +
                           ": COLUMN is one of theta_deg, theta_dot_rad_s, "
                           "p1_Pa, p2_Pa, p_L_Pa, x_v_m");
                return std::nullopt;
            }
        } else if (arg == "--max-iterations") {
            const int n = value.toInt(&ok);
            if (!ok || n < 1 || n > 10000) {
                error_line("--max-iterations " + value + ": expected a whole number in [1, 10000]");
                return std::nullopt;
            }
            a.request.max_iterations = n;
        } else if (arg == "--jobs") {
            const auto jobs = jobs_arg(value);
            if (!jobs) return std::nullopt;
            a.request.jobs = *jobs;
        } else {  // --set
            a.sets.append(value);
        }
    }
    if (parsed.error) {
        if (parsed.error->kind == CliError::MissingValue)
            error_line(parsed.error->arg + " needs a value");
        else
            error_line("unknown option " + parsed.error->arg +
                       " for identify (allowed: --config, --params, --validate, --out, "
                       "--report, --column, --segment, --sigma, --max-iterations, --jobs, --set, "
                       "--plot)");
        return std::nullopt;
    }
    if (recording.isEmpty()) {
        error_line(
            "identify needs RECORDING.csv: a CSV with t_s, u_A and theta_deg "
            "(docs/identify.md)");
        return std::nullopt;
    }
    a.request.recording = recording;
    return a;
}

}  // namespace

int identify_command(const QStringList& args, const IdentifyFigure& figure) {
    install_stop_signals();
    auto a = parse_identify_args(args);
    if (!a) return kExitBadInput;
    if (!a->plot.isEmpty() && !figure) {
        error_line("--plot: this hilbench was built without the GUI, which draws the figure");
        return kExitBadInput;
    }
    QStringList errors;
    if (!a->config.isEmpty() || !a->sets.isEmpty()) {
        const auto base =
            load_config(a->config.isEmpty() ? preset_path("paper_backstepping_2") : a->config,
                        a->sets, &errors);
        if (!base) {
            for (const QString& e : errors) error_line(e);
            return kExitBadInput;
        }
        a->request.base = *base;
        a->request.base_name = a->config;
    }
    const auto outcome = identify(
        a->request,
        [](const IdentifyProgress& p) {
            std::fprintf(stderr, "identify: delay %d  iteration %3d  evaluations %4d  cost %.6g\n",
                         p.delay, p.iteration, p.evaluations, p.cost);
        },
        &stop_signal_received(), &errors);
    if (!outcome) {
        for (const QString& e : errors) error_line(e);
        return kExitBadInput;
    }
    int status = outcome->fit.converged() ? kExitOk : kExitFailure;
    if (!outcome->fit.converged())
        error_line("identify: " + QString::fromStdString(outcome->fit.stopped) + ": " +
                   QString::fromStdString(outcome->fit.message) +
                   " (the report holds the last iterate)");
    // A file the fit's results could not be written to: exit 1 at least (a bad path is not
    // bad input to the fit, which ran).
    const auto failed_writing = [&status](int s) {
        status = std::max(status, s == kExitBadInput ? int(kExitFailure) : s);
    };
    QString error;
    if (!a->report.isEmpty()) {
        if (const int s = write_whole_file(
                a->report, QByteArray::fromStdString(outcome->report_json + "\n"), &error)) {
            error_line("--report " + error);
            failed_writing(s);
        }
    }
    if (!a->out.isEmpty() && !save_config(outcome->fitted, a->out, &error)) {
        error_line("--out " + error + ": the fitted config was not written");
        status = kExitFailure;
    }
    if (!a->plot.isEmpty()) {
        if (const int s = figure(*outcome, a->plot); s != kExitOk) failed_writing(s);
    }
    std::printf("%s\n", outcome->report_json.c_str());
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
        error_line("stdout: writing the report failed");
        return kExitFailure;
    }
    return status;
}

}  // namespace hil::app
