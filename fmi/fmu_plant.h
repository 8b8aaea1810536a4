#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/external_plant.h"
#include "fmi/fmu_package.h"

// A foreign FMI 2.0 Co-Simulation FMU as the joint's plant (docs/fmi.md): its variables mapped
// to the joint's signals, instantiated and initialised before the first period; in the loop
// one fmi2SetReal, the fmi2DoSteps of one period and one fmi2GetReal.
namespace hil::fmi {

// plant.fmu in a config: the joint's signal names (the exported FMU's: u_A, tau_ext_Nm,
// p_s_Pa; theta_rad, theta_dot_rad_s, p1_Pa, p2_Pa, p_L_Pa, x_v_m, x_v_dot_m_s) to the FMU's
// variable names.
struct FmuSpec {
    std::string path;
    std::string instance = "rig";
    double step_s = 0.0;  // the FMU's communication step; 0: the control period
    std::vector<std::pair<std::string, std::string>> inputs, outputs;
    std::vector<std::pair<std::string, double>> parameters;
};

// The joint's inputs and outputs an FMU may give, with their SI units.
struct JointChannel {
    const char* name;
    const char* unit;  // core's spelling (si_units.h)
    bool required;
};
std::span<const JointChannel> fmu_inputs();
std::span<const JointChannel> fmu_outputs();

// One mapped variable: value in the joint's SI unit = factor * FMU value + offset.
struct MappedVariable {
    std::string joint;  // the joint's signal
    int channel = 0;    // its row in fmu_inputs() or fmu_outputs()
    unsigned vr = 0;
    double factor = 1.0, offset = 0.0;
};

class FmuPlantFactory final : public ExternalPlantFactory {
  public:
    // Opens the FMU and checks the mapping against its modelDescription. Throws
    // std::runtime_error, naming the key (plant.fmu.outputs.theta_rad, ...) and what is wrong.
    // `alpha` gives p_L = p1 − α p2 when the FMU gives the chambers but not p_L.
    FmuPlantFactory(const FmuSpec& spec, double control_period_s, double alpha);

    std::unique_ptr<ExternalPlant> instantiate() const override;
    std::string label() const override;

    // The FMU's parameters as the modelDescription declares them (the window's table).
    std::vector<const ScalarVariable*> parameters() const;

    struct Resolved {
        std::vector<MappedVariable> inputs, outputs;
        std::vector<std::pair<unsigned, double>> parameters;  // vr, value in the FMU's unit
        int steps_per_period = 1;
        double step_s = 0.0;
        double alpha = 0.0;
    };

  private:
    FmuSpec spec_;
    std::shared_ptr<const FmuPackage> package_;
    Resolved resolved_;
};

}  // namespace hil::fmi
