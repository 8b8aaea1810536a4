#pragma once

namespace hil::ui {

// The rate the window drains the live ring and redraws the plots: the display's (clamped to
// 30-60 Hz), stepped down to 40 and then 30 Hz when the window cannot keep up: more than half
// the ticks of a second came over 1.5 periods after the one before. A rate set by hand
// (gui-bench --tick-hz) is held.
class FrameRate {
  public:
    static constexpr int kMinHz = 30;
    static constexpr int kMaxHz = 60;

    explicit FrameRate(int display_hz);

    int hz() const { return hz_; }
    int target_hz() const { return target_hz_; }  // what it started from: the display's
    bool slowed() const { return hz_ < target_hz_; }
    void hold(int hz);  // a fixed rate: no stepping down
    void restart();     // a new run: the display's rate again (unless held)
    // A tick came `interval_ms` after the one before: true when hz() changed.
    bool tick(double interval_ms);

  private:
    int target_hz_;
    int hz_;
    bool held_ = false;
    int ticks_ = 0, late_ = 0;
};

}  // namespace hil::ui
