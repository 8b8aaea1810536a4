#pragma once

#include <QJsonObject>
#include <string>
#include <vector>

namespace hil::ui {

// What differs between two configs, one line per key path: "controller.gains.k_2 200 -> 400"
// (a key only on one side shows "(none)"). For the CSV's "# change:" lines.
std::vector<std::string> config_changes(const QJsonObject& before, const QJsonObject& after);

}  // namespace hil::ui
