#include "daq/comedi_wiring.h"

#include <comedilib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "daq/validation.h"

namespace hil::daq {

namespace {

using detail::format_value;

constexpr unsigned kArefFlags[] = {SDF_GROUND, SDF_COMMON, SDF_DIFF, SDF_OTHER};

const char* direction_name(WireDirection d) { return name_of(d).data(); }
const char* aref_name(WireAref a) { return name_of(a).data(); }

std::string volts_text(double lo, double hi) {
    return "[" + format_value(lo) + ", " + format_value(hi) + "] V";
}

// The board's volts at the two ends of a wire's scale (its calibration undone).
std::pair<double, double> board_volts_of_scale(const WireSpec& w, const SignalScale& scale) {
    const double a = (scale.volts[0] - w.offset_v) / w.gain;
    const double b = (scale.volts[1] - w.offset_v) / w.gain;
    return {std::min(a, b), std::max(a, b)};
}

bool covers(const ComediRangeInfo& r, std::pair<double, double> v) {
    const double slack = 1e-9 * (r.max - r.min);
    return r.min <= v.first + slack && v.second <= r.max + slack;
}

// Whether the role reads (in) or writes (out) this signal; loopback does both.
bool role_allows(WireRole role, const WireSignal& signal, WireDirection d) {
    if (role == WireRole::loopback) return true;
    const bool sensor_in = role == WireRole::controller;
    return signal.is_command() ? (d == WireDirection::in) != sensor_in
                               : (d == WireDirection::in) == sensor_in;
}

const char* role_name(WireRole role) {
    switch (role) {
        case WireRole::controller:
            return "the controller side (sensors in, u out)";
        case WireRole::plant:
            return "the plant side (sensors out, u in)";
        case WireRole::loopback:
            return "one process (every signal out and back in)";
    }
    return "?";
}

struct Resolver {
    const ComediBoardInfo& board;
    const WiringParams& wiring;
    std::vector<std::string> problems;

    int first_of_type(int type) const {
        for (const ComediSubdeviceInfo& s : board.subdevices)
            if (s.type == type && s.channels > 0) return s.index;
        return -1;
    }

    std::optional<ResolvedWire> resolve(const WireSpec& w, const std::string& where) {
        const int wanted = w.direction == WireDirection::in ? COMEDI_SUBD_AI : COMEDI_SUBD_AO;
        const char* wanted_name =
            w.direction == WireDirection::in ? "an analog input (ai)" : "an analog output (ao)";
        auto problem = [&](const std::string& text) {
            problems.push_back(where + ": " + text);
            return std::nullopt;
        };
        if (!(std::isfinite(w.gain) && w.gain != 0.0))
            return problem("calibration gain = " + format_value(w.gain) +
                           "; allowed: finite and not 0");
        if (!std::isfinite(w.offset_v))
            return problem("calibration offset_V = " + format_value(w.offset_v) +
                           "; allowed: finite");
        ResolvedWire r;
        r.spec = w;
        r.scale = w.scale.value_or(default_wire_scale(w.signal, wiring));
        const SignalScale& sc = r.scale;
        if (!(std::isfinite(sc.volts[0]) && std::isfinite(sc.volts[1]) &&
              std::isfinite(sc.value[0]) && std::isfinite(sc.value[1])) ||
            sc.volts[0] == sc.volts[1] || sc.value[0] == sc.value[1])
            return problem("scale volts " + volts_text(sc.volts[0], sc.volts[1]) + ", value [" +
                           format_value(sc.value[0]) + ", " + format_value(sc.value[1]) +
                           "]: needs two different finite volts and two different values");
        r.subdevice = w.subdevice >= 0 ? w.subdevice : first_of_type(wanted);
        if (r.subdevice < 0)
            return problem(std::string("the board has no ") + wanted_name + " subdevice");
        if (r.subdevice >= static_cast<int>(board.subdevices.size()))
            return problem("subdevice " + std::to_string(r.subdevice) + " does not exist; the " +
                           "board has " + std::to_string(board.subdevices.size()) + " (0.." +
                           std::to_string(board.subdevices.size() - 1) + ")");
        const ComediSubdeviceInfo& sub = board.subdevices[static_cast<std::size_t>(r.subdevice)];
        if (sub.type != wanted)
            return problem("subdevice " + std::to_string(r.subdevice) + " is " + sub.type_name +
                           "; an '" + direction_name(w.direction) + "' wire needs " + wanted_name);
        if (w.channel < 0 || w.channel >= sub.channels)
            return problem("channel " + std::to_string(w.channel) + " does not exist on " +
                           "subdevice " + std::to_string(r.subdevice) + " (" + sub.type_name +
                           ": channels 0.." + std::to_string(sub.channels - 1) + ")");
        const unsigned aref_bit = kArefFlags[static_cast<int>(w.aref)];
        const unsigned any_aref = SDF_GROUND | SDF_COMMON | SDF_DIFF | SDF_OTHER;
        if ((sub.flags & any_aref) != 0 && (sub.flags & aref_bit) == 0)
            return problem(std::string("aref '") + aref_name(w.aref) +
                           "' is not offered by subdevice " + std::to_string(r.subdevice));
        const auto needed = board_volts_of_scale(w, sc);
        if (!pick_range(r, sub, needed, where)) return std::nullopt;
        r.maxdata = sub.maxdata;
        if (w.direction == WireDirection::out) {
            r.safe_v = w.safe_v.value_or(sc.to_volts(0.0));
            const double board_v = (r.safe_v - w.offset_v) / w.gain;
            if (!(std::isfinite(r.safe_v) && board_v >= r.range_min_v && board_v <= r.range_max_v))
                return problem("safe_V = " + format_value(r.safe_v) + " is outside its range " +
                               volts_text(r.range_min_v, r.range_max_v));
        }
        return r;
    }

    bool pick_range(ResolvedWire& r, const ComediSubdeviceInfo& sub,
                    std::pair<double, double> needed, const std::string& where) {
        const WireSpec& w = r.spec;
        const std::string need = "the scale needs " + volts_text(needed.first, needed.second);
        auto take = [&](int index) {
            const ComediRangeInfo& range = sub.ranges[static_cast<std::size_t>(index)];
            if (!covers(range, needed)) {
                problems.push_back(where + ": range " + std::to_string(index) + " " +
                                   volts_text(range.min, range.max) + " cannot carry it: " + need);
                return false;
            }
            r.range = index;
            r.range_min_v = range.min;
            r.range_max_v = range.max;
            return true;
        };
        const int n = static_cast<int>(sub.ranges.size());
        std::string offered;
        for (int i = 0; i < n; ++i)
            offered += (i ? ", " : "") + std::to_string(i) + " " +
                       volts_text(sub.ranges[static_cast<std::size_t>(i)].min,
                                  sub.ranges[static_cast<std::size_t>(i)].max);
        if (w.range >= 0) {
            if (w.range < n) return take(w.range);
            problems.push_back(where + ": range " + std::to_string(w.range) +
                               " does not exist; the subdevice offers " + offered);
            return false;
        }
        if (std::isfinite(w.range_min_v) || std::isfinite(w.range_max_v)) {
            for (int i = 0; i < n; ++i) {
                const ComediRangeInfo& range = sub.ranges[static_cast<std::size_t>(i)];
                if (std::fabs(range.min - w.range_min_v) <= 1e-9 &&
                    std::fabs(range.max - w.range_max_v) <= 1e-9)
                    return take(i);
            }
            problems.push_back(where + ": no range " + volts_text(w.range_min_v, w.range_max_v) +
                               " on subdevice " + std::to_string(r.subdevice) + "; it offers " +
                               offered);
            return false;
        }
        int best = -1;
        for (int i = 0; i < n; ++i) {
            const ComediRangeInfo& range = sub.ranges[static_cast<std::size_t>(i)];
            const double span = range.max - range.min;
            if (covers(range, needed) &&
                (best < 0 || span < sub.ranges[static_cast<std::size_t>(best)].max -
                                        sub.ranges[static_cast<std::size_t>(best)].min))
                best = i;
        }
        if (best >= 0) return take(best);
        problems.push_back(where + ": no range of subdevice " + std::to_string(r.subdevice) +
                           " can carry it: " + need + "; it offers " + offered);
        return false;
    }
};

}  // namespace

std::string WireSignal::name() const {
    return sensor ? std::string(to_string(*sensor)) : std::string("u");
}

std::string WireSignal::unit() const {
    return sensor ? std::string(si_unit(*sensor)) : std::string("A");
}

std::optional<WireSignal> WireSignal::from_name(std::string_view name) {
    if (name == "u") return WireSignal{};
    if (const auto sensor = sensor_from_name(name)) return WireSignal{*sensor};
    return std::nullopt;
}

SignalScale default_wire_scale(const WireSignal& signal, const WiringParams& wiring) noexcept {
    return signal.sensor ? sensor_scale(*signal.sensor, wiring) : command_scale(wiring);
}

std::string ResolvedWire::describe() const {
    char buffer[320];
    std::snprintf(buffer, sizeof buffer,
                  "%-9s %-3s subdevice %d channel %d, range %d [%g, %g] V, maxdata %u, aref %s, "
                  "[%g, %g] V <-> [%g, %g] %s",
                  spec.signal.name().c_str(), direction_name(spec.direction), subdevice,
                  spec.channel, range, range_min_v, range_max_v, maxdata, aref_name(spec.aref),
                  scale.volts[0], scale.volts[1], scale.value[0], scale.value[1],
                  spec.signal.unit().c_str());
    return buffer;
}

std::vector<ResolvedWire> resolve_wiring(const ComediBoardInfo& board, const ComediSpec& spec,
                                         const WiringParams& wiring, WireRole role,
                                         std::uint8_t needed_sensors) {
    Resolver resolver{board, wiring, {}};
    std::vector<ResolvedWire> wires;
    for (std::size_t i = 0; i < spec.wires.size(); ++i) {
        const WireSpec& w = spec.wires[i];
        const std::string where = "daq.comedi.channels[" + std::to_string(i) + "] (" +
                                  w.signal.name() + " " + direction_name(w.direction) + ")";
        if (!role_allows(role, w.signal, w.direction)) {
            resolver.problems.push_back(where + ": " + role_name(role) + " has no '" +
                                        direction_name(w.direction) + "' wire for " +
                                        w.signal.name());
            continue;
        }
        bool repeated = false;
        for (std::size_t j = 0; j < i && !repeated; ++j) {
            const WireSpec& other = spec.wires[j];
            repeated = other.signal == w.signal && other.direction == w.direction;
            if (repeated)
                resolver.problems.push_back(
                    where + ": " + other.signal.name() + " " + direction_name(other.direction) +
                    " is wired already (channels[" + std::to_string(j) + "])");
        }
        if (repeated) continue;
        auto r = resolver.resolve(w, where);
        if (!r) continue;
        for (const ResolvedWire& other : wires) {
            if (other.subdevice == r->subdevice && other.spec.channel == r->spec.channel) {
                resolver.problems.push_back(where + ": subdevice " + std::to_string(r->subdevice) +
                                            " channel " + std::to_string(r->spec.channel) +
                                            " is used twice (also by " + other.spec.signal.name() +
                                            " " + direction_name(other.spec.direction) + ")");
            }
        }
        wires.push_back(std::move(*r));
    }
    // Every signal the loop needs, in each direction the role uses.
    auto wired = [&](const WireSignal& signal, WireDirection d) {
        return std::any_of(spec.wires.begin(), spec.wires.end(), [&](const WireSpec& w) {
            return w.signal == signal && w.direction == d;
        });
    };
    std::vector<WireSignal> needed{WireSignal{}};
    for (int s = 0; s < kSensorCount; ++s)
        if (needed_sensors & (1u << s)) needed.push_back(WireSignal{static_cast<Sensor>(s)});
    for (const WireSignal& signal : needed) {
        for (WireDirection d : {WireDirection::in, WireDirection::out}) {
            if (!role_allows(role, signal, d) || wired(signal, d)) continue;
            resolver.problems.push_back("daq.comedi.channels: " + signal.name() +
                                        " is not wired '" + direction_name(d) + "'; " +
                                        (signal.is_command()
                                             ? std::string("the valve command")
                                             : "the controller (or its observer) reads it") +
                                        " and " + role_name(role) + " needs it");
        }
    }
    if (!resolver.problems.empty()) {
        std::string text = board.device + " (" + board.board + "): ";
        for (std::size_t i = 0; i < resolver.problems.size(); ++i)
            text += (i ? "\n" : "") + resolver.problems[i];
        throw ComediError(text, true);
    }
    return wires;
}

}  // namespace hil::daq
