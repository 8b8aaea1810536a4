#pragma once

#include <array>
#include <cstddef>
#include <span>

#include "enum_names.h"
#include "measurement.h"
#include "parameters.h"
#include "reference.h"
#include "sample.h"

namespace hil {

// Which controller a run uses. The values are the rows of the controller table
// (core/controllers/controller_info.h); a row registered later may use any other value.
enum class ControllerKind { Pid, Backstepping, OpenLoop, Replay, AdaptiveBackstepping };

// The controller names, from the controller table.
EnumNames<ControllerKind> enum_names(ControllerKind);

// A controller's gains, in the order of its GainInfo table's `member`s (unused slots 0).
inline constexpr std::size_t kMaxGains = 16;
using GainValues = std::array<double, kMaxGains>;

// What may change in a controller while it runs (through the loop's mailbox): plain data.
struct ControllerSettings {
    GainValues gains{};     // the running controller's own
    PlantParameters model;  // the controller's own model of the plant
};

// A sampled controller: called once per control period with what came through the wires.
// Returns the command u in A before the loop clips it to ±i_max. Must not allocate.
class Controller {
  public:
    virtual ~Controller() = default;
    virtual ControllerKind kind() const = 0;
    virtual double update(const Measurement& y, const ReferenceSample& reference, double t_s) = 0;
    // Forget all memory (integrals, previous samples): the next update is a first sample.
    virtual void reset() = 0;
    // Takes the gains and model that apply, keeping its memory. No allocation.
    virtual void apply(const ControllerSettings& settings) = 0;
    // The internal signals of the last update, in the order of its ControllerInfo's
    // internal_signals (at most kMaxInternalSignals); none by default.
    virtual std::span<const double> internal() const { return {}; }
};

}  // namespace hil
