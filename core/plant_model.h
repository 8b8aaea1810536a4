#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <memory>
#include <span>
#include <string_view>

#include "enum_names.h"
#include "measurement.h"
#include "parameters.h"
#include "sensor.h"

namespace hil {

enum class PlantKind { TwoChamber, Reduced };

inline constexpr EnumName<PlantKind> kPlantKindNames[] = {
    {PlantKind::TwoChamber, "two_chamber", "two-chamber (6 states)"},
    {PlantKind::Reduced, "reduced", "reduced (5 states, eq. 38)"},
};
constexpr EnumNames<PlantKind> enum_names(PlantKind) { return kPlantKindNames; }

// The sensor channels a plant model has, in the DAQ's wiring order (docs/model.md §4.1):
// two_chamber θ, p1, p2, x_v, θ̇, ẋ_v; reduced θ, p_L, x_v, θ̇, ẋ_v.
std::span<const Sensor> plant_sensors(PlantKind plant) noexcept;
bool plant_has_sensor(PlantKind plant, Sensor sensor) noexcept;

// A plant state vector. Both models keep θ at index 0 and θ̇ at index 1; the reduced
// model uses five entries and leaves the sixth at zero.
using PlantState = Eigen::Matrix<double, 6, 1>;

// What acts on the plant from outside its parameters (docs/model.md §6.1-§6.2), held over a period.
struct PlantInputs {
    double tau_ext_nm = 0.0;  // external joint torque, positive raises θ
    double supply_pa = std::numeric_limits<double>::quiet_NaN();  // p_s,plant; NaN: the p_s
    double k_q_scale = 1.0;                                       // partial blockage f
    bool spool_stuck = false;                                     // x_v held, ẋ_v = 0
    // Δm, kg added to the arm, spread as the arm's own mass: J + Δm L²/4, τ_g + ½ Δm g L cos θ
    double payload_kg = 0.0;
};

// The joint as a system of first-order ODEs, x' = f(x, u), with the end stops applied
// between steps. Construction computes the derived parameters once.
class PlantModel {
  public:
    explicit PlantModel(const PlantParameters& parameters);
    virtual ~PlantModel() = default;

    virtual PlantKind kind() const = 0;
    virtual int dimension() const = 0;
    virtual std::span<const std::string_view> state_names() const = 0;
    // f(x, u): x and dxdt point to dimension() doubles. Must not allocate.
    virtual void derivatives(const double* x, double u_a, double* dxdt) const = 0;
    // docs/model.md §3.5: at rest with the valve closed, pressures holding gravity.
    virtual PlantState initial_state() const = 0;
    virtual Measurement measure(const PlantState& x) const = 0;

    // Holds θ inside [θ_min, θ_max]; on contact a θ̇ pointing outward becomes 0.
    // Returns true when the state touched an end stop.
    bool enforce_end_stops(PlantState& x) const;
    bool at_end_stop(const PlantState& x) const;

    // New parameters for the running model (validated by the caller); the state stays.
    void set_parameters(const PlantParameters& parameters) {
        parameters_ = parameters;
        derived_ = derive(parameters);
    }
    const PlantParameters& parameters() const { return parameters_; }
    const DerivedParameters& derived() const { return derived_; }
    void set_inputs(const PlantInputs& inputs) { inputs_ = inputs; }
    const PlantInputs& inputs() const { return inputs_; }

  protected:
    // J θ̈ = h F − τ_g − τ_f + τ_ext with F the piston force and h the moment arm.
    double joint_acceleration(double theta, double theta_dot, double h,
                              double piston_force_n) const;
    double supply_pa() const {
        return std::isnan(inputs_.supply_pa) ? parameters_.p_s : inputs_.supply_pa;
    }

    PlantParameters parameters_;
    DerivedParameters derived_;
    PlantInputs inputs_;
};

// Six states [θ, θ̇, p_1, p_2, x_v, ẋ_v], eqs. 2–5: the default HIL plant.
class TwoChamberPlant final : public PlantModel {
  public:
    using PlantModel::PlantModel;
    PlantKind kind() const override { return PlantKind::TwoChamber; }
    int dimension() const override { return 6; }
    std::span<const std::string_view> state_names() const override;
    void derivatives(const double* x, double u_a, double* dxdt) const override;
    PlantState initial_state() const override;
    Measurement measure(const PlantState& x) const override;
};

// Five states [θ, θ̇, p_L, x_v, ẋ_v], eq. 38.
class ReducedPlant final : public PlantModel {
  public:
    using PlantModel::PlantModel;
    PlantKind kind() const override { return PlantKind::Reduced; }
    int dimension() const override { return 5; }
    std::span<const std::string_view> state_names() const override;
    void derivatives(const double* x, double u_a, double* dxdt) const override;
    PlantState initial_state() const override;
    Measurement measure(const PlantState& x) const override;
};

std::unique_ptr<PlantModel> make_plant(PlantKind kind, const PlantParameters& parameters);

// Signed square root s(Δ) = sign(Δ)·√|Δ| of eq. 4.
double signed_root(double delta);

}  // namespace hil
