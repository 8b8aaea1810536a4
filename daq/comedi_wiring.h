#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/sensor.h"
#include "daq/channel_map.h"
#include "daq/comedi_board.h"
#include "daq/relaxed_counter.h"

namespace hil::daq {

// Which way a wire carries its signal, seen from this process: "in" is read on an analog
// input, "out" written on an analog output.
enum class WireDirection : std::uint8_t { in, out };
enum class WireAref : std::uint8_t { ground, common, diff, other };  // AREF_GROUND ... AREF_OTHER

inline constexpr EnumName<WireDirection> kWireDirectionNames[] = {
    {WireDirection::in, "in", "in"},
    {WireDirection::out, "out", "out"},
};
constexpr EnumNames<WireDirection> enum_names(WireDirection) { return kWireDirectionNames; }

inline constexpr EnumName<WireAref> kWireArefNames[] = {
    {WireAref::ground, "ground", "ground"},
    {WireAref::common, "common", "common"},
    {WireAref::diff, "diff", "diff"},
    {WireAref::other, "other", "other"},
};
constexpr EnumNames<WireAref> enum_names(WireAref) { return kWireArefNames; }

// A signal on the wires: one of the sensors, or the valve command u (no sensor).
struct WireSignal {
    std::optional<Sensor> sensor;  // nullopt: the command u
    bool is_command() const noexcept { return !sensor.has_value(); }
    std::string name() const;  // "theta", ..., "u"
    std::string unit() const;  // its SI unit ("rad", "Pa", "A", ...)
    static std::optional<WireSignal> from_name(std::string_view name);
    friend bool operator==(const WireSignal&, const WireSignal&) = default;
};

// The scale a signal has when the config gives none: the simulated card's (channel_map.h).
SignalScale default_wire_scale(const WireSignal& signal, const WiringParams& wiring) noexcept;

// One wire as the config's daq.comedi.channels[i] gives it.
struct WireSpec {
    WireSignal signal;
    WireDirection direction = WireDirection::in;
    int subdevice = -1;  // -1: the board's first AI (in) or AO (out)
    int channel = 0;
    int range = -1;  // the board's range index; -1: range_min/max_V, or the narrowest that covers
    double range_min_v = std::numeric_limits<double>::quiet_NaN();
    double range_max_v = std::numeric_limits<double>::quiet_NaN();
    WireAref aref = WireAref::ground;
    std::optional<SignalScale> scale;  // nullopt: default_wire_scale
    // Calibration of the channel: true volts = gain · board volts + offset_V (both ways).
    double gain = 1.0;
    double offset_v = 0.0;
    std::optional<double> safe_v;  // outputs: the volts written at every way out (default: value 0)
};

struct ComediSpec {
    std::string device = "/dev/comedi0";
    std::vector<WireSpec> wires;
};

// A wire checked against the board: where it is, its range, maxdata and conversion.
struct ResolvedWire {
    WireSpec spec;
    int subdevice = 0;
    int range = 0;
    double range_min_v = 0.0;
    double range_max_v = 0.0;
    std::uint32_t maxdata = 0;
    SignalScale scale;
    double safe_v = 0.0;
    std::string describe() const;  // "theta in: ai 0 ch 2, range 1 [-5, 5] V, 16 bit"
};

// Who the process is on the wires: the sensors' direction and u's.
enum class WireRole : std::uint8_t {
    controller,  // sensors in, u out (controller-node)
    plant,       // sensors out, u in (plant-node)
    loopback,    // both directions of every signal on one board (one process, AO wired to AI)
};

// Checks the spec against the board and the role, and says every problem at once (throws
// ComediError, bad_input): a subdevice or channel the board lacks, a subdevice of the wrong
// type, a range it lacks or that cannot carry the scale's volts, an aref the subdevice cannot
// do, a channel used twice, a signal wired twice the same way, a direction the role has no use
// for, a needed signal not wired (`needed`: the sensors the controller/observer reads, and u).
// The ranges: the one named, the one with exactly range_min/max_V, or the narrowest covering
// the scale's volts (finest steps).
std::vector<ResolvedWire> resolve_wiring(const ComediBoardInfo& board, const ComediSpec& spec,
                                         const WiringParams& wiring, WireRole role,
                                         std::uint8_t needed_sensors);

}  // namespace hil::daq
