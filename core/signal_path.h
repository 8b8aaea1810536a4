#pragma once

#include <string>

#include "measurement.h"

namespace hil {

// The wires between plant and controller. The loop passes every measurement and every
// command through one of these, once per control period, so a DAQ backend (daq/) can
// quantize, clip, delay or carry them over a network. The default is an ideal wire.
// Implementations must not allocate, lock or do I/O that blocks in sense()/actuate().
class SignalPath {
  public:
    virtual ~SignalPath() = default;
    // What the controller sees of the true plant outputs this period.
    virtual Measurement sense(const Measurement& truth) = 0;
    // What reaches the valve of the command the controller wrote this period (A).
    virtual double actuate(double command_a) = 0;
    // A path whose I/O can fail (a real board): true once it has; the loop then ends the run
    // (PeriodStatus::DaqFailed) and failure_text() says why (after the loop: may allocate).
    virtual bool failed() const noexcept { return false; }
    virtual std::string failure_text() const { return {}; }
};

class IdealSignalPath final : public SignalPath {
  public:
    Measurement sense(const Measurement& truth) override { return truth; }
    double actuate(double command_a) override { return command_a; }
};

}  // namespace hil
