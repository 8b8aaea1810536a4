#pragma once

#include <memory>
#include <vector>

#include "core/controllers/controller_info.h"

namespace hil {

// A recorded valve command: u_a[i] held over [i·dt, (i+1)·dt) after the recording's first row
// (the app's config reader loads and checks it: docs/identify.md).
struct ReplayTrack {
    std::vector<double> u_a;  // A
    double dt_s = 1e-3;
    // Seconds of the run the track covers: its rows × dt.
    double covered_s() const { return static_cast<double>(u_a.size()) * dt_s; }
    // The command at t (zero-order hold); the last row's past the end.
    double at(double t_s) const;
};

// u from a recording (controller.type "replay"): a rig's excitation played back, or a run
// replayed through another plant. It ignores the measurement and the reference.
class ReplayController final : public Controller {
  public:
    explicit ReplayController(std::shared_ptr<const ReplayTrack> track);
    ControllerKind kind() const override { return ControllerKind::Replay; }
    double update(const Measurement&, const ReferenceSample&, double t_s) override {
        return track_->at(t_s);
    }
    void reset() override {}
    void apply(const ControllerSettings&) override {}

  private:
    std::shared_ptr<const ReplayTrack> track_;
};

const ControllerInfo& replay_controller();

}  // namespace hil
