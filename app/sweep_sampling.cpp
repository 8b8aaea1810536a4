#include "sweep_sampling.h"

#include <QJsonObject>
#include <cmath>
#include <numbers>

#include "daq/gaussian_noise.h"
#include "json_reader.h"

using namespace Qt::StringLiterals;  // u"key"_s: keys without a conversion per read

namespace hil::app {

namespace {

constexpr Range kAny{-1e308, 1e308};

// P(lo <= X <= hi) for X ~ N(mean, sd); sd 0 puts all the mass at the mean.
double normal_mass(double mean, double sd, double lo, double hi) {
    if (sd == 0.0) return lo <= mean && mean <= hi ? 1.0 : 0.0;
    const auto cdf = [&](double x) {
        return 0.5 * std::erfc(-((x - mean) / sd) / std::numbers::sqrt2);
    };
    return cdf(hi) - cdf(lo);
}

// The share of draws that land in the distribution's window [min, max].
double window_mass(const Distribution& d) {
    switch (d.kind) {
        case Distribution::Kind::Uniform:
            return 1.0;
        case Distribution::Kind::Normal:
            return normal_mass(d.a, d.b, d.min, d.max);
        case Distribution::Kind::Lognormal:
            if (d.max <= 0.0) return 0.0;
            return normal_mass(d.a, d.b, d.min > 0.0 ? std::log(d.min) : -INFINITY,
                               std::log(d.max));
    }
    return 0.0;
}

}  // namespace

QString distribution_text(const Distribution& d) {
    switch (d.kind) {
        case Distribution::Kind::Uniform:
            return "uniform min " + number_text(d.min) + ", max " + number_text(d.max);
        case Distribution::Kind::Normal:
            return "normal mean " + number_text(d.a) + ", sd " + number_text(d.b) + ", window [" +
                   number_text(d.min) + ", " + number_text(d.max) + "]";
        case Distribution::Kind::Lognormal:
            return "lognormal mu " + number_text(d.a) + ", sigma " + number_text(d.b) +
                   ", window [" + number_text(d.min) + ", " + number_text(d.max) + "]";
    }
    return {};
}

std::optional<Distribution> read_distribution(const QJsonValue& value, const QString& path,
                                              ConfigErrors& errors) {
    const QJsonObject outer = value.toObject();
    if (!value.isObject() || outer.size() != 1 ||
        !QStringList{"normal", "uniform", "lognormal"}.contains(outer.keys().first())) {
        errors.add(path,
                   "expected one of {\"normal\": {\"mean\", \"sd\"}}, {\"uniform\": "
                   "{\"min\", \"max\"}}, {\"lognormal\": {\"mu\", \"sigma\"}}, got " +
                       describe(value));
        return std::nullopt;
    }
    const QString kind = outer.keys().first();
    const QString inner_path = path + "." + kind;
    if (!outer.value(kind).isObject()) {
        errors.add(inner_path, "expected an object, got " + describe(outer.value(kind)));
        return std::nullopt;
    }
    const QJsonObject inner = outer.value(kind).toObject();
    ObjectReader r(inner, inner_path, errors);
    const int before = errors.lines().size();
    Distribution d;
    QStringList required;
    if (kind == "uniform") {
        d.kind = Distribution::Kind::Uniform;
        d.a = r.number(u"min"_s, 0.0, kAny, {});
        d.b = r.number(u"max"_s, 1.0, kAny, {});
        d.min = d.a;
        d.max = d.b;
        required = {"min", "max"};
    } else {
        const bool normal = kind == "normal";
        d.kind = normal ? Distribution::Kind::Normal : Distribution::Kind::Lognormal;
        d.a = r.number(normal ? "mean" : "mu", 0.0, kAny, {});
        d.b = r.number(normal ? "sd" : "sigma", 1.0, {0.0, 1e308}, {});
        d.min = r.number(u"min"_s, normal ? -1e308 : 0.0, kAny, {});
        d.max = r.number(u"max"_s, 1e308, kAny, {});
        required = {normal ? "mean" : "mu", normal ? "sd" : "sigma"};
    }
    for (const QString& key : required) {
        if (!inner.contains(key)) errors.add(inner_path + "." + key, "missing");
    }
    r.finish("a " + kind + " distribution");
    if (errors.lines().size() == before && !(d.min < d.max)) {
        errors.add(inner_path, "needs min < max, got min " + number_text(d.min) + ", max " +
                                   number_text(d.max));
    }
    // Draws outside the window are drawn again (up to 10000 times): a window the distribution
    // hardly reaches would give no value at all.
    if (errors.lines().size() == before) {
        const double mass = window_mass(d);
        if (!(mass >= kMinWindowMass))
            errors.add(
                inner_path,
                QString("a draw lands in [%1, %2] with probability %3, less than 1 in "
                        "1000 (%4): widen the window or move the distribution into it")
                    .arg(number_text(d.min), number_text(d.max),
                         QString::number(std::max(mass, 0.0), 'g', 3), distribution_text(d)));
    }
    if (errors.lines().size() != before) return std::nullopt;
    return d;
}

SampleDraws::SampleDraws(std::uint64_t seed, std::uint64_t sample)
    : engine_(daq::derive_seed(daq::derive_seed(seed) + sample)),
      noise_seed_(daq::derive_seed(daq::derive_seed(seed ^ 0x6e6f697365ULL) + sample) %
                  2147483648ULL) {}

double SampleDraws::uniform01() {
    return static_cast<double>(engine_() >> 11) * 0x1.0p-53;  // [0, 1)
}

double SampleDraws::normal() {
    const double u1 = 1.0 - uniform01();  // (0, 1]: log is finite
    const double u2 = uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double SampleDraws::next(const Distribution& d) {
    for (int attempt = 0; attempt < 10000; ++attempt) {
        double x = 0.0;
        switch (d.kind) {
            case Distribution::Kind::Uniform:
                x = d.a + (d.b - d.a) * uniform01();
                break;
            case Distribution::Kind::Normal:
                x = d.a + d.b * normal();
                break;
            case Distribution::Kind::Lognormal:
                x = std::exp(d.a + d.b * normal());
                break;
        }
        if (std::isfinite(x) && x >= d.min && x <= d.max) return x;
    }
    return std::nan("");
}

}  // namespace hil::app
