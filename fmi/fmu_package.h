#pragma once

#include <memory>
#include <string>

#include "fmi/fmi2_api.h"
#include "fmi/model_description.h"

// A foreign FMU opened for import: unpacked to a private temporary folder, its
// modelDescription read and its linux64 binary loaded, every function the plant calls resolved.
// Shared by every instance of the FMU (a sweep's runs); the folder goes with the last owner.
namespace hil::fmi {

// The FMI 2.0 Co-Simulation functions an importer calls.
struct Fmi2Functions {
    fmi2GetVersionTYPE* get_version = nullptr;
    fmi2SetDebugLoggingTYPE* set_debug_logging = nullptr;
    fmi2InstantiateTYPE* instantiate = nullptr;
    fmi2FreeInstanceTYPE* free_instance = nullptr;
    fmi2SetupExperimentTYPE* setup_experiment = nullptr;
    fmi2EnterInitializationModeTYPE* enter_initialization_mode = nullptr;
    fmi2ExitInitializationModeTYPE* exit_initialization_mode = nullptr;
    fmi2TerminateTYPE* terminate = nullptr;
    fmi2ResetTYPE* reset = nullptr;
    fmi2GetRealTYPE* get_real = nullptr;
    fmi2SetRealTYPE* set_real = nullptr;
    fmi2DoStepTYPE* do_step = nullptr;
};

class FmuPackage {
  public:
    // Throws std::runtime_error saying what is wrong: not a zip, no modelDescription.xml,
    // malformed XML, not FMI 2.0, no CoSimulation, no linux64 binary, a missing function.
    static std::shared_ptr<const FmuPackage> open(const std::string& fmu_path);
    ~FmuPackage();
    FmuPackage(const FmuPackage&) = delete;
    FmuPackage& operator=(const FmuPackage&) = delete;

    const std::string& path() const { return path_; }
    const ModelDescription& description() const { return description_; }
    const Fmi2Functions& functions() const { return functions_; }
    // The resources folder as the file: URI fmi2Instantiate takes.
    std::string resource_uri() const;

  private:
    FmuPackage() = default;

    std::string path_, folder_;
    ModelDescription description_;
    void* library_ = nullptr;
    Fmi2Functions functions_;
};

}  // namespace hil::fmi
