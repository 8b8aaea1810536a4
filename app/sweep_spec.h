#pragma once

#include <QJsonValue>
#include <QList>
#include <QPair>
#include <QString>
#include <QStringList>
#include <cstdint>
#include <optional>

#include "config_json.h"

namespace hil::app {

// One grid axis: a `--set` key path and the values it takes, in order.
struct SweepAxis {
    QString key;
    QList<QJsonValue> values;
};

// A Monte Carlo distribution; draws outside [min, max] are drawn again (truncation).
struct Distribution {
    enum class Kind { Normal, Uniform, Lognormal };
    Kind kind = Kind::Normal;
    double a = 0.0;  // normal: mean; uniform: min; lognormal: mu (of ln x)
    double b = 0.0;  // normal: sd; uniform: max; lognormal: sigma (of ln x)
    double min = -1e308;
    double max = 1e308;
};

struct SweepVary {
    QString key;
    Distribution distribution;
};

using KeyValue = QPair<QString, QJsonValue>;

// A sweep as its SPEC.json describes it (docs/sweeps-tuning.md):
//   {"base": CONFIG_OR_PRESET, "set": {KEY: value}, "grid": {KEY: [values] | {"from", "to",
//    "steps", "scale"}}, "monte_carlo": {"samples": M, "seed": S, "vary": {KEY: DIST}}}
// Grid axes go in key order (JSON objects are unordered), the last one varying fastest; the
// M Monte Carlo samples repeat at every grid point: point i is grid point i / M, sample i % M.
struct SweepSpec {
    QString path;               // the SPEC file
    QString base_path;          // the base config, resolved (a file or ":/presets/NAME.json")
    ConfigTemplate base;        // base_path read and checked once
    QStringList fixed;          // "key=value" lines applied to every point ("set")
    QStringList fixed_sources;  // what each fixed line is called in messages: "set.KEY"
    QList<SweepAxis> grid;
    std::uint64_t samples = 0;  // 0: no Monte Carlo
    std::uint64_t seed = 1;
    QList<SweepVary> vary;
    // With Monte Carlo and a card model, each sample also draws its own DAQ noise seed.
    bool seeds_noise = false;
    QString hash;                   // SHA-256 of the spec and the base config's bytes
    std::uint64_t grid_count = 1;   // grid points, counted with overflow checks, ≤ 1e7
    std::uint64_t point_count = 1;  // grid points × Monte Carlo samples

    std::uint64_t grid_points() const { return grid_count; }
    std::uint64_t points() const { return point_count; }
    // The CSV columns between `index` and `status`: grid keys, vary keys, then daq.seed.
    QStringList varied_keys() const;
};

// Reads and checks a SPEC through the JSON gate (not yet the configs of its points: see
// point_config).
// On failure returns nullopt with one line per problem naming the key and what is allowed.
std::optional<SweepSpec> read_sweep_spec(const QString& path, QStringList* errors);
// The same on a spec's bytes already read; `path` names it and resolves a relative base.
std::optional<SweepSpec> parse_sweep_spec(const QByteArray& bytes, const QString& path,
                                          QStringList* errors);

// The varied keys' values at point i, in varied_keys() order: a pure function of (spec, i).
QList<KeyValue> point_values(const SweepSpec& spec, std::uint64_t index);

// A value as `--set` reads it back to the same JSON value (numbers shortest round-trip).
QString set_text(const QJsonValue& value);

// The `--set` lines of point i: the spec's fixed lines, then its varied values.
QStringList point_set_lines(const SweepSpec& spec, std::uint64_t index);
// What each of those lines is called in messages: where the spec gives it ("grid.K = V",
// "monte_carlo.vary.K (normal mean 6, sd 0.001, window [8, 9]) drew 8.2 at sample 3").
QStringList point_line_sources(const SweepSpec& spec, std::uint64_t index);
// Point i's config, exactly what `--batch BASE --set LINE...` reads, from the base read once.
std::optional<RunConfig> point_config(const SweepSpec& spec, std::uint64_t index,
                                      QStringList* errors);

}  // namespace hil::app
