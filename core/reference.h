#pragma once

#include <memory>
#include <string>
#include <vector>

namespace hil {

// A waveform's value with its first and second time derivatives.
struct WaveSample {
    double value = 0.0;
    double first_derivative = 0.0;
    double second_derivative = 0.0;
};

// A time function with its first two derivatives. Used for the desired trajectory θ_d (rad)
// and for the open-loop stimulus u (A): the shapes are the same, only the units differ.
class Waveform {
public:
    virtual ~Waveform() = default;
    virtual WaveSample at(double t_s) const = 0;
};

struct SineWave {
    double amplitude = 0.0;
    double frequency_hz = 1.0;
    double phase_rad = 0.0;
    double offset = 0.0;
};

struct StepWave {
    double amplitude = 0.0;
    double step_time_s = 0.0;
    double initial = 0.0;
};

// ±amplitude around offset, +amplitude in the first half of each period.
struct SquareWave {
    double amplitude = 0.0;
    double frequency_hz = 1.0;
    double offset = 0.0;
};

// Linear chirp: frequency sweeps from f0 at t = 0 to f1 at t = sweep_duration_s, then holds f1.
struct ChirpWave {
    double amplitude = 0.0;
    double f0_hz = 0.1;
    double f1_hz = 5.0;
    double sweep_duration_s = 5.0;
};

// Samples (t, value) with t strictly increasing, interpolated by a natural cubic spline
// (derivatives from the spline); before the first and after the last sample it holds.
struct TableWave {
    std::vector<double> t_s;
    std::vector<double> value;
};

std::unique_ptr<Waveform> make_waveform(const SineWave& shape);
std::unique_ptr<Waveform> make_waveform(const StepWave& shape);
std::unique_ptr<Waveform> make_waveform(const SquareWave& shape);
std::unique_ptr<Waveform> make_waveform(const ChirpWave& shape);
// Needs at least two samples with increasing times; otherwise returns null and says why.
std::unique_ptr<Waveform> make_waveform(const TableWave& shape, std::string* error);

}  // namespace hil
