#include "simulation.h"

#include <limits>

#include "format.h"

namespace hil {

void fill_sample(Sample& out, std::uint64_t sequence, double t_s, const Measurement& truth,
                 const ControlOutput& control) {
    out.sequence = sequence;
    out.t_s = t_s;
    out.theta_rad = truth.theta_rad;
    out.theta_ref_rad = control.reference.theta_rad;
    out.error_rad = truth.theta_rad - control.reference.theta_rad;
    out.theta_dot_rad_s = truth.theta_dot_rad_s;
    out.p_L_pa = truth.p_L_pa;
    out.p1_pa = truth.p1_pa;
    out.p2_pa = truth.p2_pa;
    out.x_v_m = truth.x_v_m;
    out.x_v_dot_m_s = truth.x_v_dot_m_s;
    out.u_a = control.u_a;
    out.u_applied_a = control.u_a;
    out.internal = control.internal;
    out.command_clipped = control.clipped;
    out.endstop_hit = false;
    out.safety = control.safety;
}

Simulation::Simulation(SimulationSetup setup)
    : plant_(setup.plant_kind, setup.plant_parameters, setup.integrator, std::move(setup.rig),
             setup.period_s, setup.external_plant.get()),
      control_(std::move(setup.controller), setup.reference, std::move(setup.reference_table),
               setup.plant_parameters.i_max, std::move(setup.sensing), setup.safety,
               setup.plant_parameters.theta_min, setup.plant_parameters.theta_max),
      signal_path_(setup.signal_path ? std::move(setup.signal_path)
                                     : std::make_unique<IdealSignalPath>()),
      period_s_(setup.period_s) {}

void Simulation::reset() {
    plant_.reset();
    control_.reset();
    period_index_ = 0;
    failure_ = PeriodStatus::Ok;
    failed_variable_ = nullptr;
}

void Simulation::apply(const LiveSettings& settings) {
    control_.controller().apply(settings.controller);
    control_.sensing().set_model(settings.controller.model);
    control_.set_reference(settings.reference, time_s());
    control_.set_current_limit(settings.plant.i_max);
    plant_.set_parameters(settings.plant);
    settings_generation_ = settings.generation ? settings.generation : settings_generation_ + 1;
}

PeriodStatus Simulation::run_period(Sample& out) {
    const double t = time_s();
    plant_.begin_period(t);
    const Measurement truth = plant_.measure();
    const Measurement seen = signal_path_->sense(plant_.sense(truth, t));
    if (signal_path_->failed()) {
        failed_time_s_ = t;
        return failure_ = PeriodStatus::DaqFailed;
    }
    const ControlOutput control = control_.compute(seen, t);
    if (!control.finite) {
        failed_variable_ = "u";
        failed_time_s_ = t;
        return failure_ = PeriodStatus::NonFiniteCommand;
    }
    fill_sample(out, period_index_, t, truth, control);
    out.settings_generation = settings_generation_;
    fill_rig_columns(out, plant_, seen.theta_rad);
    out.measured = seen;
    if (const EkfObserver* observer = control_.sensing().observer()) {
        out.estimated = true;
        const PlantState estimate = observer->estimate();
        for (int i = 0; i < 6; ++i) out.estimate[static_cast<std::size_t>(i)] = estimate[i];
        // An external plant's true state is its own: no NEES against it.
        out.estimate_nees = plant_.external() ? std::numeric_limits<double>::quiet_NaN()
                                              : observer->nees(plant_.state());
    }
    if (control.stop) {  // the safety monitor ends the run: this row is its last
        ++period_index_;
        return PeriodStatus::SafetyStop;
    }
    const double valve_a = signal_path_->actuate(control.u_a);
    out.u_applied_a = valve_a;
    if (signal_path_->failed()) {  // the period is not finished: no row, the plant not advanced
        failed_time_s_ = t;
        return failure_ = PeriodStatus::DaqFailed;
    }
    const PeriodStatus status = plant_.advance(valve_a, period_s_, out.endstop_hit);
    ++period_index_;
    if (status != PeriodStatus::Ok) {
        failed_variable_ = plant_.failed_variable();
        failed_time_s_ = time_s();
        failure_ = status;
    }
    return status;
}

void fill_rig_columns(Sample& out, const PlantStage& plant, double theta_measured_rad) {
    out.tau_ext_nm = plant.tau_ext_nm();
    out.p_s_plant_pa = plant.supply_pa();
    out.theta_measured_rad = theta_measured_rad;
    out.faults_active = plant.faults_active();
}

std::string failure_text(PeriodStatus status, const char* variable, double t_s) {
    switch (status) {
        case PeriodStatus::IntegratorFailed:
            return format(
                "the integrator failed to reach t = %s s (GSL could not meet the tolerance)",
                shortest(t_s).c_str());
        case PeriodStatus::NonFiniteCommand:
            return format("the controller's command u became non-finite at t = %s s",
                          shortest(t_s).c_str());
        case PeriodStatus::NonFiniteState:
            return format("state %s became non-finite at t = %s s", variable ? variable : "?",
                          shortest(t_s).c_str());
        case PeriodStatus::DaqFailed:
            return format("the DAQ failed at t = %s s", shortest(t_s).c_str());
        case PeriodStatus::PlantFailed:
            return format("the plant failed a step at t = %s s: %s", shortest(t_s).c_str(),
                          variable ? variable : "?");
        case PeriodStatus::SafetyStop:
        case PeriodStatus::Ok:
            break;
    }
    return {};
}

std::string Simulation::failure_message() const {
    if (failure_ == PeriodStatus::DaqFailed)
        return signal_path_->failure_text() + " at t = " + shortest(failed_time_s_) + " s";
    return failure_text(failure_, failed_variable_, failed_time_s_);
}

}  // namespace hil
