// `hilbench export-fmu [CONFIG.json] -o joint.fmu [--set key=value ...]`: the config's plant as
// an FMI 2.0 Co-Simulation FMU (docs/fmi.md).
#include <QFile>
#include <QTemporaryDir>
#include <cstdio>

#include "cli_args.h"
#include "commands.h"
#include "config_json.h"
#include "fmu_export.h"
#include "output_file.h"

namespace hil::app {

namespace {

struct ExportArgs {
    QString config, out;
    QStringList sets;
};

std::optional<ExportArgs> parse_export_args(const QStringList& args) {
    ExportArgs a;
    const CliArgs parsed = parse_cli(args, {{}, {"-o", "--out", "--set"}});
    for (const CliItem& item : parsed.items) {
        if (item.is_positional()) {
            if (!a.config.isEmpty()) {
                error_line("only one CONFIG may be given; got " + a.config + " and " + item.value);
                return std::nullopt;
            }
            a.config = config_argument(item.value);
        } else if (item.name == "--set") {
            a.sets.append(item.value);
        } else {
            a.out = item.value;
        }
    }
    if (parsed.error) {
        if (parsed.error->kind == CliError::MissingValue)
            error_line(parsed.error->arg + " needs a value");
        else
            error_line("unknown option " + parsed.error->arg +
                       " for export-fmu (allowed: -o/--out FILE.fmu, --set)");
        return std::nullopt;
    }
    if (a.out.isEmpty()) {
        error_line("export-fmu needs -o FILE.fmu: where to write the FMU");
        return std::nullopt;
    }
    if (a.config.isEmpty()) a.config = preset_path("paper_backstepping_2");
    return a;
}

}  // namespace

int export_fmu_command(const QStringList& args) {
    const auto a = parse_export_args(args);
    if (!a) return kExitBadInput;
    QStringList errors;
    const auto config = load_config(a->config, a->sets, &errors);
    if (!config) {
        for (const QString& line : errors) error_line(line);
        return kExitBadInput;
    }
    if (config->plant_fmu) {
        error_line(a->config +
                   ": plant.model is \"fmu\"; export-fmu exports HIL Bench's own plant "
                   "(two_chamber or reduced)");
        return kExitBadInput;
    }
    // The zip is made aside, then goes through the one checked writer: whole or not at all.
    QTemporaryDir scratch;
    const QString zip_path = scratch.filePath("joint.fmu");
    QString guid;
    if (const QString problem = write_joint_fmu(*config, zip_path, &guid); !problem.isEmpty()) {
        error_line(problem);
        return kExitFailure;
    }
    QFile zip(zip_path);
    if (!zip.open(QIODevice::ReadOnly)) {
        error_line(zip_path + ": " + zip.errorString());
        return kExitFailure;
    }
    QString error;
    if (const int status = write_whole_file(a->out, zip.readAll(), &error); status != 0) {
        error_line(error);
        return status;
    }
    if (config->integrator.kind != IntegratorKind::Rk4)
        std::fprintf(stderr,
                     "hilbench: note: the FMU integrates with RK4 at T/n_sub; the config's "
                     "integrator %s is not in it\n",
                     name_of(config->integrator.kind).data());
    std::printf("%s: FMI 2.0 Co-Simulation, model %s, GUID %s\n", qPrintable(a->out),
                name_of(config->plant_model).data(), qPrintable(guid));
    return kExitOk;
}

}  // namespace hil::app
