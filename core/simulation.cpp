#include "simulation.h"

#include <algorithm>
#include <cmath>

#include "format.h"

namespace hil {

Simulation::Simulation(SimulationSetup setup)
    : plant_(make_plant(setup.plant_kind, setup.plant_parameters)),
      controller_(std::move(setup.controller)),
      reference_(std::move(setup.reference)),
      signal_path_(setup.signal_path ? std::move(setup.signal_path)
                                     : std::make_unique<IdealSignalPath>()),
      period_s_(setup.period_s),
      state_(plant_->initial_state()) {
    integrator_ = make_integrator(setup.integrator, plant_->dimension());
}

void Simulation::reset() {
    state_ = plant_->initial_state();
    period_index_ = 0;
    in_contact_ = false;
    failed_variable_ = nullptr;
    failure_ = StepStatus::Ok;
    controller_->reset();
}

StepStatus Simulation::step(Sample& out) {
    const double t = time_s();
    const Measurement truth = plant_->measure(state_);
    const Measurement seen = signal_path_->sense(truth);
    const WaveSample wave = reference_->at(t);
    const ReferenceSample reference{wave.value, wave.first_derivative, wave.second_derivative};

    const double i_max = plant_->parameters().i_max;
    const double u_raw = controller_->update(seen, reference, t);
    if (!std::isfinite(u_raw)) {
        failed_variable_ = "u";
        failed_time_s_ = t;
        return failure_ = StepStatus::NonFiniteCommand;
    }
    const double u = std::clamp(u_raw, -i_max, i_max);
    const double u_valve = signal_path_->actuate(u);

    out.sequence = period_index_;
    out.t_s = t;
    out.theta_rad = truth.theta_rad;
    out.theta_ref_rad = reference.theta_rad;
    out.error_rad = truth.theta_rad - reference.theta_rad;
    out.theta_dot_rad_s = truth.theta_dot_rad_s;
    out.p_L_pa = truth.p_L_pa;
    out.p1_pa = truth.p1_pa;
    out.p2_pa = truth.p2_pa;
    out.x_v_m = truth.x_v_m;
    out.x_v_dot_m_s = truth.x_v_dot_m_s;
    out.u_a = u;
    out.backstepping_e = controller_->errors();
    out.command_clipped = u != u_raw;

    const bool touched = integrator_->advance(*plant_, state_, u_valve, period_s_);
    out.endstop_hit = touched && !in_contact_;
    in_contact_ = plant_->at_end_stop(state_);
    ++period_index_;

    if (integrator_->failed()) {
        failed_variable_ = "integrator";
        failed_time_s_ = time_s();
        return failure_ = StepStatus::IntegratorFailed;
    }
    for (int i = 0; i < plant_->dimension(); ++i) {
        if (!std::isfinite(state_[i])) {
            failed_variable_ = plant_->state_names()[i].data();
            failed_time_s_ = time_s();
            return failure_ = StepStatus::NonFiniteState;
        }
    }
    return StepStatus::Ok;
}

std::string Simulation::failure_message() const {
    if (failure_ == StepStatus::IntegratorFailed) {
        return format("the integrator failed to reach t = %s s (GSL could not meet the "
                      "tolerance)",
                      shortest(failed_time_s_).c_str());
    }
    if (failure_ == StepStatus::NonFiniteCommand) {
        return format("the controller's command u became non-finite at t = %s s",
                      shortest(failed_time_s_).c_str());
    }
    if (failure_ == StepStatus::NonFiniteState) {
        return format("state %s became non-finite at t = %s s", failed_variable_,
                      shortest(failed_time_s_).c_str());
    }
    return {};
}

}  // namespace hil
