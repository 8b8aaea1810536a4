#pragma once

#include <array>
#include <memory>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "core/adaptation.h"
#include "core/controller.h"
#include "core/derivative_options.h"
#include "core/range.h"

namespace hil {

struct ReplayTrack;

// One gain of a controller: how it is named, shown, bounded and where it lives.
struct GainInfo {
    std::string_view key;     // config key under controller.gains (ASCII)
    std::string_view symbol;  // as the window shows it
    std::string_view unit;
    Range range;
    std::size_t member;  // its slot in the controller's GainValues
    double default_value;
};

// A signal the controller computes besides u (e.g. backstepping's e_1..e_5), carried in
// Sample::internal in this order and written to the CSV and the plots.
struct SignalInfo {
    std::string_view column;        // CSV column, e.g. "e1_rad"
    std::string_view symbol;        // e.g. "e_1"
    std::string_view display_unit;  // in the plots, e.g. "deg"
    double display_scale;           // plotted value = SI value × display_scale
    bool plotted;                   // false: shown elsewhere already (e_1 is the error plot)
    bool adapted =
        false;  // an adaptive estimate: its final, range and time at a bound are summed up
};

// A named set of gains one click away in the window (the paper's tables).
struct GainPreset {
    std::string_view name;
    std::string_view tip;
    GainValues values;
};

// What a controller is built from (make).
struct ControllerSetup {
    GainValues gains{};
    PlantParameters model;  // the controller's own model of the plant
    double period_s = 1e-3;
    std::unique_ptr<Waveform> stimulus;                         // uses_stimulus only
    DerivativeOptions derivatives;                              // uses_derivatives only
    std::shared_ptr<const ReplayTrack> replay;                  // uses_replay only
    AdaptationBounds adaptation = default_adaptation_bounds();  // uses_adaptation only
};

// One row of the controller table: everything the config, the window, the CSV, the summary
// and the bench need to know about a controller. Adding one: a file under core/controllers/
// with its class and this row, listed in controller_table.cpp (CONTRIBUTING.md, "a controller").
// full_state: θ, θ̇, p_L (or p1 and p2), x_v, ẋ_v (backstepping's five steps).
enum class ControllerReads { nothing, theta, full_state };

struct ControllerInfo {
    ControllerKind kind;
    std::string_view json_name;  // controller.type
    std::string_view label;      // the window's controller list
    std::span<const GainInfo> gains;
    std::span<const SignalInfo> internal_signals;
    std::unique_ptr<Controller> (*make)(ControllerSetup setup);
    std::span<const GainPreset> presets = {};
    bool uses_model = true;      // reads controller.model_overrides
    bool uses_stimulus = false;  // reads controller.stimulus (the open loop's u)
    // reads controller.derivatives and controller.command_filter
    bool uses_derivatives = false;
    bool uses_replay = false;      // reads controller.replay (a recording's u)
    bool uses_adaptation = false;  // reads controller.adaptation (its estimates' bounds)
    // The measurement it reads: an FMU plant that does not give a channel it needs is refused
    // before the run (docs/fmi.md).
    ControllerReads reads = ControllerReads::full_state;
};

// Two rows' lists as one (a controller that extends another's gains or signals keeps them the
// same rows, not a copy).
template <class T, std::size_t N, std::size_t M>
constexpr std::array<T, N + M> joined(const std::array<T, N>& a, const std::array<T, M>& b) {
    std::array<T, N + M> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = a[i];
    for (std::size_t i = 0; i < M; ++i) out[N + i] = b[i];
    return out;
}

// The table: the built-in controllers, then any registered.
std::span<const ControllerInfo> controller_table();
const ControllerInfo* find_controller(ControllerKind kind);
// The row of `kind`; throws std::invalid_argument for a kind nobody registered.
const ControllerInfo& controller_info(ControllerKind kind);
// Adds a row (e.g. a test's throwaway controller) before any config or window uses it; the
// spans must outlive the table. Throws std::invalid_argument if the kind or name is taken,
// or it has more gains or signals than GainValues and Sample::internal hold.
void register_controller(const ControllerInfo& info);

// The gains of a row as its table gives them.
GainValues default_gains(const ControllerInfo& info);
const GainInfo* find_gain(const ControllerInfo& info, std::string_view key);

// Every controller's gains, so switching the kind (in the window) keeps each one's values;
// a run uses those of its kind.
class ControllerGains {
  public:
    GainValues get(ControllerKind kind) const;  // the defaults until set
    GainValues& edit(ControllerKind kind);      // starts from the defaults
    void set(ControllerKind kind, const GainValues& gains) { edit(kind) = gains; }

  private:
    std::vector<std::pair<ControllerKind, GainValues>> sets_;
};

}  // namespace hil
