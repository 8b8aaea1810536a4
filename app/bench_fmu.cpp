// `hilbench bench`'s FMU lines: one period of the native plant beside the exported joint FMU
// imported back as the plant (the same code behind fmi2SetReal/fmi2DoStep/fmi2GetReal), so
// the difference is what the FMI calls cost.
#include <QTemporaryDir>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "commands.h"
#include "core/plant_stage.h"
#include "fmi/fmu_plant.h"
#include "fmu_export.h"
#include "rt_worker/monotonic_clock.h"

namespace hil::app {

namespace {

// The plant alone over `periods` 1 ms periods under a varying u: µs per period, best of repeats.
double plant_us(const ExternalPlantFactory* external, long periods, int repeats) {
    double best = 1e300;
    for (int r = 0; r < repeats; ++r) {
        PlantStage plant(PlantKind::TwoChamber, PlantParameters{}, IntegratorSettings{}, {}, 1e-3,
                         external);
        bool hit = false;
        const std::int64_t start_ns = rt::monotonic_now_ns();
        for (long k = 0; k < periods; ++k) {
            plant.begin_period(double(k) * 1e-3);
            plant.advance(2e-3 * std::sin(double(k) * 6e-3), 1e-3, hit);
        }
        const double elapsed = double(rt::monotonic_now_ns() - start_ns) * 1e-3;
        best = std::min(best, elapsed / double(periods));
    }
    return best;
}

}  // namespace

void bench_fmu_plant(long periods, int repeats) {
    QTemporaryDir dir;
    const QString path = dir.filePath("joint.fmu");
    if (const QString problem = write_joint_fmu(RunConfig{}, path); !problem.isEmpty()) {
        std::printf("\nFMU plant: not measured (%s)\n", qPrintable(problem));
        return;
    }
    fmi::FmuSpec spec;
    spec.path = path.toStdString();
    for (const fmi::JointChannel& c : fmi::fmu_inputs()) spec.inputs.emplace_back(c.name, c.name);
    for (const fmi::JointChannel& c : fmi::fmu_outputs()) spec.outputs.emplace_back(c.name, c.name);
    const fmi::FmuPlantFactory fmu(spec, 1e-3, derive(PlantParameters{}).alpha);
    const double native = plant_us(nullptr, periods, repeats);
    const double imported = plant_us(&fmu, periods, repeats);
    const double overhead = imported - native;
    std::printf(
        "\nThe plant alone (two_chamber, 10 RK4 sub-steps), best of %d runs of %ld periods:\n"
        "  native PlantStage:                       %.3f us/period\n"
        "  the exported FMU imported back as plant: %.3f us/period\n"
        "  FMI call overhead (SetReal 3, DoStep, GetReal 7): %+.3f us/period (target <= 1 us: "
        "%s)\n",
        repeats, periods, native, imported, overhead, overhead <= 1.0 ? "met" : "NOT met");
}

}  // namespace hil::app
