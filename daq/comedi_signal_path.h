#pragma once

#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/signal_path.h"
#include "daq/comedi_io.h"

namespace hil::daq {

// Which wire carries each sensor in direction `d` (-1: none), and the measurement the 'in'
// wires hold after an exchange: NaN where a sensor has no wire, p_L rebuilt as p1 − α·p2 from the
// read p1, p2 when it has none of its own (as the simulated card does). No allocation.
std::array<int, kSensorCount> sensor_wires(const ComediIo& io, WireDirection d) noexcept;
Measurement measurement_from_wires(const ComediIo& io, const std::array<int, kSensorCount>& in,
                                   double alpha) noexcept;
// The other way: each sensor with an 'out' wire set to its value in `m`, for the next exchange.
void set_sensor_wires(ComediIo& io, const std::array<int, kSensorCount>& out,
                      const Measurement& m) noexcept;
// No wire for any sensor: measurement_from_wires then reads every sensor NaN.
inline constexpr std::array<int, kSensorCount> kNoSensorWires{-1, -1, -1, -1, -1, -1, -1};
// The wire indexes of `wires` that are >= 0, for ComediIo::add_exchange.
std::vector<std::size_t> wired(std::span<const int> wires);

// The "comedi" backend in one process (--batch, the window): the plant's sensors go out on
// analog outputs and come back on analog inputs, the command u out on an AO and back on an AI,
// through wires the user put between them on one board (the wiring check before a rig day).
// sense() is one insnlist (every sensor written, then every sensor read) and actuate() another
// (u written, then read back): the command depends on that period's reads, so one process
// cannot do both in one call. Sensors without an 'in' wire read NaN; p_L is rebuilt as
// p1 − α·p2 from the read p1, p2 when it has no wire of its own (as the simulated card does).
// A failed insnlist: failed() turns true (the loop ends the run as daq_failed), the measurement
// reads NaN and the valve gets 0 A; the outputs are written to their safe volts at once and
// again when the path is destroyed (ComediIo).
class ComediSignalPath final : public hil::SignalPath {
  public:
    ComediSignalPath(std::unique_ptr<ComediIo> io, double alpha);

    Measurement sense(const Measurement& truth) override;
    double actuate(double command_a) override;
    bool failed() const noexcept override { return io_->failed(); }
    std::string failure_text() const override { return io_->failure(); }

    ComediIo& io() noexcept { return *io_; }
    const ComediIo& io() const noexcept { return *io_; }

  private:
    std::unique_ptr<ComediIo> io_;
    double alpha_;
    std::array<int, kSensorCount> sensor_out_{};
    std::array<int, kSensorCount> sensor_in_{};
    int u_out_ = -1;
    int u_in_ = -1;
    std::size_t sense_exchange_ = 0;
    std::size_t actuate_exchange_ = 0;
};

}  // namespace hil::daq
