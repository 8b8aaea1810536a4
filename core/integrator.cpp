#include "integrator.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "rk4_integrator.h"

namespace hil {

namespace {

struct RhsContext {
    const PlantModel* plant;
    double u_a;
};

int gsl_rhs(double /*t*/, const double y[], double dydt[], void* params) {
    const auto* context = static_cast<const RhsContext*>(params);
    context->plant->derivatives(y, context->u_a, dydt);
    return GSL_SUCCESS;
}

// GSL's fixed rk4 stepper, stepped by hand so the end stops apply between sub-steps.
class GslFixedIntegrator final : public Integrator {
  public:
    GslFixedIntegrator(int substeps, int dimension)
        : substeps_(substeps),
          dimension_(dimension),
          step_(gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk4, dimension)) {}
    ~GslFixedIntegrator() override { gsl_odeiv2_step_free(step_); }
    GslFixedIntegrator(const GslFixedIntegrator&) = delete;
    GslFixedIntegrator& operator=(const GslFixedIntegrator&) = delete;

    bool advance(const PlantModel& plant, PlantState& x, double u_a, double period_s) override {
        RhsContext context{&plant, u_a};
        gsl_odeiv2_system system{gsl_rhs, nullptr, static_cast<size_t>(dimension_), &context};
        const double dt = period_s / substeps_;
        double error[6];
        bool touched = false;
        for (int i = 0; i < substeps_; ++i) {
            if (gsl_odeiv2_step_apply(step_, 0.0, dt, x.data(), error, nullptr, nullptr, &system) !=
                GSL_SUCCESS) {
                failed_ = true;
                return touched;
            }
            touched |= plant.enforce_end_stops(x);
        }
        return touched;
    }
    bool failed() const override { return failed_; }

  private:
    int substeps_;
    int dimension_;
    gsl_odeiv2_step* step_;
    bool failed_ = false;
};

// GSL adaptive driver over each period; the end stops apply at period boundaries.
class GslAdaptiveIntegrator final : public Integrator {
  public:
    GslAdaptiveIntegrator(const gsl_odeiv2_step_type* type, double tolerance, int dimension)
        : system_{gsl_rhs, nullptr, static_cast<size_t>(dimension), &context_},
          driver_(gsl_odeiv2_driver_alloc_y_new(&system_, type, 1e-6, tolerance, tolerance)) {}
    ~GslAdaptiveIntegrator() override { gsl_odeiv2_driver_free(driver_); }
    GslAdaptiveIntegrator(const GslAdaptiveIntegrator&) = delete;
    GslAdaptiveIntegrator& operator=(const GslAdaptiveIntegrator&) = delete;

    bool advance(const PlantModel& plant, PlantState& x, double u_a, double period_s) override {
        context_ = {&plant, u_a};
        // u jumps at each period: restart the step-size control from a fresh state.
        gsl_odeiv2_driver_reset(driver_);
        double t = 0.0;
        if (gsl_odeiv2_driver_apply(driver_, &t, period_s, x.data()) != GSL_SUCCESS) {
            failed_ = true;
            return false;
        }
        return plant.enforce_end_stops(x);
    }
    bool failed() const override { return failed_; }

  private:
    RhsContext context_{nullptr, 0.0};
    gsl_odeiv2_system system_;
    gsl_odeiv2_driver* driver_;
    bool failed_ = false;
};

}  // namespace

std::unique_ptr<Integrator> make_integrator(const IntegratorSettings& settings, int dimension) {
    // GSL's default handler aborts the process; we report failures through failed().
    gsl_set_error_handler_off();
    switch (settings.kind) {
        case IntegratorKind::GslRk4:
            return std::make_unique<GslFixedIntegrator>(settings.substeps, dimension);
        case IntegratorKind::GslRk8pd:
            return std::make_unique<GslAdaptiveIntegrator>(gsl_odeiv2_step_rk8pd,
                                                           settings.tolerance, dimension);
        case IntegratorKind::GslRkf45:
            return std::make_unique<GslAdaptiveIntegrator>(gsl_odeiv2_step_rkf45,
                                                           settings.tolerance, dimension);
        case IntegratorKind::Rk4:
            break;
    }
    return std::make_unique<Rk4Integrator>(settings.substeps);
}

}  // namespace hil
