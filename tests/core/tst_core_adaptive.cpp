// Adaptive backstepping (docs/model.md §4.7) and the payload disturbance (§6.1), run through the
// real Simulation as --batch runs it, without the config layer.
#include <QtTest>
#include <cmath>

#include "core/controllers/adaptive_backstepping.h"
#include "core/kinematics.h"
#include "core/metrics.h"
#include "core/plant_model.h"
#include "core/run_config.h"
#include "core/simulation.h"

using namespace hil;
using E = AdaptiveEstimate;

namespace {

constexpr std::size_t kFirstEstimate = 5;  // internal signals: e_1..e_5, then the estimates

SimConfig adaptive(double duration_s = 5.0) {
    SimConfig c;
    c.controller = ControllerKind::AdaptiveBackstepping;
    c.duration_s = duration_s;
    return c;
}

// A heavy leg (m 16 kg) and a stiff cylinder (F_N 40 N), the controller on Table 3's model.
SimConfig heavy(SimConfig c) {
    c.plant.m = 16.0;
    c.plant.F_N = 40.0;
    c.controller_model_overrides = {{"m", 6.4}, {"F_N", 10.0}};
    return c;
}

struct Run {
    bool finite = true;
    RunMetrics metrics;
    std::vector<Sample> samples;
};

Run run(const SimConfig& config) {
    Simulation simulation(make_setup(config));
    MetricsAccumulator metrics(config.control_period_s, config.t_ss_s);
    Run r;
    Sample sample;
    for (unsigned long long k = 0; k < period_count(config); ++k) {
        if (simulation.run_period(sample) != PeriodStatus::Ok) {
            r.finite = false;
            break;
        }
        metrics.add(sample);
        r.samples.push_back(sample);
    }
    r.metrics = metrics.result();
    return r;
}

double estimate(const Sample& s, std::size_t which) { return s.internal[kFirstEstimate + which]; }

}  // namespace

class TestAdaptive : public QObject {
    Q_OBJECT
  private slots:
    // With every Γ = 0 nothing is learnt and the estimates are the model's: the commands are
    // backstepping's to the bit, so the adaptive terms add exactly nothing.
    void gamma_zero_is_backstepping_to_the_bit() {
        SimConfig a = adaptive(1.0);
        GainValues& g = a.gains.edit(a.controller);
        for (std::size_t i = 0; i < kAdaptiveEstimates; ++i) g[5 + i] = 0.0;
        SimConfig b = a;
        b.controller = ControllerKind::Backstepping;
        const Run ra = run(a), rb = run(b);
        QCOMPARE(ra.samples.size(), rb.samples.size());
        for (std::size_t k = 0; k < ra.samples.size(); ++k)
            QVERIFY2(ra.samples[k].u_a == rb.samples[k].u_a, qPrintable(QString::number(k)));
        QCOMPARE(estimate(ra.samples.back(), E::m), 6.4);
        QCOMPARE(estimate(ra.samples.back(), E::tau_d), 0.0);
    }

    // Γ 100× the defaults (and β_e, Δ learning too): every estimate stays inside its bounds at
    // every period, some reach them (so the projection is what holds them), the run stays finite.
    void projection_holds_with_gamma_100_times_too_large() {
        SimConfig c = heavy(adaptive(5.0));
        GainValues& g = c.gains.edit(c.controller);
        const GainValues defaults = default_gains(adaptive_backstepping_controller());
        for (std::size_t i = 0; i < kAdaptiveEstimates; ++i) g[5 + i] = 100.0 * defaults[5 + i];
        g[5 + E::beta_e] = 100.0;
        g[5 + E::delta] = 100.0;
        c.adaptation.range[E::m] = {2.0, 40.0};
        c.adaptation.range[E::fn_mu_v] = {0.0, 50.0};
        c.adaptation.range[E::fn_mu_c] = {0.0, 100.0};
        c.adaptation.range[E::tau_d] = {-30.0, 30.0};
        c.adaptation.range[E::beta_e] = {1e8, 2e9};
        c.adaptation.range[E::delta] = {-1e9, 1e9};
        const Run r = run(c);
        QVERIFY(r.finite);
        QCOMPARE(r.samples.size(), std::size_t(5000));
        int at_bound = 0;
        for (const Sample& s : r.samples) {
            for (std::size_t i = 0; i < kAdaptiveEstimates; ++i) {
                const double v = estimate(s, i);
                const Range b = c.adaptation.range[i];
                QVERIFY2(
                    std::isfinite(v) && v >= b.min && v <= b.max,
                    qPrintable(QString("estimate %1 = %2 at t = %3").arg(i).arg(v).arg(s.t_s)));
                if (v == b.min || v == b.max) ++at_bound;
            }
            QVERIFY(std::isfinite(s.theta_rad));
        }
        QVERIFY2(at_bound > 0, "no estimate reached a bound: the projection was never tested");
    }

    // The heavy case under the sine: the gravity torque's error (a constant torque for τ̂_d)
    // is learnt within 10 s, the friction coefficients within a minute (5 %), and the tracking
    // beats fixed backstepping's. m̂ does not converge to 16 kg (it settles 11 kg above the
    // plant's m, docs/adaptive-backstepping.md): it is only held in its bounds.
    void heavy_case_learns_friction_and_the_gravity_error() {
        const double gravity_error = -0.5 * (16.0 - 6.4) * 9.81 * 0.466;  // τ_g's, as τ_d
        const Run ten = run(heavy(adaptive(10.0)));
        QVERIFY(ten.finite);
        const double tau_10 = estimate(ten.samples.back(), E::tau_d);
        QVERIFY2(std::abs(tau_10 - gravity_error) < 0.05 * std::abs(gravity_error),
                 qPrintable(QString::number(tau_10)));
        const Run minute = run(heavy(adaptive(60.0)));
        QVERIFY(minute.finite);
        const Sample& last = minute.samples.back();
        QVERIFY2(std::abs(estimate(last, E::fn_mu_v) - 20.0) < 1.0,
                 qPrintable(QString::number(estimate(last, E::fn_mu_v))));
        QVERIFY2(std::abs(estimate(last, E::fn_mu_c) - 40.0) < 2.0,
                 qPrintable(QString::number(estimate(last, E::fn_mu_c))));
        SimConfig fixed = heavy(adaptive(10.0));
        fixed.controller = ControllerKind::Backstepping;
        const Run f = run(fixed);
        QVERIFY2(ten.metrics.ss_max_error_deg < 0.5 * f.metrics.ss_max_error_deg,
                 qPrintable(QString("%1 vs %2")
                                .arg(ten.metrics.ss_max_error_deg)
                                .arg(f.metrics.ss_max_error_deg)));
    }

    // Far from the reference (|e_1| > 0.05°: a start, a saturation just left) nothing is
    // learnt; close to it, with the reference moving, every estimate with Γ > 0 moves.
    void learning_pauses_far_from_the_reference() {
        const PlantParameters p;
        const AdaptiveBacksteppingController::Estimates start =
            AdaptiveBacksteppingController::initial_estimates(p);
        AdaptiveBacksteppingController far(default_gains(adaptive_backstepping_controller()), p,
                                           1e-3, {}, default_adaptation_bounds());
        AdaptiveBacksteppingController near = far;
        Measurement y;
        y.p_L_pa = derive(p).p_L0;
        const ReferenceSample moving{0.0, 0.5, 5.0};
        for (int k = 0; k < 20; ++k) {
            y.theta_rad = 0.3;  // e_1 = 0.3 rad
            far.update(y, moving, k * 1e-3);
            y.theta_rad = 1e-4;  // e_1 = 0.006°
            near.update(y, moving, k * 1e-3);
        }
        QCOMPARE(far.estimates(), start);
        for (std::size_t i : {E::m, E::fn_mu_v, E::fn_mu_c, E::tau_d})
            QVERIFY2(near.estimates()[i] != start[i], qPrintable(QString::number(i)));
    }

    // The payload: J + Δm L²/4 and τ_g + ½ Δm g L cos θ (docs/model.md §6.1).
    void payload_is_mass_on_the_arm() {
        const PlantParameters p;
        const auto plant = make_plant(PlantKind::Reduced, p);
        const double dm = 2.0, theta = 0.2, p_L = 1.5e6;
        PlantState x = plant->initial_state();
        x[0] = theta;
        x[2] = p_L;
        PlantState dx = PlantState::Zero();
        PlantInputs in;
        in.payload_kg = dm;
        plant->set_inputs(in);
        plant->derivatives(x.data(), 0.0, dx.data());
        const DerivedParameters q = derive(p);
        const double h = moment_arm(p, theta);
        const double expected =
            (h * q.A_1 * p_L - gravity_torque(p, theta) - 0.5 * dm * p.g * p.L * std::cos(theta)) /
            (q.J + dm * p.L * p.L / 4.0);
        QVERIFY2(std::abs(dx[1] - expected) < 1e-12 * std::abs(expected),
                 qPrintable(QString("%1 vs %2").arg(dx[1]).arg(expected)));
    }
};

QTEST_APPLESS_MAIN(TestAdaptive)
#include "tst_core_adaptive.moc"
