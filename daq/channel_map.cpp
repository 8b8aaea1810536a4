#include "daq/channel_map.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "core/plant_model.h"
#include "daq/validation.h"

namespace hil::daq {

namespace {

const WiringParams& validated(const WiringParams& w) {
    using detail::require;
    constexpr std::string_view what = "DAQ wiring";
    require(std::isfinite(w.k_v_m_per_a) && w.k_v_m_per_a > 0, what, "k_v", w.k_v_m_per_a, "m/A",
            "(0, inf)");
    require(std::isfinite(w.i_max_a) && w.i_max_a > 0, what, "i_max", w.i_max_a, "A", "(0, inf)");
    require(std::isfinite(w.omega_v_rad_s) && w.omega_v_rad_s > 0, what, "omega_v", w.omega_v_rad_s,
            "rad/s", "(0, inf)");
    require(std::isfinite(w.alpha) && w.alpha > 0 && w.alpha <= 1, what, "alpha", w.alpha, "",
            "(0, 1] (A2/A1 of a single-rod cylinder)");
    return w;
}

// The sensors a wiring carries, in assignment order, without the unwired ones.
struct SensorList {
    std::array<Sensor, ChannelMap::kMaxAi> items{};
    std::size_t count = 0;
    std::span<const Sensor> span() const { return {items.data(), count}; }
};

SensorList wanted_sensors(const WiringParams& w) {
    SensorList list;
    for (Sensor s : ChannelMap::wired_sensors(w.pressures)) {
        if (w.unwired & (1u << static_cast<unsigned>(s))) continue;
        list.items[list.count++] = s;
    }
    return list;
}

std::string card_set_name(std::span<const CardProfile> cards) {
    std::string name;
    for (const CardProfile& card : cards) name += (name.empty() ? "" : "+") + card.name;
    return name;
}

ChannelConfig sensor_channel(Sensor sensor, const AnalogBank& bank, const WiringParams& w) {
    const SignalScale sc = sensor_scale(sensor, w);
    return scaled_channel(std::string(to_string(sensor)), std::string(si_unit(sensor)), bank.v_min,
                          bank.v_max, bank.bits, sc.value[0], sc.volts[0], sc.value[1],
                          sc.volts[1]);
}

// Checks that the cards can carry the wiring and says everything that is missing at once.
std::vector<CardProfile> checked_cards(std::span<const CardProfile> cards, const WiringParams& w) {
    const SensorList list = wanted_sensors(w);
    const std::span<const Sensor> wanted = list.span();
    std::string problems;
    if (total_ai(cards) < wanted.size()) {
        std::string list;
        for (Sensor s : wanted) list += (list.empty() ? "" : ", ") + std::string(to_string(s));
        problems += "has " + std::to_string(total_ai(cards)) +
                    " analog inputs but the wiring needs " + std::to_string(wanted.size()) + " (" +
                    list +
                    "); one 4-AI card such as the paper's USB-5817 is not enough, add a "
                    "second, e.g. 'usb-5817+usb-5820+usb-4704'";
    }
    if (total_ao(cards) == 0) {
        problems += std::string(problems.empty() ? "" : "; and it ") +
                    "has no analog output for the valve command u (needs 1 AO), e.g. usb-5820";
    }
    if (!problems.empty()) {
        throw std::invalid_argument("DAQ card set '" + card_set_name(cards) + "' " + problems +
                                    "; or use 'sim'");
    }
    return {cards.begin(), cards.end()};
}

// The command u on the first AO of the first card that has one (checked_cards ensured one).
AnalogChannel command_channel(std::span<const CardProfile> cards, const WiringParams& w,
                              ChannelSlot& slot) {
    std::size_t c = 0;
    while (cards[c].ao.count == 0) ++c;
    slot = {c, 0};
    const AnalogBank& bank = cards[c].ao;
    const SignalScale sc = command_scale(w);
    return AnalogChannel(scaled_channel("u", "A", bank.v_min, bank.v_max, bank.bits, sc.value[0],
                                        sc.volts[0], sc.value[1], sc.volts[1]));
}

}  // namespace

SignalScale sensor_scale(Sensor sensor, const WiringParams& w) noexcept {
    const double fs = scale::kFullScaleV;
    auto symmetric = [&](double value) { return SignalScale{{-fs, fs}, {-value, value}}; };
    switch (sensor) {
        case Sensor::theta:
            return symmetric(scale::kThetaRad);
        case Sensor::theta_dot:
            return symmetric(scale::kThetaDotRadS);
        case Sensor::p_L:
            return symmetric(scale::kLoadPressurePa);
        case Sensor::x_v:
            return symmetric(w.k_v_m_per_a * w.i_max_a);
        case Sensor::x_v_dot:
            return symmetric(w.k_v_m_per_a * w.i_max_a * w.omega_v_rad_s);
        case Sensor::p1:
        case Sensor::p2:
            break;
    }
    return {{0.0, fs}, {0.0, scale::kChamberPressurePa}};
}

SignalScale command_scale(const WiringParams& w) noexcept {
    return {{-scale::kFullScaleV, scale::kFullScaleV}, {-w.i_max_a, w.i_max_a}};
}

std::span<const Sensor> ChannelMap::wired_sensors(PressureWiring pressures) noexcept {
    // The wires are the plant model's sensors, in its order (core/plant_model.h).
    return plant_sensors(pressures == PressureWiring::chambers ? PlantKind::TwoChamber
                                                               : PlantKind::Reduced);
}

std::size_t ChannelMap::ai_channels_needed(PressureWiring pressures) noexcept {
    return wired_sensors(pressures).size();
}

ChannelMap::ChannelMap(std::span<const CardProfile> cards, const WiringParams& wiring)
    : cards_(checked_cards(cards, validated(wiring))),
      wiring_(wiring),
      ao_(command_channel(cards_, wiring_, ao_slot_)) {
    const SensorList list = wanted_sensors(wiring_);
    const std::span<const Sensor> wanted = list.span();
    ai_.reserve(wanted.size());
    ai_slots_.reserve(wanted.size());
    std::size_t card = 0;
    std::size_t channel = 0;
    for (std::size_t i = 0; i < wanted.size(); ++i) {
        while (channel >= cards_[card].ai.count) {  // skip full or AI-less cards
            ++card;
            channel = 0;
        }
        sensors_[i] = wanted[i];
        ai_.emplace_back(sensor_channel(wanted[i], cards_[card].ai, wiring_));
        ai_slots_.push_back({card, channel});
        ++channel;
    }
}

std::string ChannelMap::describe() const {
    std::string text;
    auto line = [&](const AnalogChannel& ch, const char* kind, const ChannelSlot& slot) {
        const ChannelConfig& c = ch.config();
        char buffer[256];
        std::snprintf(buffer, sizeof buffer, "%-9s %s %s%zu  [%g, %g] V  %d bit  [%g, %g] %s\n",
                      c.name.c_str(), cards_[slot.card].name.c_str(), kind, slot.channel, c.v_min,
                      c.v_max, c.bits, c.eng_min, c.eng_max, c.unit.c_str());
        text += buffer;
    };
    for (std::size_t i = 0; i < ai_.size(); ++i) line(ai_[i], "AI", ai_slots_[i]);
    line(ao_, "AO", ao_slot_);
    return text;
}

}  // namespace hil::daq
