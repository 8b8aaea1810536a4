// What a fit leaves out of a recording (docs/identify.md): samples at a sensor's rail.
#include <QtTest>
#include <cmath>
#include <random>

#include "core/identification.h"

using namespace hil;

namespace {

// A 16-bit card's reading of y over [lo, hi]: the nearest code, the range's ends where y
// leaves it.
double quantized(double y, double lo, double hi) {
    const double step = (hi - lo) / 65535.0;
    return lo + step * std::round((std::clamp(y, lo, hi) - lo) / step);
}

std::size_t left_out(const std::vector<char>& kept) {
    return static_cast<std::size_t>(std::count(kept.begin(), kept.end(), 0));
}

}  // namespace

class TestCoreIdentification : public QObject {
    Q_OBJECT
  private slots:
    // A noisy signal well inside the card's range, whose lowest code comes up several times:
    // no rail. (Read as one, the p1 of a test recording lost 2385 samples near the tank pressure
    // and its fit missed β_e by 69 standard errors.)
    void a_repeated_extreme_code_is_no_rail() {
        std::mt19937 rng(4);
        std::normal_distribution<double> noise(0.0, 2.5e3);
        std::vector<double> y;
        for (int k = 0; k < 6000; ++k) {
            const double signal = 10e6 + 9e6 * std::sin(2.0 * M_PI * k / 1500.0);
            y.push_back(quantized(signal + noise(rng), -10e6, 190e6));
        }
        // The troughs' lowest code comes up several times (the card reads the same code for
        // neighbouring values): what the rule before took for a rail.
        const double low = *std::min_element(y.begin(), y.end());
        QVERIFY(std::count(y.begin(), y.end(), low) >= 3);
        QCOMPARE(left_out(ident::off_the_rails(y)), std::size_t{0});
    }

    // A spool driven past the sensor's range: the readings pile up at either rail, and those
    // within 1 % of the range of it are left out, no others.
    void a_sensor_past_its_range_is_left_out_at_its_rails() {
        std::mt19937 rng(7);
        std::normal_distribution<double> noise(0.0, 3e-8);
        std::vector<double> y;
        std::size_t near_a_rail = 0;
        for (int k = 0; k < 6000; ++k) {
            const double signal = 4e-4 * std::sin(2.0 * M_PI * k / 600.0);
            y.push_back(quantized(signal + noise(rng), -3e-4, 3e-4));
            if (std::abs(std::abs(y.back()) - 3e-4) <= 0.01 * 6e-4) ++near_a_rail;
        }
        const std::vector<char> kept = ident::off_the_rails(y);
        QVERIFY(near_a_rail > 1000);
        QCOMPARE(left_out(kept), near_a_rail);
        for (std::size_t k = 0; k < y.size(); ++k)
            QCOMPARE(bool(kept[k]), std::abs(std::abs(y[k]) - 3e-4) > 0.01 * 6e-4);
    }

    void an_empty_recording_keeps_nothing_out_and_a_flat_one_all() {
        QCOMPARE(left_out(ident::off_the_rails({})), std::size_t{0});
        // One value throughout: a sensor at its rail all the time, which says nothing.
        const std::vector<double> flat(50, 1.0);
        QCOMPARE(left_out(ident::off_the_rails(flat)), std::size_t{50});
    }
};

QTEST_GUILESS_MAIN(TestCoreIdentification)
#include "tst_core_identification.moc"
