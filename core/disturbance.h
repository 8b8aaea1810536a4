#pragma once

#include <memory>

#include "reference.h"

namespace hil {

// docs/model.md §6.1-§6.2: what the world does to the rig, as waveforms of time. Any may be
// absent (null): no external torque, the parameter p_s at the valve, no payload.
class Disturbance {
  public:
    Disturbance() = default;
    Disturbance(std::unique_ptr<Waveform> torque_nm, std::unique_ptr<Waveform> supply_pa,
                std::unique_ptr<Waveform> payload_kg = nullptr)
        : torque_(std::move(torque_nm)),
          supply_(std::move(supply_pa)),
          payload_(std::move(payload_kg)) {}

    bool empty() const { return !torque_ && !supply_ && !payload_; }
    // Δm(t), kg added to the arm (a load the wearer picks up).
    double payload_kg(double t_s) const { return payload_ ? payload_->at(t_s).value : 0.0; }
    // τ_ext(t), N·m, positive raises θ.
    double torque_nm(double t_s) const { return torque_ ? torque_->at(t_s).value : 0.0; }
    // The supply the plant's valve sees before any fault: the waveform, or `p_s`.
    double supply_pa(double t_s, double p_s) const {
        return supply_ ? supply_->at(t_s).value : p_s;
    }

  private:
    std::unique_ptr<Waveform> torque_;
    std::unique_ptr<Waveform> supply_;
    std::unique_ptr<Waveform> payload_;
};

}  // namespace hil
