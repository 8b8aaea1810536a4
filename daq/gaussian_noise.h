#pragma once

#include <cstdint>
#include <random>

namespace hil::daq {

// Standard normal deviates from a seeded std::mt19937_64 by the Box–Muller transform, written
// out here rather than std::normal_distribution (whose algorithm differs between standard
// libraries), so a seed gives the same sequence with any library. No allocation.
class GaussianNoise {
  public:
    explicit GaussianNoise(std::uint64_t seed) noexcept : engine_(seed) {}

    double standard() noexcept;  // N(0, 1)
    double operator()(double sigma) noexcept { return sigma * standard(); }

  private:
    std::mt19937_64 engine_;
    double spare_ = 0.0;
    bool has_spare_ = false;
};

// A well-mixed seed derived from another (SplitMix64 finalizer), for independent streams.
std::uint64_t derive_seed(std::uint64_t seed) noexcept;

}  // namespace hil::daq
