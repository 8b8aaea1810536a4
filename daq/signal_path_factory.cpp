#include "daq/signal_path_factory.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "daq/card_profile.h"

namespace hil::daq {

namespace {

std::string lower(std::string_view text) {
    std::string out(text);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

}  // namespace

std::string known_backend_names() { return "ideal, sim"; }

std::unique_ptr<hil::SignalPath> make_signal_path(std::string_view backend,
                                                  std::string_view profile,
                                                  const SimOptions& options) {
    const std::string name = lower(backend);
    if (name == "ideal") return std::make_unique<hil::IdealSignalPath>();
    if (name == "sim") return std::make_unique<SimSignalPath>(parse_card_set(profile), options);
    throw std::invalid_argument("unknown DAQ backend '" + std::string(backend) +
                                "'; known backends: " + known_backend_names());
}

}  // namespace hil::daq
