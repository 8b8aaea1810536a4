#pragma once

#include "reference.h"

namespace hil {

// The reference θ_d as a running loop sees it across live changes, so a typed value never makes
// θ_d jump:
// - a frequency change of a sine or square keeps its phase: the wave goes on from the point of its
//   cycle it had reached (an equivalent time shift), at the new rate;
// - whatever else differs (amplitude, offset, phase, step values, a chirp's band) is reached
//   smoothly: the gap between the old and the new wave at the change (value and slope) is carried
//   and faded out with a smoothstep over kRampS, so θ_d and θ̇_d stay continuous.
// Without a change, at(t) is exactly evaluate(shape, t). No allocation, no I/O.
class LiveReference {
  public:
    static constexpr double kRampS = 0.5;

    explicit LiveReference(const WaveShape& shape) : shape_(shape) {}

    // The new shape from t_s on (a period boundary of the loop).
    void set(const WaveShape& shape, double t_s);
    // Back to the shape as given from t = 0: no time shift, no fade.
    void reset();
    WaveSample at(double t_s) const;
    const WaveShape& shape() const { return shape_; }

  private:
    double local_time(double t_s) const;

    WaveShape shape_;
    double shift_s_ =
        0.0;  // sine/square: evaluated at t − shift (phase kept on a frequency change)
    double fade_from_s_ = 0.0;
    double gap_ = 0.0;        // old − new at fade_from_s_
    double gap_slope_ = 0.0;  // old' − new' at fade_from_s_
    bool fading_ = false;
};

}  // namespace hil
