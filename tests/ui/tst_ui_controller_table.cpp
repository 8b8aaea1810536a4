// A controller added through the controller table alone (its class and one row registered
// here, no other edit): the config reads, checks and saves its gains, `--set` reaches them,
// the CSV carries its internal signal in its own column, the summary names it, and the
// window's controller panel and plots offer it.
#include <QComboBox>
#include <numbers>

#include "core/controllers/controller_info.h"
#include "ui/controller_panel.h"
#include "ui/enum_combo.h"
#include "ui/exact_spin_box.h"
#include "ui/live_plot.h"
#include "ui/plot_panel.h"
#include "ui_test_support.h"

using hil::ControllerKind;
using hil::ui::MainWindow;
using namespace ui_test;

namespace {

constexpr ControllerKind kThrowaway = static_cast<ControllerKind>(42);
enum : std::size_t { k_a, k_b };

// u = k_a·(θ_d − θ) + k_b; its one internal signal is z = θ_d − θ.
class ThrowawayController final : public hil::Controller {
  public:
    explicit ThrowawayController(const hil::GainValues& gains) : gains_(gains) {}
    ControllerKind kind() const override { return kThrowaway; }
    double update(const hil::Measurement& y, const hil::ReferenceSample& r, double) override {
        z_[0] = r.theta_rad - y.theta_rad;
        return gains_[k_a] * z_[0] + gains_[k_b];
    }
    void reset() override { z_[0] = 0.0; }
    void apply(const hil::ControllerSettings& s) override { gains_ = s.gains; }
    std::span<const double> internal() const override { return z_; }

  private:
    hil::GainValues gains_;
    std::array<double, 1> z_{};
};

constexpr hil::GainInfo kGains[] = {
    {"k_a", "k_a", "A/rad", {0.0, 10.0}, k_a, 0.5},
    {"k_b", "k_b", "A", {-0.01, 0.01}, k_b, 0.0},
};
constexpr hil::SignalInfo kSignals[] = {{"z_rad", "z", "deg", 180.0 / std::numbers::pi, true}};

const hil::ControllerInfo kRow{kThrowaway,
                               "throwaway",
                               "Throwaway (test)",
                               kGains,
                               kSignals,
                               [](hil::ControllerSetup s) -> std::unique_ptr<hil::Controller> {
                                   return std::make_unique<ThrowawayController>(s.gains);
                               }};

}  // namespace

class TestUiControllerTable : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

    QString write(const QString& name, const QByteArray& text) {
        QFile file(dir_.filePath(name));
        if (!file.open(QIODevice::WriteOnly)) qFatal("cannot write %s", qPrintable(name));
        file.write(text);
        return file.fileName();
    }

  private slots:
    void initTestCase() {
        isolate_settings(dir_);
        hil::register_controller(kRow);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, hil::register_controller(kRow));
    }

    void config_reads_checks_and_saves_its_gains() {
        const QString path = write("t.json", R"({"controller": {"type": "throwaway",
            "gains": {"k_a": 2}}, "simulation": {"duration_s": 0.05, "t_ss_s": 0}})");
        QStringList errors;
        const auto config = hil::app::load_config(path, {"controller.gains.k_b=0.001"}, &errors);
        QVERIFY2(config, qPrintable(errors.join('\n')));
        QCOMPARE(config->controller, kThrowaway);
        QCOMPARE(config->gains.get(kThrowaway)[k_a], 2.0);
        QCOMPARE(config->gains.get(kThrowaway)[k_b], 0.001);

        const QString saved = dir_.filePath("saved.json");
        QString error;
        QVERIFY2(hil::app::save_config(*config, saved, &error), qPrintable(error));
        const auto again = hil::app::load_config(saved, {}, &errors);
        QVERIFY2(again, qPrintable(errors.join('\n')));
        QCOMPARE(again->controller, kThrowaway);
        QCOMPARE(again->gains.get(kThrowaway), config->gains.get(kThrowaway));

        // Its range and its keys are the table's.
        QVERIFY(!hil::app::load_config(path, {"controller.gains.k_a=11"}, &errors));
        QVERIFY2(errors.join('\n').contains("controller.gains.k_a") &&
                     errors.join('\n').contains("11") && errors.join('\n').contains("10"),
                 qPrintable(errors.join('\n')));
        QVERIFY(!hil::app::load_config(path, {"controller.gains.k_1=1"}, &errors));
        QVERIFY2(errors.join('\n').contains("k_a, k_b"), qPrintable(errors.join('\n')));
        QVERIFY(!hil::app::load_config(path, {"controller.type=nope"}, &errors));
        QVERIFY2(errors.join('\n').contains("open_loop, replay, adaptive_backstepping, throwaway"),
                 qPrintable(errors.join('\n')));
    }

    void csv_and_summary_carry_it() {
        const QString path = write("t.json", R"({"controller": {"type": "throwaway",
            "gains": {"k_a": 2}}, "simulation": {"duration_s": 0.05, "t_ss_s": 0}})");
        QStringList errors;
        const auto config = hil::app::load_config(path, {}, &errors);
        QVERIFY2(config, qPrintable(errors.join('\n')));
        const QString csv = dir_.filePath("t.csv");
        const hil::app::RunSummary s = hil::app::run_batch(*config, csv.toStdString());
        QCOMPARE(s.outcome, hil::app::RunOutcome::Completed);
        QVERIFY(hil::app::summary_json(*config, s).find("\"controller\":\"throwaway\"") !=
                std::string::npos);

        QFile file(csv);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QString header = QString::fromUtf8(file.readLine()).trimmed();
        QVERIFY2(header.endsWith(",u_A,e1_rad,e2_rad_s,e3_Pa,e4_m,e5_m_s,m_hat_kg,fn_mu_v_hat_Nm,"
                                 "fn_mu_c_hat_Nm_s,tau_d_hat_Nm,beta_e_hat_Pa,delta_hat_Pa_s,z_rad,"
                                 "command_clipped,"
                                 "endstop_hit"),
                 qPrintable(header));
        const int z = csv_column(csv, "z_rad"), e1 = csv_column(csv, "e1_rad");
        const int theta = csv_column(csv, "theta_deg"), ref = csv_column(csv, "theta_ref_deg");
        const QStringList rows = csv_rows(csv);
        QCOMPARE(rows.size(), 50);
        const QStringList last = rows.back().split(',');
        QVERIFY(last[e1].isEmpty());  // backstepping's signals: not this controller's
        const double expected =
            (last[ref].toDouble() - last[theta].toDouble()) * std::numbers::pi / 180.0;
        QVERIFY2(std::abs(last[z].toDouble() - expected) < 1e-12, qPrintable(rows.back()));
        QVERIFY(last[z].toDouble() != 0.0);
    }

    void window_offers_it() {
        MainWindow w(false);
        QComboBox* kind = w.controller()->kind();
        const int index = kind->findText("Throwaway (test)");
        QVERIFY(index >= 0);
        QVERIFY(w.controller()->gain(kThrowaway, "k_a"));
        kind->setCurrentIndex(index);
        w.show();
        QVERIFY(w.controller()->gain(kThrowaway, "k_a")->isVisible());
        QVERIFY(!w.controller()->gain(ControllerKind::Backstepping, "k_1")->isVisible());
        type_into(w.controller()->gain(kThrowaway, "k_a"), "3");
        const hil::RunConfig edited = w.edited_config();
        QCOMPARE(edited.controller, kThrowaway);
        QCOMPARE(edited.gains.get(kThrowaway)[k_a], 3.0);

        // A run of it plots its internal signal z under its own row.
        free_running(w, 0.2);
        QVERIFY(run_to_end(w));
        QCOMPARE(w.run().summary()->outcome, hil::app::RunOutcome::Completed);
        w.plots()->set_internal_visible(true);
        hil::ui::LivePlot* internal = w.plots()->plot(hil::ui::PlotPanel::kInternal);
        QCOMPARE(internal->series_count(), 1);
        QCOMPARE(internal->series(0).name, QString("z"));
        QCOMPARE(internal->series_graph(0)->dataCount(), 200);
    }

    // Backstepping's derivatives option (controller.derivatives) is in the controller panel:
    // shown for the controller that uses it, its filter's ω_n and ζ only with command_filter;
    // what is chosen there is what the run uses and what a saved config says.
    void window_offers_the_command_filter() {
        MainWindow w(false);
        w.show();
        hil::ui::ControllerPanel* panel = w.controller();
        QComboBox* derivatives = panel->derivatives();
        hil::ui::set_enum_value(panel->kind(), ControllerKind::Pid);
        QVERIFY(!derivatives->isVisible());
        hil::ui::set_enum_value(panel->kind(), ControllerKind::Backstepping);
        QVERIFY(derivatives->isVisible());
        QVERIFY(!panel->command_filter_omega()->isVisible());
        QCOMPARE(w.edited_config().derivatives.kind, hil::DerivativeKind::BackwardDifference);
        QVERIFY(hil::ui::set_enum_value(derivatives, hil::DerivativeKind::CommandFilter));
        QVERIFY(panel->command_filter_omega()->isVisible());
        QVERIFY(panel->command_filter_zeta()->isVisible());
        QVERIFY(panel->command_filter_compensation()->isVisible());
        // Above π/T (3141.59 rad/s at 1 ms) the widget takes it but the run is refused, naming
        // the key, as --batch would.
        type_into(panel->command_filter_omega(), "5000");
        QStringList problems;
        QVERIFY(!w.checked_config(&problems));
        QVERIFY2(problems.join('\n').contains("controller.command_filter.omega_rad_s"),
                 qPrintable(problems.join('\n')));
        type_into(panel->command_filter_omega(), "2800");
        type_into(panel->command_filter_zeta(), "0.8");
        QTest::keyClick(panel->command_filter_compensation(), Qt::Key_Space);  // on
        QVERIFY(panel->command_filter_compensation()->isChecked());
        QVERIFY(w.edited_config().derivatives.command_filter.compensation);
        QTest::keyClick(panel->command_filter_compensation(), Qt::Key_Space);  // and off again
        const hil::RunConfig edited = w.edited_config();
        QCOMPARE(edited.derivatives.kind, hil::DerivativeKind::CommandFilter);
        QCOMPARE(edited.derivatives.command_filter.omega_rad_s, 2800.0);
        QCOMPARE(edited.derivatives.command_filter.zeta, 0.8);
        QCOMPARE(edited.derivatives.command_filter.compensation, false);
        QVERIFY2(w.checked_config(&problems), qPrintable(problems.join('\n')));
        type_into(panel->command_filter_omega(), "0.5");  // below 1 rad/s: refused, kept
        QCOMPARE(w.edited_config().derivatives.command_filter.omega_rad_s, 2800.0);

        const QString saved = dir_.filePath("cf.json");
        QString error;
        QVERIFY2(hil::app::save_config(edited, saved, &error), qPrintable(error));
        QStringList errors;
        const auto again = hil::app::load_config(saved, {}, &errors);
        QVERIFY2(again, qPrintable(errors.join('\n')));
        QCOMPARE(again->derivatives.kind, hil::DerivativeKind::CommandFilter);
        QCOMPARE(again->derivatives.command_filter.omega_rad_s, 2800.0);
        QCOMPARE(again->derivatives.command_filter.zeta, 0.8);
        QCOMPARE(again->derivatives.command_filter.compensation, false);

        // The run is the command-filtered design's: it tracks the sine (Table 6 on ideal wires).
        panel->set_running(true);
        QVERIFY(!derivatives->isEnabled());  // the controller is built with it: not live
        QVERIFY(!panel->command_filter_omega()->isEnabled());
        panel->set_running(false);
        free_running(w, 1.0);
        QVERIFY(run_to_end(w));
        QCOMPARE(w.run().summary()->outcome, hil::app::RunOutcome::Completed);
        QVERIFY2(w.run().summary()->metrics().max_error_deg < 1.0,
                 qPrintable(QString::number(w.run().summary()->metrics().max_error_deg)));

        w.load(hil::RunConfig{}, "defaults");  // the defaults: backward differences, hidden rows
        QCOMPARE(hil::ui::enum_value<hil::DerivativeKind>(derivatives),
                 hil::DerivativeKind::BackwardDifference);
        QVERIFY(!panel->command_filter_omega()->isVisible());
        w.load(*again, saved);  // and a loaded config shows in the panel
        QCOMPARE(hil::ui::enum_value<hil::DerivativeKind>(derivatives),
                 hil::DerivativeKind::CommandFilter);
        QCOMPARE(panel->command_filter_zeta()->si(), 0.8);
        QCOMPARE(panel->command_filter_omega()->si(), 2800.0);
    }
};

QTEST_MAIN(TestUiControllerTable)
#include "tst_ui_controller_table.moc"
