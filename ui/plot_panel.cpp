#include "ui/plot_panel.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPdfWriter>
#include <QPushButton>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>
#include <limits>

#include "ui/live_plot.h"
#include "ui/units.h"

namespace hil::ui {

namespace {

// Which sample field goes to which series, in display units.
struct Channel {
    PlotPanel::PlotIndex plot;
    int series;
    double (*value)(const Sample&);
};

const Channel kChannels[] = {
    {PlotPanel::kTheta, 0, [](const Sample& s) { return s.theta_rad * kDegPerRad; }},
    {PlotPanel::kTheta, 1, [](const Sample& s) { return s.theta_ref_rad * kDegPerRad; }},
    {PlotPanel::kPressure, 0, [](const Sample& s) { return s.p_L_pa * kMpaPerPa; }},
    {PlotPanel::kPressure, 1, [](const Sample& s) { return s.p1_pa * kMpaPerPa; }},
    {PlotPanel::kPressure, 2, [](const Sample& s) { return s.p2_pa * kMpaPerPa; }},
    {PlotPanel::kValve, 0, [](const Sample& s) { return s.x_v_m * kMmPerM; }},
    {PlotPanel::kValve, 1, [](const Sample& s) { return s.u_a * kMaPerA; }},
    {PlotPanel::kError, 0, [](const Sample& s) { return s.error_rad * kDegPerRad; }},
    {PlotPanel::kBackstepping, 0, [](const Sample& s) { return s.backstepping_e[1] * kDegPerRad; }},
    {PlotPanel::kBackstepping, 1, [](const Sample& s) { return s.backstepping_e[2] * kMpaPerPa; }},
    {PlotPanel::kBackstepping, 2, [](const Sample& s) { return s.backstepping_e[3] * kMmPerM; }},
    {PlotPanel::kBackstepping, 3, [](const Sample& s) { return s.backstepping_e[4] * kMmPerM; }},
};

const QColor kBlue(31, 102, 196), kRed(200, 40, 40), kBlack(30, 30, 30), kGreen(30, 140, 70),
    kPurple(130, 60, 170), kOrange(225, 120, 20);

}  // namespace

PlotPanel::PlotPanel(QWidget* parent) : QWidget(parent), area_(new QWidget(this)) {
    using Row = LivePlot::Row;
    using Series = LivePlot::Series;
    plots_ = {
        new LivePlot({Row{"θ [deg]", {}}},
                     {Series{"θ", kBlue}, Series{"θ_d", kRed, 0, false, Qt::DashLine}}, area_),
        new LivePlot({Row{"p [MPa]", {}}},
                     {Series{"p_L", kBlack}, Series{"p1", kGreen}, Series{"p2", kPurple}}, area_),
        new LivePlot({Row{"x_v [mm]", "u [mA]"}},
                     {Series{"x_v", kBlue}, Series{"u", kOrange, 0, true}}, area_),
        new LivePlot({Row{"e_1 [deg]", {}}}, {Series{"e_1", kRed}}, area_),
        new LivePlot({Row{"e_2 [deg/s]", {}}, Row{"e_3 [MPa]", {}}, Row{"e_4 [mm]", {}},
                      Row{"e_5 [mm/s]", {}}},
                     {Series{"e_2", kPurple, 0}, Series{"e_3", kBlack, 1}, Series{"e_4", kBlue, 2},
                      Series{"e_5", kGreen, 3}},
                     area_),
    };
    const char* names[kPlotCount] = {"plot_theta", "plot_pressure", "plot_valve", "plot_error",
                                     "plot_backstepping"};
    auto* plots_layout = new QVBoxLayout(area_);
    plots_layout->setContentsMargins(0, 0, 0, 0);
    plots_layout->setSpacing(2);
    for (int i = 0; i < kPlotCount; ++i) {
        LivePlot* p = plots_[i];
        p->setObjectName(names[i]);
        p->setMinimumHeight(120);
        plots_layout->addWidget(p, i == kBackstepping ? 3 : 2);
        connect(p, &LivePlot::user_interacted, this, [this] { set_following(false); });
        connect(p, &LivePlot::time_range_changed, this,
                [this](const QCPRange& r) { sync_time_range(r.lower, r.upper); });
        connect(p, &LivePlot::cursor_moved, this, &PlotPanel::show_cursor);
    }
    for (LivePlot* p : plots_) p->set_streaming(true);
    connect(plots_[kTheta], &QCustomPlot::afterReplot, this, [this] { ++replots_; });

    window_ = new QDoubleSpinBox(this);
    window_->setRange(0.5, kHistoryS);
    window_->setDecimals(1);
    window_->setSuffix(" s");
    window_->setValue(kDefaultWindowS);
    window_->setToolTip("the rolling window shown while following the run");
    live_ = new QToolButton(this);
    live_->setText("Live");
    live_->setCheckable(true);
    live_->setChecked(true);
    live_->setToolTip(
        "on: follow the newest sample; off: hold still to inspect (drag to pan, wheel to zoom)");
    autoscale_ = new QCheckBox("Autoscale", this);
    autoscale_->setChecked(true);
    auto* fit = new QPushButton("Fit all", this);
    fit->setToolTip("show the whole kept history (the last 60 s) and stop following");
    backstepping_ = new QCheckBox("e_2…e_5", this);
    backstepping_->setToolTip("the backstepping errors (backstepping controller only)");
    readout_ = new QLabel("move the mouse over a plot for values", this);
    readout_->setObjectName("plot_readout");
    readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    readout_->setMinimumWidth(50);
    readout_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);

    auto* bar = new QHBoxLayout;
    bar->addWidget(new QLabel("Window", this));
    bar->addWidget(window_);
    bar->addWidget(live_);
    bar->addWidget(autoscale_);
    bar->addWidget(fit);
    bar->addWidget(backstepping_);
    bar->addStretch();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addLayout(bar);
    layout->addWidget(readout_);
    layout->addWidget(area_, 1);

    connect(window_, &QDoubleSpinBox::valueChanged, this, [this] {
        dirty_ = true;
        refresh();
    });
    connect(live_, &QToolButton::toggled, this, [this](bool live) {
        for (LivePlot* p : plots_) p->set_streaming(live);
        dirty_ = true;
        refresh();
    });
    connect(autoscale_, &QCheckBox::toggled, this, [this] {
        dirty_ = true;
        refresh();
    });
    connect(fit, &QPushButton::clicked, this, [this] {
        set_following(false);
        const double lower = std::max(0.0, last_t_s_ - kHistoryS);
        sync_time_range(lower, std::max(last_t_s_, lower + 1e-3));
        dirty_ = true;
        refresh();
    });
    connect(backstepping_, &QCheckBox::toggled, this, &PlotPanel::set_backstepping_visible);
    set_backstepping_visible(false);
}

void PlotPanel::append(const std::vector<Sample>& batch) {
    if (batch.empty()) return;
    const auto n = static_cast<qsizetype>(batch.size());
    QVector<double> t(n), v(n);
    for (qsizetype i = 0; i < n; ++i) t[i] = batch[static_cast<std::size_t>(i)].t_s;
    for (const Channel& c : kChannels) {
        for (qsizetype i = 0; i < n; ++i) v[i] = c.value(batch[static_cast<std::size_t>(i)]);
        plots_[c.plot]->append(c.series, t, v);
    }
    for (const Sample& s : batch) {
        if (have_samples_ && s.settings_generation != generation_) {
            for (LivePlot* p : plots_) p->add_marker(s.t_s);
        }
        generation_ = s.settings_generation;
        have_samples_ = true;
    }
    last_t_s_ = batch.back().t_s;
    const double keep_from = last_t_s_ - kHistoryS;
    for (LivePlot* p : plots_) {
        p->trim_before(keep_from);
        p->trim_markers_before(keep_from);
    }
    dirty_ = true;
}

void PlotPanel::refresh() {
    if (!dirty_) return;
    dirty_ = false;
    if (following()) {
        const double window = window_s();
        const double upper = std::max(last_t_s_, window);
        sync_time_range(upper - window, upper);
    }
    for (LivePlot* p : plots_) {
        if (!p->isVisible()) continue;
        if (autoscale_->isChecked()) p->autoscale_values();
        p->replot(QCustomPlot::rpQueuedReplot);
    }
}

void PlotPanel::clear() {
    for (LivePlot* p : plots_) p->clear_data();
    last_t_s_ = 0.0;
    have_samples_ = false;
    generation_ = 0;
    set_following(true);
    dirty_ = true;
    refresh();
}

void PlotPanel::set_two_chamber(bool two_chamber) {
    plots_[kPressure]->set_series_visible(1, two_chamber);
    plots_[kPressure]->set_series_visible(2, two_chamber);
    dirty_ = true;
}

void PlotPanel::set_window_s(double seconds) { window_->setValue(seconds); }
double PlotPanel::window_s() const { return window_->value(); }
void PlotPanel::set_following(bool follow) { live_->setChecked(follow); }
bool PlotPanel::following() const { return live_->isChecked(); }

void PlotPanel::set_backstepping_visible(bool visible) {
    if (backstepping_->isChecked() != visible) backstepping_->setChecked(visible);
    plots_[kBackstepping]->setVisible(visible);
    plots_[kError]->set_time_label(!visible);  // "t [s]" under the lowest plot only
    plots_[kBackstepping]->set_time_label(visible);
    dirty_ = true;
    refresh();
}

QVector<double> PlotPanel::change_marks_s() const { return plots_[kTheta]->markers(); }

void PlotPanel::sync_time_range(double lower_s, double upper_s) {
    if (syncing_) return;
    syncing_ = true;
    for (LivePlot* p : plots_) {
        const QCPRange r = p->time_range();
        if (r.lower != lower_s || r.upper != upper_s) {
            p->set_time_range(lower_s, upper_s);
            if (!following()) p->replot(QCustomPlot::rpQueuedReplot);
        }
    }
    syncing_ = false;
}

void PlotPanel::show_cursor(double t_s) {
    QStringList parts;
    for (LivePlot* p : plots_) {
        p->set_cursor(t_s);
        p->replot(QCustomPlot::rpQueuedReplot);
        if (std::isfinite(t_s) && p->isVisible()) parts << p->readout(t_s);
    }
    if (std::isfinite(t_s))
        readout_->setText(QString("t = %1 s   ").arg(t_s, 0, 'f', 3) + parts.join("   "));
}

bool PlotPanel::export_png(const QString& path, QString* error) const {
    if (area_->grab().save(path, "PNG")) return true;
    *error = "cannot write the PNG " + path;
    return false;
}

bool PlotPanel::export_pdf(const QString& path, QString* error) const {
    QPdfWriter writer(path);
    writer.setResolution(72);
    writer.setPageMargins(QMarginsF(0, 0, 0, 0));
    writer.setPageSize(QPageSize(QSizeF(area_->width(), area_->height()), QPageSize::Point));
    writer.setTitle("HIL Bench plots");
    writer.setCreator("hilbench");
    QCPPainter painter(&writer);
    if (!painter.isActive()) {
        *error = "cannot write the PDF " + path;
        return false;
    }
    for (LivePlot* p : plots_) {
        if (!p->isVisible()) continue;
        painter.save();
        painter.translate(p->geometry().topLeft());
        p->toPainter(&painter, p->width(), p->height());  // vector, not a bitmap
        painter.restore();
    }
    painter.end();
    return true;
}

}  // namespace hil::ui
