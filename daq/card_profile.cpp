#include "daq/card_profile.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace hil::daq {

namespace {

constexpr std::size_t kUnlimited = AnalogBank::kUnlimited;

bool equal_ignoring_case(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) ==
                      std::tolower(static_cast<unsigned char>(y));
           });
}

std::size_t saturating_add(std::size_t a, std::size_t b) noexcept {
    return a > kUnlimited - b ? kUnlimited : a + b;
}

}  // namespace

const std::vector<CardProfile>& known_profiles() {
    static const std::vector<CardProfile> profiles = {
        {"usb-5817",
         "Advantech USB-5817: 4 AI, +-10 V, 16 bit",
         {4, -10.0, 10.0, 16},
         {0, -10.0, 10.0, 16}},
        {"usb-5820",
         "Advantech USB-5820: 2 AO, +-10 V, 16 bit",
         {0, -10.0, 10.0, 16},
         {2, -10.0, 10.0, 16}},
        {"usb-4704",
         "Advantech USB-4704: 4 AI 11 bit, 2 AO 12 bit (range assumed +-10 V)",
         {4, -10.0, 10.0, 11},
         {2, -10.0, 10.0, 12}},
        {"ideal",
         "ideal wires: unlimited channels, +-10 V, no quantization",
         {kUnlimited, -10.0, 10.0, 0},
         {kUnlimited, -10.0, 10.0, 0}},
        {"sim",
         "simulated card: unlimited channels, +-10 V, 16 bit",
         {kUnlimited, -10.0, 10.0, 16},
         {kUnlimited, -10.0, 10.0, 16}},
    };
    return profiles;
}

std::string known_profile_names() {
    std::string names;
    for (const CardProfile& profile : known_profiles()) {
        if (!names.empty()) names += ", ";
        names += profile.name;
    }
    return names;
}

const CardProfile& find_profile(std::string_view name) {
    for (const CardProfile& profile : known_profiles()) {
        if (equal_ignoring_case(profile.name, name)) return profile;
    }
    throw std::invalid_argument("unknown DAQ card profile '" + std::string(name) +
                                "'; known profiles: " + known_profile_names());
}

std::vector<CardProfile> parse_card_set(std::string_view spec) {
    if (spec.empty()) {
        throw std::invalid_argument("empty DAQ card set; give one or more of " +
                                    known_profile_names() + " joined by '+'");
    }
    std::vector<CardProfile> cards;
    std::size_t start = 0;
    while (true) {
        const std::size_t plus = spec.find('+', start);
        const std::string_view part = spec.substr(start, plus - start);
        cards.push_back(find_profile(part));
        if (plus == std::string_view::npos) break;
        start = plus + 1;
    }
    return cards;
}

std::size_t total_ai(std::span<const CardProfile> cards) noexcept {
    std::size_t total = 0;
    for (const CardProfile& card : cards) total = saturating_add(total, card.ai.count);
    return total;
}

std::size_t total_ao(std::span<const CardProfile> cards) noexcept {
    std::size_t total = 0;
    for (const CardProfile& card : cards) total = saturating_add(total, card.ao.count);
    return total;
}

}  // namespace hil::daq
