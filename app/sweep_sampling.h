#pragma once

#include <QJsonValue>
#include <QString>
#include <cstdint>
#include <optional>
#include <random>

#include "sweep_spec.h"

namespace hil::app {

class ConfigErrors;

// {"normal": {"mean", "sd"[, "min", "max"]}} | {"uniform": {"min", "max"}} |
// {"lognormal": {"mu", "sigma"[, "min", "max"]}} (mu, sigma of ln x). Problems go to errors.
// A window that fewer than 1 in 1000 draws reach is refused.
std::optional<Distribution> read_distribution(const QJsonValue& value, const QString& path,
                                              ConfigErrors& errors);
inline constexpr double kMinWindowMass = 1e-3;

// "normal mean 6, sd 0.001, window [8, 9]": the distribution as the spec gives it.
QString distribution_text(const Distribution& distribution);

// The draws of one Monte Carlo sample: a std::mt19937_64 (its sequence is fixed by the C++
// standard) seeded from (spec seed, sample index) only, uniform from its top 53 bits, normal by
// Box-Muller written out here, so every machine draws the same values for the same sample.
class SampleDraws {
  public:
    SampleDraws(std::uint64_t seed, std::uint64_t sample);
    // The next value of this distribution: a finite draw in [min, max]; NaN if 10000 draws all
    // fell outside (read_distribution refuses windows where that is likely).
    double next(const Distribution& distribution);
    // The sample's DAQ noise seed, in the range daq.seed takes: [0, 2^31 - 1].
    std::uint64_t noise_seed() const { return noise_seed_; }

  private:
    double uniform01();
    double normal();

    std::mt19937_64 engine_;
    std::uint64_t noise_seed_;
};

}  // namespace hil::app
