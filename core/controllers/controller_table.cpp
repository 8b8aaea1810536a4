// The controller table: one row per controller. A new controller adds its row here.
#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/controllers/adaptive_backstepping.h"
#include "core/controllers/backstepping.h"
#include "core/controllers/open_loop.h"
#include "core/controllers/pid.h"
#include "core/controllers/replay.h"

namespace hil {

namespace {

struct Table {
    std::vector<ControllerInfo> rows{pid_controller(), backstepping_controller(),
                                     open_loop_controller(), replay_controller(),
                                     adaptive_backstepping_controller()};
    std::vector<EnumName<ControllerKind>> names;
    Table() { rename(); }
    void rename() {
        names.clear();
        for (const ControllerInfo& row : rows)
            names.push_back({row.kind, row.json_name, row.label});
    }
};

Table& table() {
    static Table t;
    return t;
}

}  // namespace

std::span<const ControllerInfo> controller_table() { return table().rows; }

EnumNames<ControllerKind> enum_names(ControllerKind) { return table().names; }

const ControllerInfo* find_controller(ControllerKind kind) {
    for (const ControllerInfo& row : table().rows) {
        if (row.kind == kind) return &row;
    }
    return nullptr;
}

const ControllerInfo& controller_info(ControllerKind kind) {
    if (const ControllerInfo* row = find_controller(kind)) return *row;
    throw std::invalid_argument("no controller of kind " + std::to_string(static_cast<int>(kind)) +
                                " in the table");
}

void register_controller(const ControllerInfo& info) {
    for (const ControllerInfo& row : table().rows) {
        if (row.kind == info.kind || row.json_name == info.json_name) {
            throw std::invalid_argument("controller '" + std::string(info.json_name) +
                                        "': its kind or name is already in the table");
        }
    }
    std::size_t slots = 0;
    for (const GainInfo& gain : info.gains) slots = std::max(slots, gain.member + 1);
    if (slots > kMaxGains || info.internal_signals.size() > kMaxInternalSignals || !info.make) {
        throw std::invalid_argument("controller '" + std::string(info.json_name) + "': at most " +
                                    std::to_string(kMaxGains) + " gains and " +
                                    std::to_string(kMaxInternalSignals) +
                                    " internal signals, and a make");
    }
    table().rows.push_back(info);
    table().rename();
}

GainValues default_gains(const ControllerInfo& info) {
    GainValues values{};
    for (const GainInfo& gain : info.gains) values[gain.member] = gain.default_value;
    return values;
}

const GainInfo* find_gain(const ControllerInfo& info, std::string_view key) {
    for (const GainInfo& gain : info.gains) {
        if (gain.key == key) return &gain;
    }
    return nullptr;
}

GainValues ControllerGains::get(ControllerKind kind) const {
    for (const auto& [k, values] : sets_) {
        if (k == kind) return values;
    }
    const ControllerInfo* info = find_controller(kind);
    return info ? default_gains(*info) : GainValues{};
}

GainValues& ControllerGains::edit(ControllerKind kind) {
    for (auto& [k, values] : sets_) {
        if (k == kind) return values;
    }
    sets_.emplace_back(kind, get(kind));
    return sets_.back().second;
}

}  // namespace hil
