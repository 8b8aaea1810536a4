#include "sweep_spec.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>
#include <vector>

#include "config_json.h"
#include "input_file.h"
#include "json_reader.h"
#include "json_strict.h"
#include "sweep_sampling.h"

using namespace Qt::StringLiterals;  // u"key"_s: keys without a conversion per read

namespace hil::app {

namespace {

constexpr std::uint64_t kMaxPoints = 10'000'000;

// "paper_backstepping_2", ":/presets/x.json" or a path relative to the spec.
QString resolve_base(const QString& base, const QString& spec_path) {
    if (base.startsWith(':')) return base;
    if (preset_names().contains(base)) return preset_path(base);
    if (QFileInfo(base).isAbsolute()) return base;
    return QFileInfo(spec_path).absoluteDir().filePath(base);
}

// An axis's values. A range's values are only made while the grid stays within the cap
// (`materialise`); either way *count is how many it has.
QList<QJsonValue> read_axis(const QJsonValue& value, const QString& path, ConfigErrors& errors,
                            bool materialise, std::uint64_t* count) {
    *count = 0;
    QList<QJsonValue> values;
    if (value.isArray()) {
        for (const QJsonValue& v : value.toArray()) {
            if (v.isNull() || v.isUndefined()) {
                errors.add(path, "null is not a value a key can take");
                return {};
            }
            values.append(v);
        }
        if (values.isEmpty()) errors.add(path, "an axis needs at least one value, got []");
        *count = static_cast<std::uint64_t>(values.size());
        return values;
    }
    if (!value.isObject()) {
        errors.add(path,
                   "expected an array of values or {\"from\", \"to\", \"steps\", \"scale\"}, "
                   "got " +
                       describe(value));
        return {};
    }
    const QJsonObject object = value.toObject();
    ObjectReader r(object, path, errors);
    const int before = errors.lines().size();
    const double from = r.number(u"from"_s, 0.0, {-1e308, 1e308}, {});
    const double to = r.number(u"to"_s, 0.0, {-1e308, 1e308}, {});
    const int steps = r.integer(u"steps"_s, 0, {1, 100000});
    const bool log = r.choice(u"scale"_s, "linear", {"linear", "log"}) == "log";
    for (const char* key : {"from", "to", "steps"}) {
        if (!object.contains(key)) errors.add(path + "." + key, "missing (a range needs it)");
    }
    r.finish("a grid range");
    if (errors.lines().size() != before) return {};
    if (log && !(from > 0 && to > 0)) {
        errors.add(path + ".scale", "\"log\" needs from > 0 and to > 0, got from " +
                                        number_text(from) + ", to " + number_text(to));
        return {};
    }
    *count = static_cast<std::uint64_t>(steps);
    if (!materialise) return {};
    for (int k = 0; k < steps; ++k) {
        // The ends exactly as written; between them evenly spaced (in log x for "log").
        const double f = steps == 1 ? 0.0 : double(k) / double(steps - 1);
        double v = log ? from * std::pow(to / from, f) : from + f * (to - from);
        if (k == 0) v = from;
        if (k == steps - 1 && steps > 1) v = to;
        values.append(v);
    }
    return values;
}

void read_fixed(ObjectReader& top, SweepSpec& spec) {
    const QJsonObject set = top.object(u"set"_s);
    for (const QString& key : set.keys()) {
        const QJsonValue value = set.value(key);
        if (value.isNull()) {
            top.errors().add("set." + key, "null is not a value a key can take");
            continue;
        }
        spec.fixed.append(key + "=" + set_text(value));
        spec.fixed_sources.append("set." + key);
    }
}

void read_monte_carlo(ObjectReader& top, SweepSpec& spec) {
    if (!top.has(u"monte_carlo"_s)) return;
    const QJsonObject mc = top.object(u"monte_carlo"_s);
    ObjectReader r(mc, "monte_carlo", top.errors());
    spec.samples = static_cast<std::uint64_t>(r.integer(u"samples"_s, 1, {1, double(kMaxPoints)}));
    spec.seed = static_cast<std::uint64_t>(r.integer(u"seed"_s, 1, {0, 2147483647.0}));
    const QJsonObject vary = r.object(u"vary"_s);
    for (const QString& key : vary.keys()) {
        const auto distribution =
            read_distribution(vary.value(key), "monte_carlo.vary." + key, top.errors());
        if (distribution) spec.vary.append({key, *distribution});
    }
    r.finish("monte_carlo");
}

QString spec_hash(const QJsonObject& spec, const QByteArray& base_bytes) {
    QCryptographicHash hash(QCryptographicHash::Sha256);
    hash.addData(QJsonDocument(spec).toJson(QJsonDocument::Compact));  // keys sorted: canonical
    hash.addData(base_bytes);
    return QString::fromLatin1(hash.result().toHex());
}

// The number of points, every product checked: 65536^4 is not 0. Beyond the cap the message
// gives the factors and the product (or "more than 1.8e19" if even that overflows).
void count_points(SweepSpec& spec, const std::vector<std::uint64_t>& axis_sizes,
                  ConfigErrors& errors) {
    QStringList factors;
    std::uint64_t n = 1;
    bool overflow = false;
    auto times = [&](std::uint64_t k) {
        factors.append(QString::number(k));
        if (__builtin_mul_overflow(n, k, &n)) overflow = true;
    };
    for (std::uint64_t size : axis_sizes) times(size);
    const std::uint64_t grid = n;
    if (spec.samples) times(spec.samples);
    if (overflow || n > kMaxPoints) {
        errors.add("grid", QString("%1 = %2 points; a sweep may have at most 10000000 (1e7)")
                               .arg(factors.join(" × "),
                                    overflow ? QString("more than 1.8e19") : QString::number(n)));
        return;
    }
    spec.grid_count = grid;
    spec.point_count = n;
}

}  // namespace

QStringList SweepSpec::varied_keys() const {
    QStringList keys;
    for (const SweepAxis& axis : grid) keys.append(axis.key);
    for (const SweepVary& v : vary) keys.append(v.key);
    if (seeds_noise) keys.append("daq.seed");
    return keys;
}

QString set_text(const QJsonValue& value) {
    switch (value.type()) {
        case QJsonValue::Double:
            return number_text(value.toDouble());
        case QJsonValue::Bool:
            return value.toBool() ? "true" : "false";
        case QJsonValue::String:
            return value.toString();
        case QJsonValue::Array:
            return QString::fromUtf8(QJsonDocument(value.toArray()).toJson(QJsonDocument::Compact));
        case QJsonValue::Object:
            return QString::fromUtf8(
                QJsonDocument(value.toObject()).toJson(QJsonDocument::Compact));
        default:
            return {};
    }
}

std::optional<SweepSpec> read_sweep_spec(const QString& path, QStringList* errors) {
    QString read_error;
    const auto bytes = read_input_file(path, kMaxSpecBytes, &read_error);
    if (!bytes) {
        errors->append("cannot read the sweep spec " + read_error);
        return std::nullopt;
    }
    return parse_sweep_spec(*bytes, path, errors);
}

std::optional<SweepSpec> parse_sweep_spec(const QByteArray& bytes, const QString& path,
                                          QStringList* errors) {
    const auto document = parse_json_object(bytes, path, errors);
    if (!document) return std::nullopt;
    const QJsonObject& json = *document;
    SweepSpec spec;
    spec.path = path;
    ConfigErrors collected(path);
    ObjectReader top(json, {}, collected);
    top.string(u"description"_s, {});  // free text
    const QString base = top.string(u"base"_s, {});
    if (base.isEmpty()) collected.add("base", "missing: a config file or a preset name");
    spec.base_path = resolve_base(base, path);
    read_fixed(top, spec);
    const QJsonObject grid = top.object(u"grid"_s);
    std::vector<std::uint64_t> axis_sizes;
    std::uint64_t product = 1;  // of the axes so far: beyond the cap no range is made
    for (const QString& key : grid.keys()) {
        std::uint64_t count = 0;
        const QList<QJsonValue> values =
            read_axis(grid.value(key), "grid." + key, collected, product <= kMaxPoints, &count);
        if (count == 0) continue;  // an error, said
        axis_sizes.push_back(count);
        if (__builtin_mul_overflow(product, count, &product)) product = kMaxPoints + 1;
        if (!values.isEmpty()) spec.grid.append({key, values});
    }
    read_monte_carlo(top, spec);
    top.finish("a sweep spec");
    for (const SweepVary& v : spec.vary) {
        for (const SweepAxis& axis : spec.grid) {
            if (axis.key == v.key)
                collected.add("monte_carlo.vary." + v.key, "is also a grid axis; vary it once");
        }
    }
    count_points(spec, axis_sizes, collected);
    if (!collected.empty()) {
        *errors = collected.lines();
        return std::nullopt;
    }
    // The base with the fixed lines must be a valid config by itself.
    auto base_config = ConfigTemplate::load(spec.base_path, errors);
    if (!base_config) return std::nullopt;
    spec.base = std::move(*base_config);
    const auto fixed = spec.base.with(spec.fixed, errors, &spec.fixed_sources);
    if (!fixed) return std::nullopt;
    const QStringList varied = spec.varied_keys();
    if (fixed->daq.backend == daq::Backend::Comedi) {
        *errors = QStringList{spec.base_path +
                              ": daq.backend \"comedi\": a sweep runs many points at once and a "
                              "board carries one run (sweep the model; try a point on the board "
                              "with --batch)"};
        return std::nullopt;
    }
    spec.seeds_noise = spec.samples > 0 && fixed->daq.backend != daq::Backend::Ideal &&
                       !varied.contains("daq.seed") && !varied.contains("daq.backend");
    QString read_error;
    const auto base_bytes = read_input_file(spec.base_path, kMaxConfigBytes, &read_error);
    spec.hash = spec_hash(json, base_bytes.value_or(QByteArray()));
    return spec;
}

QList<KeyValue> point_values(const SweepSpec& spec, std::uint64_t index) {
    const std::uint64_t samples = spec.samples ? spec.samples : 1;
    std::uint64_t grid_index = index / samples;
    const std::uint64_t sample = index % samples;
    QList<KeyValue> values;
    // Mixed radix, the last axis fastest.
    QList<QJsonValue> axis_values;
    for (qsizetype a = spec.grid.size() - 1; a >= 0; --a) {
        const auto n = static_cast<std::uint64_t>(spec.grid[a].values.size());
        axis_values.prepend(spec.grid[a].values[static_cast<qsizetype>(grid_index % n)]);
        grid_index /= n;
    }
    for (qsizetype a = 0; a < spec.grid.size(); ++a)
        values.append({spec.grid[a].key, axis_values[a]});
    if (spec.samples) {
        SampleDraws draws(spec.seed, sample);
        for (const SweepVary& v : spec.vary) values.append({v.key, draws.next(v.distribution)});
        if (spec.seeds_noise) values.append({"daq.seed", double(draws.noise_seed())});
    }
    return values;
}

QStringList point_set_lines(const SweepSpec& spec, std::uint64_t index) {
    QStringList lines = spec.fixed;
    for (const KeyValue& kv : point_values(spec, index))
        lines.append(kv.first + "=" + set_text(kv.second));
    return lines;
}

QStringList point_line_sources(const SweepSpec& spec, std::uint64_t index) {
    QStringList sources = spec.fixed_sources;
    const std::uint64_t sample = index % (spec.samples ? spec.samples : 1);
    const QList<KeyValue> values = point_values(spec, index);
    qsizetype k = 0;
    for (const SweepAxis& axis : spec.grid)
        sources.append("grid." + axis.key + " = " + set_text(values[k++].second));
    for (const SweepVary& v : spec.vary)
        sources.append(
            QString("monte_carlo.vary.%1 (%2) drew %3 at sample %4")
                .arg(v.key, distribution_text(v.distribution), set_text(values[k++].second))
                .arg(sample));
    if (spec.seeds_noise)
        sources.append(QString("the DAQ noise seed of sample %1 (daq.seed = %2)")
                           .arg(sample)
                           .arg(set_text(values[k].second)));
    return sources;
}

std::optional<RunConfig> point_config(const SweepSpec& spec, std::uint64_t index,
                                      QStringList* errors) {
    const QStringList lines = point_set_lines(spec, index);
    const ConfigTemplate& base = spec.base.for_this_thread();
    QStringList first_errors;
    auto config = base.with(lines, &first_errors);
    if (config) return config;
    // Read again to name the spec's keys in the messages (only a point that fails pays it).
    const QStringList sources = point_line_sources(spec, index);
    return base.with(lines, errors, &sources);
}

}  // namespace hil::app
