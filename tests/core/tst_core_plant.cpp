// Plant models: equilibrium, agreement of the two models, end stops (docs/model.md §3).
#include <QtTest>
#include <cmath>
#include <numbers>

#include "core/integrator.h"
#include "core/plant_model.h"
#include "core/rk4_integrator.h"

using namespace hil;

namespace {

// Runs a plant open loop with u(t) for `seconds`, RK4 at 10 sub-steps of a 1 ms period.
template <class Command>
PlantState run_open_loop(const PlantModel& plant, double seconds, Command u, int* hits = nullptr) {
    PlantState x = plant.initial_state();
    auto integrator = make_integrator({}, plant.dimension());
    bool in_contact = false;
    for (int k = 0; k < std::lround(seconds / 1e-3); ++k) {
        const bool touched = integrator->advance(plant, x, u(k * 1e-3), 1e-3);
        if (hits && touched && !in_contact) ++*hits;
        in_contact = plant.at_end_stop(x);
    }
    return x;
}

}  // namespace

class TestPlant : public QObject {
    Q_OBJECT
  private slots:
    void initial_state_holds_gravity() {
        const PlantParameters p;
        const TwoChamberPlant two(p);
        const PlantState x = two.initial_state();
        QVERIFY(std::abs(two.measure(x).p_L_pa - 0.78943e6) < 10.0);
        double dxdt[6];
        two.derivatives(x.data(), 0.0, dxdt);
        for (double d : dxdt) QVERIFY2(std::abs(d) < 1e-9, qPrintable(QString::number(d)));
    }

    void initial_state_is_an_equilibrium_for_one_second_data() {
        QTest::addColumn<int>("kind");
        QTest::newRow("two_chamber") << int(PlantKind::TwoChamber);
        QTest::newRow("reduced") << int(PlantKind::Reduced);
    }
    void initial_state_is_an_equilibrium_for_one_second() {
        QFETCH(int, kind);
        const auto plant = make_plant(static_cast<PlantKind>(kind), PlantParameters{});
        const PlantState start = plant->initial_state();
        const PlantState end = run_open_loop(*plant, 1.0, [](double) { return 0.0; });
        QVERIFY2(std::abs(end[0]) < 1e-12, qPrintable(QString("theta drifted to %1").arg(end[0])));
        QVERIFY(std::abs(end[1]) < 1e-12);
        QVERIFY((end - start).cwiseAbs().maxCoeff() < 1e-6);  // pressures to a micro-pascal
    }

    void reduced_and_two_chamber_agree_for_small_motions() {
        const PlantParameters p;
        const TwoChamberPlant two(p);
        const ReducedPlant reduced(p);
        auto u = [](double t) { return 2e-5 * std::sin(2 * std::numbers::pi * 2.0 * t); };
        double worst = 0.0, peak = 0.0;
        PlantState a = two.initial_state(), b = reduced.initial_state();
        for (int k = 0; k < 1000; ++k) {
            for (int i = 0; i < 10; ++i) {
                rk4_step(two, a, u(k * 1e-3), 1e-4);
                rk4_step(reduced, b, u(k * 1e-3), 1e-4);
            }
            worst = std::max(worst, std::abs(a[0] - b[0]));
            peak = std::max(peak, std::abs(a[0]));
        }
        QVERIFY2(peak > 1e-3,
                 qPrintable(QString("the motion is too small to compare: %1 rad").arg(peak)));
        QVERIFY2(worst < 0.05 * peak,
                 qPrintable(QString("models differ by %1 rad of %2").arg(worst).arg(peak)));
    }

    void end_stop_holds_the_joint_and_counts_one_hit() {
        const TwoChamberPlant plant(PlantParameters{});
        int hits = 0;
        const PlantState x = run_open_loop(
            plant, 1.0, [](double) { return 0.01; }, &hits);
        QCOMPARE(x[0], PlantParameters{}.theta_max);
        QCOMPARE(x[1], 0.0);
        QCOMPARE(hits, 1);
    }

    void valve_follows_second_order_gain() {
        const PlantParameters p;
        const TwoChamberPlant plant(p);
        PlantState x = plant.initial_state();
        // Hold the arm: look only at the valve states, which do not depend on the rest.
        for (int k = 0; k < 1000; ++k) rk4_step(plant, x, 1e-3, 1e-4);  // 0.1 s ≫ 1/ω_v
        QVERIFY(std::abs(x[4] - p.k_v * 1e-3) < 1e-9);
        QVERIFY(std::abs(x[5]) < 1e-6);
    }
};

QTEST_GUILESS_MAIN(TestPlant)
#include "tst_core_plant.moc"
