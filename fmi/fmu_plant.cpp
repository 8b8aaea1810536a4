#include "fmu_plant.h"

#include <time.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "core/format.h"
#include "fmi/si_units.h"

namespace hil::fmi {

namespace {

constexpr JointChannel kInputs[] = {
    {"u_A", "A", true},
    {"tau_ext_Nm", "N.m", false},
    {"p_s_Pa", "Pa", false},
};
// In the order of core's Sensor enum (config_fmu.cpp names a sensor's output by it).
constexpr JointChannel kOutputs[] = {
    {"theta_rad", "rad", true},    {"theta_dot_rad_s", "rad/s", false},
    {"p1_Pa", "Pa", false},        {"p2_Pa", "Pa", false},
    {"p_L_Pa", "Pa", false},       {"x_v_m", "m", false},
    {"x_v_dot_m_s", "m/s", false},
};

[[noreturn]] void refuse(const std::string& key, const std::string& why) {
    throw std::runtime_error(key + ": " + why);
}

std::string names_with(const ModelDescription& md, const std::string& causality) {
    std::string list;
    for (const ScalarVariable& v : md.variables)
        if (v.causality == causality) list += (list.empty() ? "" : ", ") + v.name;
    return list.empty() ? "none" : list;
}

// The scale from the FMU's unit to the joint's: its UnitDefinitions' BaseUnit, when it has
// one; a unit without a definition (or none) is taken as the joint's own SI unit.
void unit_scale(const ModelDescription& md, const ScalarVariable& v, const JointChannel& joint,
                const std::string& key, MappedVariable& out) {
    if (v.unit.empty() || v.unit == joint.unit) return;
    const auto it = md.units.find(v.unit);
    const SiUnit* target = find_si_unit(joint.unit);
    if (it == md.units.end() || !it->second.has_base) {
        const SiUnit* same = find_si_unit(v.unit);
        if (same && target && same == target) return;  // "N.m" and the like, spelled alike
        refuse(key, "the FMU's unit \"" + v.unit + "\" of " + v.name +
                        " has no BaseUnit in its UnitDefinitions, so it cannot be converted to " +
                        joint.unit);
    }
    if (target && it->second.exponents != target->exponents)
        refuse(key, "the FMU's unit \"" + v.unit + "\" of " + v.name + " is not a unit of " +
                        joint.unit + " (its BaseUnit has other exponents)");
    out.factor = it->second.factor;
    out.offset = it->second.offset;
}

const ScalarVariable& mapped(const ModelDescription& md, const std::string& key,
                             const std::string& name, const char* causality) {
    const ScalarVariable* v = md.find(name);
    if (!v)
        refuse(key, "the FMU has no variable \"" + name + "\" (its " + causality +
                        "s: " + names_with(md, causality) + ")");
    if (v->causality != causality)
        refuse(key, "the FMU's variable \"" + name + "\" has causality " + v->causality + ", not " +
                        causality);
    if (v->type != "Real")
        refuse(key, "the FMU's variable \"" + name + "\" is " + v->type +
                        "; only Real variables can be mapped");
    return *v;
}

std::vector<MappedVariable> map_channels(
    const ModelDescription& md, std::span<const JointChannel> channels,
    const std::vector<std::pair<std::string, std::string>>& given, const char* group,
    const char* causality) {
    std::vector<MappedVariable> out;
    for (const auto& [joint, name] : given) {
        const std::string key = std::string("plant.fmu.") + group + "." + joint;
        const auto channel = std::find_if(channels.begin(), channels.end(),
                                          [&](const JointChannel& c) { return joint == c.name; });
        if (channel == channels.end()) {
            std::string allowed;
            for (const JointChannel& c : channels)
                allowed += (allowed.empty() ? "" : ", ") + std::string(c.name);
            refuse(key, "not a joint signal (" + std::string(group) + ": " + allowed + ")");
        }
        const ScalarVariable& v = mapped(md, key, name, causality);
        MappedVariable m{joint, int(channel - channels.begin()), v.value_reference};
        unit_scale(md, v, *channel, key, m);
        out.push_back(m);
    }
    for (const JointChannel& c : channels)
        if (c.required && std::none_of(out.begin(), out.end(),
                                       [&](const MappedVariable& m) { return m.joint == c.name; }))
            refuse(std::string("plant.fmu.") + group + "." + c.name,
                   "required: name the FMU's variable that is the joint's " + std::string(c.name));
    return out;
}

double now_us() {
    timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return double(ts.tv_sec) * 1e6 + double(ts.tv_nsec) * 1e-3;
}

// One instance of the FMU. No allocation in step(): the value buffers and the cost histogram
// are sized here; the logger writes into a fixed buffer.
class FmuPlant final : public ExternalPlant {
  public:
    FmuPlant(std::shared_ptr<const FmuPackage> package, const FmuSpec& spec,
             const FmuPlantFactory::Resolved& r)
        : package_(std::move(package)), f_(package_->functions()), r_(r) {
        for (const MappedVariable& m : r_.inputs) input_vrs_.push_back(m.vr);
        for (const MappedVariable& m : r_.outputs) output_vrs_.push_back(m.vr);
        input_values_.resize(input_vrs_.size());
        output_values_.resize(output_vrs_.size());
        histogram_.assign(kHistogramBins, 0);
        callbacks_.logger = &FmuPlant::log;
        callbacks_.allocateMemory = [](size_t n, size_t size) { return std::calloc(n, size); };
        callbacks_.freeMemory = std::free;
        callbacks_.componentEnvironment = this;
        const std::string uri = package_->resource_uri();
        component_ = f_.instantiate(spec.instance.c_str(), fmi2CoSimulation,
                                    package_->description().guid.c_str(), uri.c_str(), &callbacks_,
                                    fmi2False, fmi2False);
        if (!component_)
            throw std::runtime_error(package_->path() + ": fmi2Instantiate returned NULL" +
                                     (message_[0] ? std::string(" (") + message_ + ")" : ""));
        if (!initialise()) {  // failure_ names the call, its status and what the FMU logged
            const std::string why = failure_;
            f_.free_instance(component_);
            throw std::runtime_error(package_->path() + ": " + why);
        }
    }
    ~FmuPlant() override {
        f_.terminate(component_);
        f_.free_instance(component_);
    }
    FmuPlant(const FmuPlant&) = delete;
    FmuPlant& operator=(const FmuPlant&) = delete;

    bool step(double t_s, double dt_s, double u_a, const PlantInputs& inputs) override {
        const double start = now_us();
        for (size_t i = 0; i < r_.inputs.size(); ++i) {
            const MappedVariable& m = r_.inputs[i];
            const double si = m.channel == 0   ? u_a  // the rows of kInputs
                              : m.channel == 1 ? inputs.tau_ext_nm
                                               : inputs.supply_pa;
            input_values_[i] = (si - m.offset) / m.factor;
        }
        if (!check(
                f_.set_real(component_, input_vrs_.data(), input_vrs_.size(), input_values_.data()),
                "fmi2SetReal", t_s))
            return false;
        const double h = dt_s / r_.steps_per_period;
        for (int k = 0; k < r_.steps_per_period; ++k)
            if (!check(f_.do_step(component_, t_s + k * h, h, fmi2True), "fmi2DoStep", t_s + k * h))
                return false;
        if (!read_outputs(t_s + dt_s)) return false;
        account(now_us() - start);
        return true;
    }
    const Measurement& measurement() const override { return measurement_; }
    const char* failure() const override { return failure_; }
    bool reset() override { return check(f_.reset(component_), "fmi2Reset", 0.0) && initialise(); }
    StepCost step_cost() const override {
        StepCost c;
        c.steps = steps_;
        if (!steps_) return c;
        c.min_us = min_us_;
        c.max_us = max_us_;
        c.mean_us = sum_us_ / double(steps_);
        const std::uint64_t rank = (steps_ * 99 + 99) / 100;
        std::uint64_t seen = 0;
        for (size_t b = 0; b < histogram_.size(); ++b)
            if ((seen += histogram_[b]) >= rank) {
                c.p99_us = std::min(double(b + 1) * kBinUs, max_us_);
                break;
            }
        return c;
    }

  private:
    static constexpr size_t kHistogramBins = 20000;  // 0.1 µs bins up to 2 ms; above: the last
    static constexpr double kBinUs = 0.1;

    static void log(fmi2ComponentEnvironment environment, fmi2String, fmi2Status status, fmi2String,
                    fmi2String message, ...) {
        auto* self = static_cast<FmuPlant*>(environment);
        if (!self || status < fmi2Warning) return;
        va_list args;
        va_start(args, message);
        std::vsnprintf(self->message_, sizeof self->message_, message, args);
        va_end(args);
    }

    bool check(fmi2Status status, const char* call, double t_s) {
        if (status <= fmi2Warning) return true;
        static constexpr const char* kNames[] = {"fmi2OK",    "fmi2Warning", "fmi2Discard",
                                                 "fmi2Error", "fmi2Fatal",   "fmi2Pending"};
        const char* name = unsigned(status) < 6 ? kNames[status] : "an unknown status";
        std::snprintf(failure_, sizeof failure_, "%s returned %s at t = %.9g s%s%s", call, name,
                      t_s, message_[0] ? ": " : "", message_);
        return false;
    }

    bool initialise() {
        if (!check(f_.setup_experiment(component_, fmi2False, 0.0, 0.0, fmi2False, 0.0),
                   "fmi2SetupExperiment", 0.0) ||
            !check(f_.enter_initialization_mode(component_), "fmi2EnterInitializationMode", 0.0))
            return false;
        for (const auto& [vr, value] : r_.parameters)
            if (!check(f_.set_real(component_, &vr, 1, &value), "fmi2SetReal (a parameter)", 0.0))
                return false;
        if (!check(f_.exit_initialization_mode(component_), "fmi2ExitInitializationMode", 0.0) ||
            !read_outputs(0.0))
            return false;
        return true;
    }

    bool read_outputs(double t_s) {
        if (!check(f_.get_real(component_, output_vrs_.data(), output_vrs_.size(),
                               output_values_.data()),
                   "fmi2GetReal", t_s))
            return false;
        constexpr double nan = std::numeric_limits<double>::quiet_NaN();
        Measurement m{nan, nan, nan, nan, nan, nan, nan};
        bool has_p_L = false;
        for (size_t i = 0; i < r_.outputs.size(); ++i) {
            const MappedVariable& o = r_.outputs[i];
            const double v = o.factor * output_values_[i] + o.offset;
            double* fields[] = {&m.theta_rad, &m.theta_dot_rad_s, &m.p1_pa,      &m.p2_pa,
                                &m.p_L_pa,    &m.x_v_m,           &m.x_v_dot_m_s};  // kOutputs
            *fields[o.channel] = v;
            has_p_L |= o.channel == 4;
        }
        if (!has_p_L) m.p_L_pa = m.p1_pa - r_.alpha * m.p2_pa;
        measurement_ = m;
        return true;
    }

    void account(double us) {
        if (steps_ == 0 || us < min_us_) min_us_ = us;
        max_us_ = std::max(max_us_, us);
        sum_us_ += us;
        ++steps_;
        ++histogram_[std::min(size_t(us / kBinUs), kHistogramBins - 1)];
    }

    std::shared_ptr<const FmuPackage> package_;
    const Fmi2Functions& f_;
    FmuPlantFactory::Resolved r_;
    fmi2CallbackFunctions callbacks_{};
    fmi2Component component_ = nullptr;
    std::vector<fmi2ValueReference> input_vrs_, output_vrs_;
    std::vector<double> input_values_, output_values_;
    Measurement measurement_;
    char message_[400] = {};  // the FMU's last warning or error, through its logger
    char failure_[600] = {};
    std::vector<std::uint64_t> histogram_;
    std::uint64_t steps_ = 0;
    double min_us_ = 0.0, max_us_ = 0.0, sum_us_ = 0.0;
};

}  // namespace

std::span<const JointChannel> fmu_inputs() { return kInputs; }
std::span<const JointChannel> fmu_outputs() { return kOutputs; }

FmuPlantFactory::FmuPlantFactory(const FmuSpec& spec, double control_period_s, double alpha)
    : spec_(spec), package_(FmuPackage::open(spec.path)) {
    const ModelDescription& md = package_->description();
    resolved_.inputs = map_channels(md, kInputs, spec.inputs, "inputs", "input");
    resolved_.outputs = map_channels(md, kOutputs, spec.outputs, "outputs", "output");
    resolved_.alpha = alpha;
    for (const auto& [name, value] : spec.parameters) {
        const std::string key = "plant.fmu.parameters." + name;
        const ScalarVariable* v = md.find(name);
        if (!v)
            refuse(key, "the FMU has no parameter \"" + name +
                            "\" (its parameters: " + names_with(md, "parameter") + ")");
        if (v->causality != "parameter")
            refuse(key, "the FMU's variable \"" + name + "\" has causality " + v->causality +
                            ", not parameter");
        if (v->type != "Real")
            refuse(key, "only Real parameters can be set (it is " + v->type + ")");
        if (!std::isfinite(value) || (v->min && value < *v->min) || (v->max && value > *v->max))
            refuse(key, format("%s is outside the FMU's range [%s, %s] %s", shortest(value).c_str(),
                               v->min ? shortest(*v->min).c_str() : "-inf",
                               v->max ? shortest(*v->max).c_str() : "inf", v->unit.c_str()));
        resolved_.parameters.emplace_back(v->value_reference, value);
    }
    resolved_.step_s = spec.step_s > 0.0 ? spec.step_s : control_period_s;
    const double ratio = control_period_s / resolved_.step_s;
    resolved_.steps_per_period = int(std::lround(ratio));
    if (resolved_.steps_per_period < 1 ||
        std::abs(ratio - resolved_.steps_per_period) > 1e-9 * ratio)
        refuse("plant.fmu.step_s",
               format("%s s must divide the control period %s s into whole steps",
                      shortest(resolved_.step_s).c_str(), shortest(control_period_s).c_str()));
}

std::unique_ptr<ExternalPlant> FmuPlantFactory::instantiate() const {
    return std::make_unique<FmuPlant>(package_, spec_, resolved_);
}

std::string FmuPlantFactory::label() const {
    return spec_.path + " (" + package_->description().model_name + ")";
}

std::vector<const ScalarVariable*> FmuPlantFactory::parameters() const {
    std::vector<const ScalarVariable*> out;
    for (const ScalarVariable& v : package_->description().variables)
        if (v.causality == "parameter") out.push_back(&v);
    return out;
}

}  // namespace hil::fmi
