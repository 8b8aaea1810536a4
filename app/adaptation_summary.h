#pragma once

#include <string>
#include <vector>

#include "app/run_config.h"
#include "core/sample.h"

namespace hil::app {

// The summary's "adaptation" object: for each adapted estimate of the run's controller
// (SignalInfo::adapted, e.g. adaptive backstepping's m_hat_kg), its final value, the least and
// greatest it took, the time it spent at a bound of controller.adaptation, and whether it moved
// at all (false: the run did not excite it, its regressor stayed 0, or its Γ is 0), from every
// recorded sample (off the real-time thread, like the step response).
class AdaptationAccumulator {
  public:
    explicit AdaptationAccumulator(const RunConfig& config);
    bool active() const { return !estimates_.empty(); }
    void add(const Sample& sample);
    // {"m_hat_kg":{"final":..,"min_seen":..,"max_seen":..,"at_bound_s":..,"moved":..},..}
    std::string json() const;

  private:
    struct Estimate {
        std::string column;
        std::size_t slot;
        Range bounds;
        double final = 0.0, min_seen = 0.0, max_seen = 0.0;
        std::uint64_t at_bound = 0;  // samples
        bool seen = false;
    };
    std::vector<Estimate> estimates_;
    double period_s_;
};

}  // namespace hil::app
