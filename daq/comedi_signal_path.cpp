#include "daq/comedi_signal_path.h"

#include <limits>

namespace hil::daq {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

ComediSignalPath::ComediSignalPath(std::unique_ptr<ComediIo> io, double alpha)
    : io_(std::move(io)), alpha_(alpha) {
    std::vector<std::size_t> sensor_writes, sensor_reads;
    for (int s = 0; s < kSensorCount; ++s) {
        const WireSignal signal{static_cast<Sensor>(s)};
        sensor_out_[s] = io_->find(signal, WireDirection::out);
        sensor_in_[s] = io_->find(signal, WireDirection::in);
        if (sensor_out_[s] >= 0) sensor_writes.push_back(static_cast<std::size_t>(sensor_out_[s]));
        if (sensor_in_[s] >= 0) sensor_reads.push_back(static_cast<std::size_t>(sensor_in_[s]));
    }
    u_out_ = io_->find(WireSignal{}, WireDirection::out);
    u_in_ = io_->find(WireSignal{}, WireDirection::in);
    sense_exchange_ = io_->add_exchange(sensor_writes, sensor_reads);
    std::vector<std::size_t> u_write, u_read;
    if (u_out_ >= 0) u_write.push_back(static_cast<std::size_t>(u_out_));
    if (u_in_ >= 0) u_read.push_back(static_cast<std::size_t>(u_in_));
    actuate_exchange_ = io_->add_exchange(u_write, u_read);
}

Measurement ComediSignalPath::sense(const Measurement& truth) {
    Measurement seen{kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
    if (io_->failed()) return seen;
    for (int s = 0; s < kSensorCount; ++s)
        if (sensor_out_[s] >= 0)
            io_->set(static_cast<std::size_t>(sensor_out_[s]),
                     sensor_value(truth, static_cast<Sensor>(s)));
    if (!io_->run(sense_exchange_)) {
        io_->write_safe();
        return seen;
    }
    for (int s = 0; s < kSensorCount; ++s)
        if (sensor_in_[s] >= 0)
            set_sensor_value(seen, static_cast<Sensor>(s),
                             io_->get(static_cast<std::size_t>(sensor_in_[s])));
    const auto index = [](Sensor s) { return static_cast<std::size_t>(s); };
    if (sensor_in_[index(Sensor::p_L)] < 0 && sensor_in_[index(Sensor::p1)] >= 0 &&
        sensor_in_[index(Sensor::p2)] >= 0)
        seen.p_L_pa = seen.p1_pa - alpha_ * seen.p2_pa;
    return seen;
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
