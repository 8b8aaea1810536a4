// The exported joint as an FMI 2.0 Co-Simulation FMU: fmi2DoStep runs core's own plant model
// (plant_model.cpp) with core's RK4 sub-steps (rk4_integrator.cpp), the end stops as in the
// loop. Built into a shared library with no Qt, no GSL and a static C++ runtime (CMakeLists).
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <new>
#include <string>

#include "core/rk4_integrator.h"
#include "fmi/fmi2_api.h"
#include "fmi/joint_variables.h"

namespace {

using namespace hil;
using namespace hil::fmi;

enum class Phase { Instantiated, Initializing, Stepping, Terminated, Failed };

// What fmi2Get/SetFMUstate and the serialization keep: everything the outputs and the next
// step depend on. Trivially copyable, so the serialized form is its bytes behind a header.
struct SavedState {
    PlantParameters parameters;
    double x[6];
    double time;
    double inputs[3];
    bool in_contact;
    Phase phase;
};
constexpr char kStateMagic[8] = {'H', 'I', 'L', 'J', 'N', 'T', '0', '1'};

struct Joint {
    std::string name;
    fmi2CallbackFunctions callbacks{};
    bool logging = false;
    PlantKind kind = PlantKind::TwoChamber;
    double max_substep_s = 1e-4;
    PlantParameters start_parameters;
    double start_inputs[3] = {0.0, 0.0, 0.0};
    std::unique_ptr<PlantModel> plant;
    PlantState x = PlantState::Zero();
    double time = 0.0;
    double inputs[3] = {0.0, 0.0, 0.0};  // u_A, tau_ext, p_s as the importer set them
    bool in_contact = false;
    Phase phase = Phase::Instantiated;

    void log(fmi2Status status, const char* category, const std::string& text) const {
        if (callbacks.logger && (logging || status >= fmi2Warning))
            callbacks.logger(callbacks.componentEnvironment, name.c_str(), status, category, "%s",
                             text.c_str());
    }
    fmi2Status error(const std::string& text) const {
        log(fmi2Error, "logStatusError", text);
        return fmi2Error;
    }
    void restart() {
        plant->set_parameters(start_parameters);
        std::memcpy(inputs, start_inputs, sizeof inputs);
        x = plant->initial_state();
        time = 0.0;
        in_contact = false;
        phase = Phase::Instantiated;
    }
    void save(SavedState& s) const {
        s.parameters = plant->parameters();
        std::memcpy(s.x, x.data(), sizeof s.x);
        s.time = time;
        std::memcpy(s.inputs, inputs, sizeof inputs);
        s.in_contact = in_contact;
        s.phase = phase;
    }
    void load(const SavedState& s) {
        plant->set_parameters(s.parameters);
        std::memcpy(x.data(), s.x, sizeof s.x);
        time = s.time;
        std::memcpy(inputs, s.inputs, sizeof inputs);
        in_contact = s.in_contact;
        phase = s.phase;
    }
};

Joint* joint(fmi2Component c) { return static_cast<Joint*>(c); }

bool parse_double(std::string_view text, double& value) {
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc() && end == text.data() + text.size();
}

// "file:///a%20b/resources/" (or file:/..., file://localhost/...) to "/a b/resources/".
std::string path_from_uri(std::string_view uri) {
    if (uri.starts_with("file://localhost/"))
        uri.remove_prefix(16);
    else if (uri.starts_with("file:///"))
        uri.remove_prefix(7);
    else if (uri.starts_with("file:/"))
        uri.remove_prefix(5);
    else
        return {};
    std::string path;
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size()) {
            int byte = 0;
            const auto [end, ec] =
                std::from_chars(uri.data() + i + 1, uri.data() + i + 3, byte, 16);
            if (ec == std::errc() && end == uri.data() + i + 3) {
                path += char(byte);
                i += 2;
                continue;
            }
        }
        path += uri[i];
    }
    if (!path.empty() && path.back() != '/') path += '/';
    return path;
}

// Reads resources/start_values.txt into the joint; the message on failure.
std::string read_start_values(Joint& j, const std::string& folder, std::string_view guid) {
    const std::string file = folder + std::string(kStartFileName);
    // stdio, not iostreams: the static C++ runtime stays small without the locale machinery.
    std::FILE* in = std::fopen(file.c_str(), "r");
    if (!in) return "cannot read " + file + ": " + std::strerror(errno);
    std::string text;
    char chunk[4096];
    for (size_t got; (got = std::fread(chunk, 1, sizeof chunk, in)) > 0;) text.append(chunk, got);
    std::fclose(in);
    std::string line, file_guid;
    int line_number = 0;
    for (size_t at = 0; at < text.size();) {
        const size_t end = std::min(text.find('\n', at), text.size());
        line = text.substr(at, end - at);
        at = end + 1;
        ++line_number;
        const size_t space = line.find(' ');
        const std::string key = line.substr(0, space);
        const std::string rest = space == std::string::npos ? "" : line.substr(space + 1);
        const size_t second = rest.find(' ');
        const std::string name = rest.substr(0, second);
        double value = 0.0;
        const auto bad = [&] { return file + ":" + std::to_string(line_number) + ": " + line; };
        if (key == "guid") {
            file_guid = rest;
        } else if (key == "model") {
            if (rest == "two_chamber")
                j.kind = PlantKind::TwoChamber;
            else if (rest == "reduced")
                j.kind = PlantKind::Reduced;
            else
                return bad() + " (model: two_chamber or reduced)";
        } else if (key == "max_substep_s") {
            if (!parse_double(rest, j.max_substep_s) || !(j.max_substep_s > 0.0)) return bad();
        } else if (key == "param" || key == "input") {
            if (second == std::string::npos || !parse_double(rest.substr(second + 1), value))
                return bad();
            if (key == "param") {
                const ParameterInfo* info = find_parameter(name);
                if (!info) return bad() + " (no such parameter)";
                j.start_parameters.*(info->member) = value;
            } else {
                bool found = false;
                for (const JointSignal& s : kJointSignals)
                    if (s.causality == Causality::Input && s.name == name) {
                        j.start_inputs[s.vr] = value;
                        found = true;
                    }
                if (!found) return bad() + " (no such input)";
            }
        } else if (!key.empty()) {
            return bad() + " (unknown key)";
        }
    }
    if (file_guid != guid)
        return "the GUID " + std::string(guid) + " is not this FMU's (" + file_guid + ")";
    const auto problems = validate(j.start_parameters);
    if (!problems.empty()) return file + ": " + problems.front().message;
    return {};
}

const ParameterInfo* parameter_of(fmi2ValueReference vr) {
    const auto table = parameter_table();
    if (vr < kParameterVrBase || vr - kParameterVrBase >= table.size()) return nullptr;
    return &table[vr - kParameterVrBase];
}

bool has_output(const Joint& j, fmi2ValueReference vr) {
    for (const JointSignal& s : kJointSignals)
        if (s.vr == vr && s.causality == Causality::Output && signal_in_model(s, j.kind))
            return true;
    return false;
}

bool real_output(const Joint& j, fmi2ValueReference vr, double& value) {
    if (!has_output(j, vr)) return false;
    const Measurement m = j.plant->measure(j.x);
    switch (vr) {
        case kVrTheta:
            value = m.theta_rad;
            return true;
        case kVrThetaDot:
            value = m.theta_dot_rad_s;
            return true;
        case kVrP1:
            value = m.p1_pa;
            return true;
        case kVrP2:
            value = m.p2_pa;
            return true;
        case kVrPL:
            value = m.p_L_pa;
            return true;
        case kVrXv:
            value = m.x_v_m;
            return true;
        case kVrXvDot:
            value = m.x_v_dot_m_s;
            return true;
        default:
            return false;
    }
}

// A parameter set by the importer: its range, whether it may change now, the constraints
// between parameters. The model keeps the old value when refused.
fmi2Status set_parameter(Joint& j, const ParameterInfo& info, double value) {
    const bool tunable = parameter_tunable(info.key);
    if (j.phase == Phase::Stepping && !tunable)
        return j.error("fmi2SetReal: " + std::string(info.key) +
                       " is fixed (variability fixed): it may be set only before "
                       "fmi2ExitInitializationMode");
    const std::string range = check_range(info, value);
    if (!range.empty()) return j.error("fmi2SetReal: " + range);
    PlantParameters p = j.plant->parameters();
    p.*(info.member) = value;
    const auto problems = validate(p);
    if (!problems.empty()) return j.error("fmi2SetReal: " + problems.front().message);
    j.plant->set_parameters(p);
    if (j.phase != Phase::Stepping) j.x = j.plant->initial_state();
    return fmi2OK;
}

fmi2Status not_supported(fmi2Component c, const char* what) {
    return joint(c)->error(std::string(what) +
                           " is not supported by this FMU (Co-Simulation "
                           "only, Real and Boolean variables)");
}

}  // namespace

extern "C" {

const char* fmi2GetTypesPlatform(void) { return "default"; }
const char* fmi2GetVersion(void) { return "2.0"; }

fmi2Component fmi2Instantiate(fmi2String instance_name, fmi2Type type, fmi2String guid,
                              fmi2String resource_location, const fmi2CallbackFunctions* functions,
                              fmi2Boolean /*visible*/, fmi2Boolean logging_on) {
    std::unique_ptr<Joint> j(new (std::nothrow) Joint);
    if (!j) return nullptr;
    j->name = instance_name ? instance_name : "joint";
    if (functions) j->callbacks = *functions;
    j->logging = logging_on;
    if (type != fmi2CoSimulation) {
        j->error("fmi2Instantiate: this FMU is for Co-Simulation only");
        return nullptr;
    }
    const std::string folder = path_from_uri(resource_location ? resource_location : "");
    if (folder.empty()) {
        j->error("fmi2Instantiate: the resource location \"" +
                 std::string(resource_location ? resource_location : "(null)") +
                 "\" is not a file: URI");
        return nullptr;
    }
    const std::string problem = read_start_values(*j, folder, guid ? guid : "");
    if (!problem.empty()) {
        j->error("fmi2Instantiate: " + problem);
        return nullptr;
    }
    j->plant = make_plant(j->kind, j->start_parameters);
    j->restart();
    return j.release();
}

void fmi2FreeInstance(fmi2Component c) { delete joint(c); }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean logging_on, size_t,
                               const fmi2String[]) {
    joint(c)->logging = logging_on;
    return fmi2OK;
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean, fmi2Real, fmi2Real start_time,
                               fmi2Boolean, fmi2Real) {
    joint(c)->time = start_time;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    joint(c)->phase = Phase::Initializing;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Joint& j = *joint(c);
    j.x = j.plant->initial_state();
    j.in_contact = j.plant->at_end_stop(j.x);
    j.phase = Phase::Stepping;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) {
    joint(c)->phase = Phase::Terminated;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
    joint(c)->restart();
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real value[]) {
    const Joint& j = *joint(c);
    for (size_t i = 0; i < n; ++i) {
        if (vr[i] <= kVrSupply)
            value[i] = j.inputs[vr[i]];
        else if (const ParameterInfo* info = parameter_of(vr[i]))
            value[i] = j.plant->parameters().*(info->member);
        else if (!real_output(j, vr[i], value[i]))
            return j.error("fmi2GetReal: no Real variable has value reference " +
                           std::to_string(vr[i]));
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                       const fmi2Real value[]) {
    Joint& j = *joint(c);
    for (size_t i = 0; i < n; ++i) {
        if (vr[i] <= kVrSupply) {
            if (!std::isfinite(value[i]))
                return j.error("fmi2SetReal: input " + std::string(kJointSignals[vr[i]].name) +
                               " = " + std::to_string(value[i]) + " is not finite");
            j.inputs[vr[i]] = value[i];
        } else if (const ParameterInfo* info = parameter_of(vr[i])) {
            if (const fmi2Status s = set_parameter(j, *info, value[i]); s != fmi2OK) return s;
        } else {
            return j.error("fmi2SetReal: value reference " + std::to_string(vr[i]) +
                           " is no input or parameter");
        }
    }
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                          fmi2Boolean value[]) {
    const Joint& j = *joint(c);
    for (size_t i = 0; i < n; ++i) {
        if (vr[i] != kVrEndstop)
            return j.error("fmi2GetBoolean: no Boolean variable has value reference " +
                           std::to_string(vr[i]));
        value[i] = j.plant->at_end_stop(j.x) ? fmi2True : fmi2False;
    }
    return fmi2OK;
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real current_point, fmi2Real step_size, fmi2Boolean) {
    Joint& j = *joint(c);
    if (j.phase != Phase::Stepping)
        return j.error("fmi2DoStep: call fmi2ExitInitializationMode first");
    if (!(step_size > 0.0) || !std::isfinite(step_size))
        return j.error("fmi2DoStep: the step " + std::to_string(step_size) + " s must be positive");
    // Sub-steps of at most max_substep_s: a step of the loop's period takes exactly the loop's
    // n_sub sub-steps of T/n_sub (the same arithmetic as the native plant).
    const int substeps = std::max(1, int(std::ceil(step_size / j.max_substep_s * (1 - 1e-12))));
    PlantInputs inputs;
    inputs.tau_ext_nm = j.inputs[kVrTauExt];
    inputs.supply_pa = j.inputs[kVrSupply];
    j.plant->set_inputs(inputs);
    Rk4Integrator(substeps).advance(*j.plant, j.x, j.inputs[kVrU], step_size);
    j.in_contact = j.plant->at_end_stop(j.x);
    for (int i = 0; i < j.plant->dimension(); ++i) {
        if (!std::isfinite(j.x[i])) {
            j.phase = Phase::Failed;
            return j.error("fmi2DoStep: the state " + std::string(j.plant->state_names()[i]) +
                           " is not finite at t = " + std::to_string(current_point + step_size) +
                           " s");
        }
    }
    j.time = current_point + step_size;
    return fmi2OK;
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* state) {
    auto* saved = static_cast<SavedState*>(*state);
    if (!saved) saved = new (std::nothrow) SavedState;
    if (!saved) return joint(c)->error("fmi2GetFMUstate: out of memory");
    joint(c)->save(*saved);
    *state = saved;
    return fmi2OK;
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
    if (!state) return joint(c)->error("fmi2SetFMUstate: no state given");
    joint(c)->load(*static_cast<const SavedState*>(state));
    return fmi2OK;
}

fmi2Status fmi2FreeFMUstate(fmi2Component, fmi2FMUstate* state) {
    delete static_cast<SavedState*>(*state);
    *state = nullptr;
    return fmi2OK;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component, fmi2FMUstate, size_t* size) {
    *size = sizeof kStateMagic + sizeof(SavedState);
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte bytes[],
                                 size_t size) {
    if (!state || size < sizeof kStateMagic + sizeof(SavedState))
        return joint(c)->error(
            "fmi2SerializeFMUstate: the buffer is smaller than "
            "fmi2SerializedFMUstateSize");
    std::memcpy(bytes, kStateMagic, sizeof kStateMagic);
    std::memcpy(bytes + sizeof kStateMagic, state, sizeof(SavedState));
    return fmi2OK;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size,
                                   fmi2FMUstate* state) {
    if (size != sizeof kStateMagic + sizeof(SavedState) ||
        std::memcmp(bytes, kStateMagic, sizeof kStateMagic) != 0)
        return joint(c)->error(
            "fmi2DeSerializeFMUstate: these bytes are not a state of this "
            "FMU's version");
    auto* saved = static_cast<SavedState*>(*state);
    if (!saved) saved = new (std::nothrow) SavedState;
    if (!saved) return joint(c)->error("fmi2DeSerializeFMUstate: out of memory");
    std::memcpy(static_cast<void*>(saved), bytes + sizeof kStateMagic, sizeof(SavedState));
    *state = saved;
    return fmi2OK;
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind, fmi2Status*) {
    return not_supported(c, "fmi2GetStatus (no asynchronous steps)");
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Real* value) {
    if (kind != fmi2LastSuccessfulTime) return not_supported(c, "fmi2GetRealStatus");
    *value = joint(c)->time;
    return fmi2OK;
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) {
    return not_supported(c, "fmi2GetIntegerStatus");
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Boolean* value) {
    if (kind != fmi2Terminated) return not_supported(c, "fmi2GetBooleanStatus");
    *value = joint(c)->phase == Phase::Terminated;
    return fmi2OK;
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) {
    return not_supported(c, "fmi2GetStringStatus");
}
fmi2Status fmi2CancelStep(fmi2Component c) {
    return not_supported(c, "fmi2CancelStep (steps are synchronous)");
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference[], size_t n, fmi2Integer[]) {
    return n == 0 ? fmi2OK : not_supported(c, "fmi2GetInteger");
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference[], size_t n,
                          const fmi2Integer[]) {
    return n == 0 ? fmi2OK : not_supported(c, "fmi2SetInteger");
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference[], size_t n,
                          const fmi2Boolean[]) {
    return n == 0 ? fmi2OK : not_supported(c, "fmi2SetBoolean (endstop is an output)");
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference[], size_t n, fmi2String[]) {
    return n == 0 ? fmi2OK : not_supported(c, "fmi2GetString");
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference[], size_t n,
                         const fmi2String[]) {
    return n == 0 ? fmi2OK : not_supported(c, "fmi2SetString");
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], size_t,
                                        const fmi2ValueReference[], size_t, const fmi2Real[],
                                        fmi2Real[]) {
    return not_supported(c, "fmi2GetDirectionalDerivative");
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t,
                                       const fmi2Integer[], const fmi2Real[]) {
    return not_supported(c, "fmi2SetRealInputDerivatives (inputs are held over a step)");
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t,
                                        const fmi2Integer[], fmi2Real[]) {
    return not_supported(c, "fmi2GetRealOutputDerivatives");
}

}  // extern "C"
