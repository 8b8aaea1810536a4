#include "daq/gaussian_noise.h"

#include <cmath>

#include "core/units.h"

namespace hil::daq {

double GaussianNoise::standard() noexcept {
    if (has_spare_) {
        has_spare_ = false;
        return spare_;
    }
    constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;
    const double u1 = static_cast<double>((engine_() >> 11) + 1) * kTwoToMinus53;  // (0, 1]
    const double u2 = static_cast<double>(engine_() >> 11) * kTwoToMinus53;        // [0, 1)
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * kPi * u2;
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
}

std::uint64_t derive_seed(std::uint64_t seed) noexcept {
    std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

}  // namespace hil::daq
