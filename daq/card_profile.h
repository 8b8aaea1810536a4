#pragma once

#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hil::daq {

// A bank of identical analog channels on one card (all inputs, or all outputs).
struct AnalogBank {
    static constexpr std::size_t kUnlimited = std::numeric_limits<std::size_t>::max();
    std::size_t count = 0;  // kUnlimited for simulated cards
    double v_min = -10.0;   // V
    double v_max = 10.0;    // V
    int bits = 16;          // 0 = ideal
};

// What the paper's section 2.4.2 says about each Advantech card, plus two simulated cards.
//   usb-5817: 4 single-ended AI, ±10 V, 16 bit (the paper's "high precision (16 bits)")
//   usb-5820: 2 AO, ±10 V, 16 bit
//   usb-4704: 2 AO 12 bit, 4 AI 11 bit, as the paper states. The paper gives no voltage range
//             for this card; ±10 V is assumed for both banks so the same wiring fits. Check
//             the datasheet before trusting it (the paper itself mentions amplifiers for level
//             mismatches).
//   ideal:    unlimited AI/AO, ±10 V, no quantization (clipping at ±10 V remains)
//   sim:      unlimited AI/AO, ±10 V, 16 bit: the paper's resolution with as many channels as
//             the wiring needs (one USB-5817 has only 4 AI; see channel_map.h)
struct CardProfile {
    std::string name;
    std::string description;
    AnalogBank ai;
    AnalogBank ao;
};

// All known profiles, in the order above.
const std::vector<CardProfile>& known_profiles();

// "usb-5817, usb-5820, usb-4704, ideal, sim"
std::string known_profile_names();

// Case-insensitive lookup. Throws std::invalid_argument naming the unknown profile and listing
// the known names.
const CardProfile& find_profile(std::string_view name);

// A set of cards used together, written "usb-5817+usb-5820+usb-4704" (order matters: AI
// channels, then the first AO, are assigned in card order). Throws like find_profile, or for an
// empty spec.
std::vector<CardProfile> parse_card_set(std::string_view spec);

// Total channels of a bank over several cards (saturating at AnalogBank::kUnlimited).
std::size_t total_ai(std::span<const CardProfile> cards) noexcept;
std::size_t total_ao(std::span<const CardProfile> cards) noexcept;

}  // namespace hil::daq
