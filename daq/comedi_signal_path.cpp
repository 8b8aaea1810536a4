#include "daq/comedi_signal_path.h"

#include <limits>

namespace hil::daq {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

std::array<int, kSensorCount> sensor_wires(const ComediIo& io, WireDirection d) noexcept {
    std::array<int, kSensorCount> wires{};
    for (int s = 0; s < kSensorCount; ++s)
        wires[s] = io.find(WireSignal{static_cast<Sensor>(s)}, d);
    return wires;
}

Measurement measurement_from_wires(const ComediIo& io, const std::array<int, kSensorCount>& in,
                                   double alpha) noexcept {
    Measurement seen{kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
    for (int s = 0; s < kSensorCount; ++s)
        if (in[s] >= 0)
            set_sensor_value(seen, static_cast<Sensor>(s), io.get(static_cast<std::size_t>(in[s])));
    const auto index = [](Sensor s) { return static_cast<std::size_t>(s); };
    if (in[index(Sensor::p_L)] < 0 && in[index(Sensor::p1)] >= 0 && in[index(Sensor::p2)] >= 0)
        seen.p_L_pa = seen.p1_pa - alpha * seen.p2_pa;
    return seen;
}

void set_sensor_wires(ComediIo& io, const std::array<int, kSensorCount>& out,
                      const Measurement& m) noexcept {
    for (int s = 0; s < kSensorCount; ++s)
        if (out[s] >= 0)
            io.set(static_cast<std::size_t>(out[s]), sensor_value(m, static_cast<Sensor>(s)));
}

std::vector<std::size_t> wired(std::span<const int> wires) {
    std::vector<std::size_t> out;
    for (int w : wires)
        if (w >= 0) out.push_back(static_cast<std::size_t>(w));
    return out;
}

ComediSignalPath::ComediSignalPath(std::unique_ptr<ComediIo> io, double alpha)
    : io_(std::move(io)),
      alpha_(alpha),
      sensor_out_(sensor_wires(*io_, WireDirection::out)),
      sensor_in_(sensor_wires(*io_, WireDirection::in)),
      u_out_(io_->find(WireSignal{}, WireDirection::out)),
      u_in_(io_->find(WireSignal{}, WireDirection::in)) {
    sense_exchange_ = io_->add_exchange(wired(sensor_out_), wired(sensor_in_));
    actuate_exchange_ = io_->add_exchange(wired(std::array{u_out_}), wired(std::array{u_in_}));
}

Measurement ComediSignalPath::sense(const Measurement& truth) {
    if (io_->failed()) return measurement_from_wires(*io_, kNoSensorWires, alpha_);
    set_sensor_wires(*io_, sensor_out_, truth);
    if (!io_->run(sense_exchange_)) {
        io_->write_safe();
        return measurement_from_wires(*io_, kNoSensorWires, alpha_);
    }
    return measurement_from_wires(*io_, sensor_in_, alpha_);
}

double ComediSignalPath::actuate(double command_a) {
    if (io_->failed() || u_out_ < 0) return 0.0;
    io_->set(static_cast<std::size_t>(u_out_), command_a);
    if (!io_->run(actuate_exchange_)) {
        io_->write_safe();
        return 0.0;
    }
    return u_in_ >= 0 ? io_->get(static_cast<std::size_t>(u_in_)) : command_a;
}

}  // namespace hil::daq
