#include "core/controllers/open_loop.h"

namespace hil {

OpenLoopController::OpenLoopController(std::unique_ptr<Waveform> stimulus)
    : stimulus_(std::move(stimulus)) {}

double OpenLoopController::update(const Measurement&, const ReferenceSample&, double t_s) {
    return stimulus_->at(t_s).value;  // in A
}

namespace {

std::unique_ptr<Controller> make(ControllerSetup s) {
    return std::make_unique<OpenLoopController>(std::move(s.stimulus));
}

}  // namespace

const ControllerInfo& open_loop_controller() {
    static const ControllerInfo info = [] {
        ControllerInfo row{ControllerKind::OpenLoop, "open_loop", "Open loop", {}, {}, make};
        row.uses_model = false;
        row.uses_stimulus = true;
        row.reads = ControllerReads::nothing;
        return row;
    }();
    return info;
}

}  // namespace hil
