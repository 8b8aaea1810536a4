#pragma once

#include "enum_names.h"

namespace hil {

enum class LowPassKind { None, FirstOrder, SecondOrder };
inline constexpr EnumName<LowPassKind> kLowPassKindNames[] = {
    {LowPassKind::None, "none", "None"},
    {LowPassKind::FirstOrder, "lowpass1", "1st order"},
    {LowPassKind::SecondOrder, "lowpass2", "2nd order"},
};
constexpr EnumNames<LowPassKind> enum_names(LowPassKind) { return kLowPassKindNames; }

// A low-pass filter of one channel, sampled at T. Both orders are the bilinear (Tustin)
// discretisation of their analog prototype, pre-warped at the cutoff (Ω = (2/T)·tan(π f_c T)),
// so the digital filter's −3 dB point is exactly f_c:
//   first order   H(s) = Ω / (s + Ω)
//   second order  H(s) = Ω² / (s² + √2 Ω s + Ω²)   (Butterworth, ζ = 1/√2)
// Direct form II transposed; the first sample sets the state to rest at that value, so a
// pressure channel starting at 9 MPa does not ring up from 0. No allocation.
class LowPassFilter {
  public:
    LowPassFilter() = default;  // None: passes values through
    // 0 < cutoff_hz < 1/(2T) (the caller validated it).
    LowPassFilter(LowPassKind kind, double cutoff_hz, double period_s);

    double filter(double x) noexcept;
    void reset() noexcept { started_ = false; }
    LowPassKind kind() const noexcept { return kind_; }

  private:
    LowPassKind kind_ = LowPassKind::None;
    double b0_ = 1.0, b1_ = 0.0, b2_ = 0.0, a1_ = 0.0, a2_ = 0.0;
    double s1_ = 0.0, s2_ = 0.0;  // the transposed form's two states
    bool started_ = false;
};

}  // namespace hil
