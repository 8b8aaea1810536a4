// `hilbench study noise`: the noise-robustness study (docs/noise-robust-control.md). Table 6
// through the paper's 16-bit cards (paper_backstepping_2_usb_daq, 5 s, steady state t >= 2 s) at AI
// noise σ ∈ {0, 0.5, 1, 1.5, 2, 3} mV, for each way of conditioning what the controller sees; each
// option is a list of --set lines, printed so any cell can be rerun with --batch.
#include <cstdio>

#include "batch_run.h"
#include "cli_args.h"
#include "commands.h"
#include "config_json.h"

namespace hil::app {

namespace {

struct StudyOption {
    const char* label;
    QStringList sets;
};

const QList<StudyOption>& study_options() {
    static const QList<StudyOption> options{
        {"backward difference", {}},
        // θ's noise dominates: k_1 k_2 θ reaches x_3d and three differences amplify it.
        {"low-pass filter on theta",
         {R"(controller.filters={"theta":{"type":"lowpass1","cutoff_hz":200}})"}},
        // Its defaults (no compensation: docs/noise-robust-control.md).
        {"command filter",
         {"controller.derivatives=command_filter",
          R"(controller.command_filter={"omega_rad_s":2500,"zeta":0.7})"}},
        {"EKF (6 sensors)", {R"(observer={"type":"ekf"})"}},
        {"EKF (theta,p1,p2,x_v)",
         {R"(observer={"type":"ekf","sensors":["theta","p1","p2","x_v"]})"}},
    };
    return options;
}

constexpr double kNoiseMv[] = {0.0, 0.5, 1.0, 1.5, 2.0, 3.0};

}  // namespace

int study_command(const QStringList& args) {
    if (args.isEmpty() || (args[0] != "noise" && args[0] != "adaptation")) {
        std::fprintf(stderr, "hilbench: study takes a study name: noise or adaptation (got %s)\n",
                     qPrintable(args.join(' ')));
        return kExitBadInput;
    }
    QStringList extra;  // --set lines applied to every run
    for (int i = 1; i < args.size(); ++i) {
        if (args[i] == "--set" && i + 1 < args.size()) {
            extra.append(args[++i]);
        } else {
            std::fprintf(stderr, "hilbench: study %s takes --set key=value ...; got %s\n",
                         qPrintable(args[0]), qPrintable(args[i]));
            return kExitBadInput;
        }
    }
    if (args[0] == "adaptation") return study_adaptation(extra);
    const QString preset = preset_path("paper_backstepping_2_usb_daq");
    std::printf(
        "Noise study: %s (Table 6, usb-5817+usb-5817+usb-5820), 5 s, ss = t >= 2 s;\n"
        "errors in degrees against the true joint angle: ss max / rms.\n\n",
        qPrintable(preset));
    std::printf("%-24s", "option \\ AI noise sigma");
    for (double mv : kNoiseMv) std::printf("  %15.1f mV", mv);
    std::printf("\n");
    for (const StudyOption& option : study_options()) {
        std::printf("%-24s", option.label);
        for (double mv : kNoiseMv) {
            QStringList sets = option.sets;
            sets.append(QString("daq.ai_noise_V=%1").arg(mv * 1e-3));
            sets += extra;
            QStringList errors;
            const auto config = load_config(preset, sets, &errors);
            if (!config) {
                std::printf("\n");
                for (const QString& line : errors) error_line(line);
                return kExitBadInput;
            }
            const RunSummary s = run_batch(*config, {});
            if (s.outcome != RunOutcome::Completed)
                std::printf("  %18s", "non-finite");
            else
                std::printf("  %8.4f/%-9.4f", s.metrics().ss_max_error_deg,
                            s.metrics().rms_error_deg);
            std::fflush(stdout);
        }
        std::printf("\n");
    }
    std::printf("\nSettings (--set lines):\n");
    for (const StudyOption& option : study_options())
        std::printf("  %-24s %s\n", option.label,
                    option.sets.isEmpty() ? "(none: docs/model.md §4.4)"
                                          : qPrintable(option.sets.join("  ")));
    return kExitOk;
}

}  // namespace hil::app
