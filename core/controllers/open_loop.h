#pragma once

#include "core/controllers/controller_info.h"

namespace hil {

// u is the stimulus itself (A): for checking the plant alone.
class OpenLoopController final : public Controller {
  public:
    explicit OpenLoopController(std::unique_ptr<Waveform> stimulus);
    ControllerKind kind() const override { return ControllerKind::OpenLoop; }
    double update(const Measurement& y, const ReferenceSample& reference, double t_s) override;
    void reset() override {}
    void apply(const ControllerSettings&) override {}

  private:
    std::unique_ptr<Waveform> stimulus_;
};

const ControllerInfo& open_loop_controller();

}  // namespace hil
