#include "core/controllers/replay.h"

#include <cmath>
#include <stdexcept>

namespace hil {

double ReplayTrack::at(double t_s) const {
    if (u_a.empty()) return 0.0;
    // A period's t_k = k·T is a rounded product: the 1e-9 keeps t_k = i·dt in row i.
    const double row = std::floor(t_s / dt_s + 1e-9);
    if (row <= 0.0) return u_a.front();
    const auto i = static_cast<std::size_t>(row);
    return i < u_a.size() ? u_a[i] : u_a.back();
}

ReplayController::ReplayController(std::shared_ptr<const ReplayTrack> track)
    : track_(std::move(track)) {
    if (!track_ || track_->u_a.empty())
        throw std::invalid_argument(
            "controller.replay: no recording loaded (a config naming one: docs/identify.md)");
}

namespace {

std::unique_ptr<Controller> make(ControllerSetup s) {
    return std::make_unique<ReplayController>(std::move(s.replay));
}

}  // namespace

const ControllerInfo& replay_controller() {
    static const ControllerInfo info = [] {
        ControllerInfo row{ControllerKind::Replay, "replay", "Replay a recording", {}, {}, make};
        row.uses_model = false;
        row.uses_replay = true;
        row.reads = ControllerReads::nothing;
        return row;
    }();
    return info;
}

}  // namespace hil
