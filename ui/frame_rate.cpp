#include "ui/frame_rate.h"

#include <algorithm>

namespace hil::ui {

FrameRate::FrameRate(int display_hz)
    : target_hz_(std::clamp(display_hz, kMinHz, kMaxHz)), hz_(target_hz_) {}

void FrameRate::hold(int hz) {
    held_ = true;
    target_hz_ = hz_ = std::clamp(hz, kMinHz, kMaxHz);
}

void FrameRate::restart() {
    hz_ = target_hz_;
    ticks_ = late_ = 0;
}

bool FrameRate::tick(double interval_ms) {
    if (held_ || hz_ <= kMinHz) return false;
    ++ticks_;
    if (interval_ms > 1.5 * 1000.0 / hz_) ++late_;
    if (ticks_ < hz_) return false;  // judged once a second
    const bool behind = 2 * late_ > ticks_;
    ticks_ = late_ = 0;
    if (!behind) return false;
    hz_ = hz_ > 40 ? 40 : kMinHz;
    return true;
}

}  // namespace hil::ui
