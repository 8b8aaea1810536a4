#include "reference.h"

#include <gsl/gsl_spline.h>

#include <cmath>
#include <numbers>

#include "format.h"

namespace hil {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

class Sine final : public Waveform {
public:
    explicit Sine(const SineWave& s) : s_(s) {}
    WaveSample at(double t) const override {
        const double w = kTwoPi * s_.frequency_hz, phase = w * t + s_.phase_rad;
        return {s_.offset + s_.amplitude * std::sin(phase), s_.amplitude * w * std::cos(phase),
                -s_.amplitude * w * w * std::sin(phase)};
    }

private:
    SineWave s_;
};

class Step final : public Waveform {
public:
    explicit Step(const StepWave& s) : s_(s) {}
    WaveSample at(double t) const override {
        return {t >= s_.step_time_s ? s_.initial + s_.amplitude : s_.initial, 0.0, 0.0};
    }

private:
    StepWave s_;
};

class Square final : public Waveform {
public:
    explicit Square(const SquareWave& s) : s_(s) {}
    WaveSample at(double t) const override {
        const double cycles = t * s_.frequency_hz;
        const bool high = cycles - std::floor(cycles) < 0.5;
        return {s_.offset + (high ? s_.amplitude : -s_.amplitude), 0.0, 0.0};
    }

private:
    SquareWave s_;
};

class Chirp final : public Waveform {
public:
    explicit Chirp(const ChirpWave& s)
        : s_(s), rate_((s.f1_hz - s.f0_hz) / s.sweep_duration_s) {}
    WaveSample at(double t) const override {
        // phase(t) = 2π (f0 t + ½ rate t²) while sweeping, continued at f1 afterwards.
        double phase, omega, omega_dot;
        if (t <= s_.sweep_duration_s) {
            phase = kTwoPi * (s_.f0_hz * t + 0.5 * rate_ * t * t);
            omega = kTwoPi * (s_.f0_hz + rate_ * t);
            omega_dot = kTwoPi * rate_;
        } else {
            const double T = s_.sweep_duration_s;
            phase = kTwoPi * (s_.f0_hz * T + 0.5 * rate_ * T * T + s_.f1_hz * (t - T));
            omega = kTwoPi * s_.f1_hz;
            omega_dot = 0.0;
        }
        const double a = s_.amplitude;
        return {a * std::sin(phase), a * omega * std::cos(phase),
                a * (omega_dot * std::cos(phase) - omega * omega * std::sin(phase))};
    }

private:
    ChirpWave s_;
    double rate_;
};

class Table final : public Waveform {
public:
    explicit Table(const TableWave& s)
        : t_first_(s.t_s.front()),
          t_last_(s.t_s.back()),
          spline_(gsl_spline_alloc(s.t_s.size() > 2 ? gsl_interp_cspline : gsl_interp_linear,
                                   s.t_s.size())),
          accel_(gsl_interp_accel_alloc()) {
        gsl_spline_init(spline_, s.t_s.data(), s.value.data(), s.t_s.size());
    }
    ~Table() override {
        gsl_spline_free(spline_);
        gsl_interp_accel_free(accel_);
    }
    Table(const Table&) = delete;
    Table& operator=(const Table&) = delete;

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

std::unique_ptr<Waveform> make_waveform(const SineWave& shape) {
    return std::make_unique<Sine>(shape);
}
std::unique_ptr<Waveform> make_waveform(const StepWave& shape) {
    return std::make_unique<Step>(shape);
}
std::unique_ptr<Waveform> make_waveform(const SquareWave& shape) {
    return std::make_unique<Square>(shape);
}
std::unique_ptr<Waveform> make_waveform(const ChirpWave& shape) {
    return std::make_unique<Chirp>(shape);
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
            *error = format("times must increase strictly: sample %zu has t = %s after t = %s",
                            i + 1, shortest(shape.t_s[i]).c_str(),
                            shortest(shape.t_s[i - 1]).c_str());
            return nullptr;
        }
    }
    return std::make_unique<Table>(shape);
}

}  // namespace hil
