#include "reference.h"

#include <gsl/gsl_spline.h>

#include <cmath>

#include "format.h"
#include "units.h"

namespace hil {

namespace {

constexpr double kTwoPi = 2.0 * kPi;

WaveSample chirp(const WaveShape& s, double t) {
    // phase(t) = 2π (f0 t + ½ rate t²) while sweeping, continued at f1 afterwards.
    const double rate = (s.f1_hz - s.f0_hz) / s.sweep_duration_s;
    double phase, omega, omega_dot;
    if (t <= s.sweep_duration_s) {
        phase = kTwoPi * (s.f0_hz * t + 0.5 * rate * t * t);
        omega = kTwoPi * (s.f0_hz + rate * t);
        omega_dot = kTwoPi * rate;
    } else {
        const double T = s.sweep_duration_s;
        phase = kTwoPi * (s.f0_hz * T + 0.5 * rate * T * T + s.f1_hz * (t - T));
        omega = kTwoPi * s.f1_hz;
        omega_dot = 0.0;
    }
    const double a = s.amplitude;
    return {a * std::sin(phase), a * omega * std::cos(phase),
            a * (omega_dot * std::cos(phase) - omega * omega * std::sin(phase))};
}

class ShapeWave final : public Waveform {
  public:
    explicit ShapeWave(const WaveShape& shape) : shape_(shape) {}
    WaveSample at(double t) const override { return evaluate(shape_, t); }

  private:
    WaveShape shape_;
};

class TableWaveform final : public Waveform {
  public:
    explicit TableWaveform(const TableWave& s)
        : t_first_(s.t_s.front()),
          t_last_(s.t_s.back()),
          spline_(gsl_spline_alloc(s.t_s.size() > 2 ? gsl_interp_cspline : gsl_interp_linear,
                                   s.t_s.size())),
          accel_(gsl_interp_accel_alloc()) {
        gsl_spline_init(spline_, s.t_s.data(), s.value.data(), s.t_s.size());
    }
    ~TableWaveform() override {
        gsl_spline_free(spline_);
        gsl_interp_accel_free(accel_);
    }
    TableWaveform(const TableWaveform&) = delete;
    TableWaveform& operator=(const TableWaveform&) = delete;

    WaveSample at(double t) const override {
        if (t <= t_first_) return {gsl_spline_eval(spline_, t_first_, accel_), 0.0, 0.0};
        if (t >= t_last_) return {gsl_spline_eval(spline_, t_last_, accel_), 0.0, 0.0};
        return {gsl_spline_eval(spline_, t, accel_), gsl_spline_eval_deriv(spline_, t, accel_),
                gsl_spline_eval_deriv2(spline_, t, accel_)};
    }

  private:
    double t_first_, t_last_;
    gsl_spline* spline_;
    gsl_interp_accel* accel_;  // a look-up cache; mutated by const evaluation
};

}  // namespace

WaveSample evaluate(const WaveShape& s, double t) {
    switch (s.kind) {
        case WaveKind::Sine: {
            const double w = kTwoPi * s.frequency_hz, phase = w * t + s.phase_rad;
            return {s.offset + s.amplitude * std::sin(phase), s.amplitude * w * std::cos(phase),
                    -s.amplitude * w * w * std::sin(phase)};
        }
        case WaveKind::Step:
            return {t >= s.step_time_s ? s.initial + s.amplitude : s.initial, 0.0, 0.0};
        case WaveKind::Square: {
            const double cycles = t * s.frequency_hz;
            const bool high = cycles - std::floor(cycles) < 0.5;
            return {s.offset + (high ? s.amplitude : -s.amplitude), 0.0, 0.0};
        }
        case WaveKind::Chirp:
            return chirp(s, t);
        case WaveKind::Table:
            break;
    }
    return {};
}

std::unique_ptr<Waveform> make_waveform(const WaveShape& shape) {
    return std::make_unique<ShapeWave>(shape);
}

std::unique_ptr<Waveform> make_waveform(const TableWave& shape, std::string* error) {
    if (shape.t_s.size() != shape.value.size() || shape.t_s.size() < 2) {
        *error = format("a trajectory needs at least 2 samples of (t, value); it has %zu",
                        shape.t_s.size());
        return nullptr;
    }
    for (size_t i = 0; i < shape.t_s.size(); ++i) {
        if (!std::isfinite(shape.t_s[i]) || !std::isfinite(shape.value[i])) {
            *error = format("sample %zu is not finite (t = %s, value = %s)", i + 1,
                            shortest(shape.t_s[i]).c_str(), shortest(shape.value[i]).c_str());
            return nullptr;
        }
        if (i > 0 && !(shape.t_s[i] > shape.t_s[i - 1])) {
            *error =
                format("times must increase strictly: sample %zu has t = %s after t = %s", i + 1,
                       shortest(shape.t_s[i]).c_str(), shortest(shape.t_s[i - 1]).c_str());
            return nullptr;
        }
    }
    return std::make_unique<TableWaveform>(shape);
}

}  // namespace hil
