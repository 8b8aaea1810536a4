#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/measurement.h"
#include "core/sensor.h"
#include "core/units.h"
#include "daq/card_profile.h"
#include "daq/channel.h"

namespace hil::daq {

// The signals that can be wired to an analog input (core/sensor.h).
using hil::Sensor;
using hil::to_string;

// How the pressures reach the controller.
//  chambers: the two-chamber plant's p1 and p2 are wired, each 0–25 MPa ↔ 0–10 V, and the
//            controller side reconstructs p_L = p1 − α·p2 from the two *sensed* values (so
//            the quantization of both channels shows in p_L, as on the real bench).
//  load:     for the reduced model (p1/p2 are NaN there) p_L itself is wired,
//            ±25 MPa ↔ ±10 V; the sensed p1/p2 are NaN (not wired).
enum class PressureWiring : std::uint8_t { chambers, load };

// Parameters the scales depend on (defaults: docs/model.md §1).
struct WiringParams {
    double k_v_m_per_a = 3.33e-2;  // static spool gain
    double i_max_a = 0.010;        // rated valve current
    double omega_v_rad_s = 628.0;  // valve natural frequency
    double alpha = 0.75;           // A2/A1, for p_L = p1 − α p2
    PressureWiring pressures = PressureWiring::chambers;
    // Sensors the rig does not have (bit 1 << Sensor): left out of the wiring, so they take no
    // AI channel and decode as NaN (a rig sensing only θ, p1, p2, x_v runs an observer).
    std::uint8_t unwired = 0;
};

// The full-scale values chosen for the wiring (all bipolar ones symmetric about 0 V):
//   θ    ±90° (±π/2 rad)        ↔ ±10 V   (end stops at ±60° stay inside: ±6.67 V)
//   θ̇    ±10 rad/s              ↔ ±10 V   (the 10°/1 Hz sine peaks at 1.1 rad/s)
//   p1,p2  0–25 MPa             ↔ 0–10 V  (supply 21 MPa reads 8.4 V; a ±10 V input
//                                          spends half its codes on negative volts)
//   p_L  ±25 MPa                ↔ ±10 V   (reduced model only)
//   x_v  ±k_v·i_max             ↔ ±10 V   (±0.333 mm; the valve's ~5 % overshoot at
//                                          ζ_v = 0.7 clips: watch the counters)
//   ẋ_v  ±k_v·i_max·ω_v         ↔ ±10 V   (±0.209 m/s)
//   u    ±10 V                  ↔ ±i_max  (analog output)
namespace scale {
inline constexpr double kFullScaleV = 10.0;
inline constexpr double kThetaRad = kPi / 2.0;
inline constexpr double kThetaDotRadS = 10.0;
inline constexpr double kChamberPressurePa = 25e6;
inline constexpr double kLoadPressurePa = 25e6;
}  // namespace scale

// Volts ↔ value of a wired signal, as a straight line through two points (SI units).
struct SignalScale {
    std::array<double, 2> volts{-10.0, 10.0};
    std::array<double, 2> value{-1.0, 1.0};
    double to_value(double v) const noexcept {
        return value[0] + (v - volts[0]) * (value[1] - value[0]) / (volts[1] - volts[0]);
    }
    double to_volts(double x) const noexcept {
        return volts[0] + (x - value[0]) * (volts[1] - volts[0]) / (value[1] - value[0]);
    }
};

// The scales above, for a sensor and for the command u (±10 V ↔ ±i_max).
SignalScale sensor_scale(Sensor sensor, const WiringParams& wiring) noexcept;
SignalScale command_scale(const WiringParams& wiring) noexcept;

// Where a signal is wired: card index in the card set and channel number on that card.
struct ChannelSlot {
    std::size_t card = 0;
    std::size_t channel = 0;
};

// The sensor/command wiring over a set of cards. AI channels are handed out in card order, in
// this priority: θ, p1, p2 (or p_L), x_v, θ̇, ẋ_v, so that on a mixed set the first (finer)
// card carries the position and pressures. The command u goes on AO0 of the first card in the
// set that has an AO. The wiring needs 6 AI (chambers) or 5 AI (load) and 1 AO. The paper's
// single USB-5817 has 4 AI, so its one-card setup cannot carry every sensor: it needs a second
// AI card ("usb-5817+usb-5820+usb-4704": 8 AI, θ̇ and ẋ_v then read at 11 bit, u at 16 bit on
// the 5820) or the "sim" profile, which has as many AI channels as needed.
class ChannelMap {
  public:
    static constexpr std::size_t kMaxAi = 6;

    // Throws std::invalid_argument for invalid parameters (naming field, value and range) or
    // when the cards have too few AI/AO channels (saying how many are needed and what to add).
    ChannelMap(std::span<const CardProfile> cards, const WiringParams& wiring);

    static std::size_t ai_channels_needed(PressureWiring pressures) noexcept;
    // The sensors wired for a pressure wiring, in assignment order (before `unwired`).
    static std::span<const Sensor> wired_sensors(PressureWiring pressures) noexcept;

    const WiringParams& wiring() const noexcept { return wiring_; }
    const std::vector<CardProfile>& cards() const noexcept { return cards_; }
    std::size_t ai_count() const noexcept { return ai_.size(); }
    Sensor ai_sensor(std::size_t i) const noexcept { return sensors_[i]; }
    const ChannelSlot& ai_slot(std::size_t i) const noexcept { return ai_slots_[i]; }
    AnalogChannel& ai(std::size_t i) noexcept { return ai_[i]; }
    const AnalogChannel& ai(std::size_t i) const noexcept { return ai_[i]; }
    AnalogChannel& ao() noexcept { return ao_; }
    const AnalogChannel& ao() const noexcept { return ao_; }
    const ChannelSlot& ao_slot() const noexcept { return ao_slot_; }

    // One line per channel: signal, card and channel, range, bits, engineering scale.
    std::string describe() const;

  private:
    // Declaration order matters: ao_ is built from cards_ and wiring_ and fills ao_slot_.
    std::vector<CardProfile> cards_;
    WiringParams wiring_;
    ChannelSlot ao_slot_;
    AnalogChannel ao_;  // the command u
    std::vector<AnalogChannel> ai_;
    std::array<Sensor, kMaxAi> sensors_{};
    std::vector<ChannelSlot> ai_slots_;
};

using hil::sensor_value;
using hil::set_sensor_value;

}  // namespace hil::daq
