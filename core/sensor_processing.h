#pragma once

#include <array>
#include <memory>

#include "ekf_observer.h"
#include "measurement_filters.h"

namespace hil {

// What happens to the sensed values before the controller sees them (the controller half of
// the loop, so a split HIL's controller node runs it too): the per-channel low-pass filters,
// then, if configured, the observer, whose estimate replaces the measurement (θ̇ and ẋ_v
// included, sensed or not). Default: neither, the measurement passes untouched.
class SensorProcessing {
  public:
    SensorProcessing() = default;
    SensorProcessing(MeasurementFilters filters, std::unique_ptr<EkfObserver> observer)
        : filters_(filters), observer_(std::move(observer)) {}

    // u_prev_a: the (clipped) command held over the last period, for the observer's prediction.
    Measurement process(const Measurement& seen, double u_prev_a) noexcept {
        const Measurement filtered = filters_.apply(seen);
        return observer_ ? observer_->update(filtered, u_prev_a) : filtered;
    }
    void reset() noexcept {
        filters_.reset();
        if (observer_) observer_->reset();
    }
    void set_model(const PlantParameters& model) {
        if (observer_) observer_->set_model(model);
    }
    const EkfObserver* observer() const noexcept { return observer_.get(); }

  private:
    MeasurementFilters filters_;
    std::unique_ptr<EkfObserver> observer_;
};

}  // namespace hil
