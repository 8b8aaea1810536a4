#pragma once

#include <QJsonObject>
#include <QString>
#include <optional>

#include "app/run_config.h"
#include "json_reader.h"

namespace hil::app {

// Units of a waveform's values: degrees for the reference (stored in rad), A for a stimulus,
// N·m for a torque, Pa for a pressure.
struct WaveUnits {
    QString suffix;  // key suffix: "_deg", "_A", "_Nm", "_Pa"
    QString unit;
    double scale;  // stored value = JSON value × scale
    Range amplitude;
    // A csv file's values, in the JSON unit; unset: ±amplitude.max (a reference swings both
    // ways). The supply's are absolute pressures.
    std::optional<Range> values = std::nullopt;
};

// Reads the waveform object at `key` of `parent` (config_json.cpp); a csv file resolves
// against `base_dir`.
WaveConfig read_wave(ObjectReader& parent, const QString& key, const WaveConfig& fallback,
                     const WaveUnits& units, const QString& base_dir);
// Its inverse (config_save.cpp): `scale` converts the stored unit to the JSON one.
QJsonObject wave_json(const WaveConfig& config, const QString& suffix, double scale);

// docs/model.md §6's keys (config_rig.cpp): `disturbance`, `faults`, `faults_seed`, `safety`.
void read_rig(ObjectReader& top, RunConfig& config, const QString& base_dir);
void write_rig(const RunConfig& config, QJsonObject& top);

}  // namespace hil::app
