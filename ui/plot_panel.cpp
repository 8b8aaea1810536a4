#include "ui/plot_panel.h"

#include <QBuffer>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPdfWriter>
#include <QPushButton>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "app/exit_status.h"
#include "app/json_reader.h"
#include "app/output_file.h"
#include "ui/dock_scroll.h"
#include "ui/live_plot.h"
#include "ui/plot_channels.h"
#include "ui/plot_colors.h"
#include "ui/units.h"

namespace hil::ui {

namespace {

using namespace plot_colors;

// One row per plotted internal signal of the controller (a placeholder row if it has none).
LivePlot* internal_plot(const ControllerInfo* info, QWidget* parent) {
    const QColor colors[] = {kPurple, kBlack, kBlue, kGreen, kRed, kOrange};
    QList<LivePlot::Row> rows;
    QList<LivePlot::Series> series;
    for (const SignalInfo& signal : info ? info->internal_signals : std::span<const SignalInfo>{}) {
        if (!signal.plotted) continue;
        const QString symbol = app::qt_text(signal.symbol);
        rows.append(LivePlot::Row{symbol + " [" + app::qt_text(signal.display_unit) + "]", {}});
        series.append(
            LivePlot::Series{symbol, colors[series.size() % 6], static_cast<int>(rows.size() - 1)});
    }
    if (rows.isEmpty()) rows.append(LivePlot::Row{"(no internal signals)", {}});
    return new LivePlot(rows, series, parent);
}

}  // namespace

PlotPanel::PlotPanel(QWidget* parent) : QWidget(parent), area_(new QWidget(this)) {
    make_plots();
    QPushButton* fit = make_controls();
    lay_out(fit);
    connect_controls(fit);
    set_internal_visible(false);
    set_measured_theta(false);
}

// θ, p, x_v with u, e_1 and the controller's internal signals, stacked in the plot area.
void PlotPanel::make_plots() {
    using Row = LivePlot::Row;
    using Series = LivePlot::Series;
    plots_ = {
        new LivePlot({Row{"θ [deg]", {}}},
                     {Series{"θ", kBlue}, Series{"θ_d", kRed, 0, false, Qt::DashLine},
                      Series{"θ measured", kGreen, 0, false, Qt::DotLine},
                      Series{"θ̂ (observer)", kPurple, 0, false, Qt::DashDotLine}},
                     area_),
        new LivePlot({Row{"p [MPa]", {}}},
                     {Series{"p_L", kBlack}, Series{"p1", kGreen}, Series{"p2", kPurple}}, area_),
        new LivePlot({Row{"x_v [mm]", "u [mA]"}},
                     {Series{"x_v", kBlue}, Series{"u", kOrange, 0, true},
                      Series{"x̂_v (observer)", kPurple, 0, false, Qt::DashDotLine}},
                     area_),
        new LivePlot({Row{"e_1 [deg]", {}}}, {Series{"e_1", kRed}}, area_),
        internal_plot(find_controller(controller_), area_),
    };
    const char* names[kPlotCount] = {"plot_theta", "plot_pressure", "plot_valve", "plot_error",
                                     "plot_internal"};
    plots_layout_ = new QVBoxLayout(area_);
    plots_layout_->setContentsMargins(0, 0, 0, 0);
    plots_layout_->setSpacing(2);
    for (int i = 0; i < kPlotCount; ++i) {
        plots_[i]->setObjectName(names[i]);
        plots_layout_->addWidget(plots_[i], i == kInternal ? 3 : 2);
        wire(plots_[i]);
    }
}

// The bar's controls (window, Live, Autoscale, Fit all, internal signals, cursors) and the
// readouts, in their tab order; returns Fit all, which has no member of its own.
QPushButton* PlotPanel::make_controls() {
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
    internal_ = new QCheckBox(this);
    label_internal();
    measure_ = new QCheckBox("Cursors A/B", this);
    measure_->setObjectName("measure_box");
    measure_->setToolTip("two measuring cursors (drag them): Δt and Δy of every shown signal");
    measure_readout_ = new QLabel(this);
    measure_readout_->setObjectName("measure_readout");
    measure_readout_->setWordWrap(true);  // readable whole in a 1366 px wide window
    measure_readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    measure_readout_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    measure_readout_->hide();
    readout_ = new QLabel("move the mouse over a plot for values", this);
    readout_->setObjectName("plot_readout");
    readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    readout_->setMinimumWidth(50);
    readout_->setWordWrap(true);  // every series' value, wrapped, not cut at 1366 px
    readout_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    return fit;
}

// The bar above the readout row (readout, Signals), the cursors' readout and the plots' scroll.
void PlotPanel::lay_out(QPushButton* fit) {
    auto* bar = new QHBoxLayout;
    bar->addWidget(new QLabel("Window", this));
    bar->addWidget(window_);
    bar->addWidget(live_);
    bar->addWidget(autoscale_);
    bar->addWidget(fit);
    bar->addWidget(internal_);
    bar->addWidget(measure_);
    bar->addStretch();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addLayout(bar);
    // Signals beside the readout, not in the bar: the bar is what sets the window's minimum width.
    add_signal_choices();
    auto* readout_row = new QHBoxLayout;
    readout_row->addWidget(readout_, 1);
    readout_row->addWidget(signals_button_);
    layout->addLayout(readout_row);
    layout->addWidget(measure_readout_);
    // The plots scroll when the window is too short for all of them at their minimum heights.
    auto* scroll = new DockScroll(area_, this);
    scroll->setObjectName("plot_scroll");
    layout->addWidget(scroll, 1);
}

void PlotPanel::connect_controls(QPushButton* fit) {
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
        const double lower = std::max(0.0, last_t_s_ - kHistoryS);
        show_time_range(lower, std::max(last_t_s_, lower + 1e-3));
    });
    connect(internal_, &QCheckBox::toggled, this, &PlotPanel::set_internal_visible);
    connect(measure_, &QCheckBox::toggled, this, &PlotPanel::set_measuring);
}

void PlotPanel::append(const std::vector<Sample>& batch) {
    if (batch.empty()) return;
    const auto n = static_cast<qsizetype>(batch.size());
    QVector<double> t(n), v(n);
    for (qsizetype i = 0; i < n; ++i) t[i] = batch[static_cast<std::size_t>(i)].t_s;
    for (std::size_t channel = 0; channel < std::size(kPlotChannels); ++channel) {
        const PlotChannel& c = kPlotChannels[channel];
        for (qsizetype i = 0; i < n; ++i) v[i] = c.value(batch[static_cast<std::size_t>(i)]);
        for (int p = 0; p < kFixedPlots; ++p) {  // its own plot always, others when chosen
            if (p == c.plot || chosen_[p][channel]) plots_[p]->append(series_[p][channel], t, v);
        }
    }
    if (const ControllerInfo* info = find_controller(controller_)) {
        int series = 0;
        for (std::size_t slot = 0; slot < info->internal_signals.size(); ++slot) {
            const SignalInfo& signal = info->internal_signals[slot];
            if (!signal.plotted) continue;
            for (qsizetype i = 0; i < n; ++i)
                v[i] = batch[static_cast<std::size_t>(i)].internal[slot] * signal.display_scale;
            plots_[kInternal]->append(series++, t, v);
        }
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
    set_measuring(false);  // a new run or Reset: the old readout is gone
    for (LivePlot* p : plots_) p->clear_data();
    last_t_s_ = 0.0;
    have_samples_ = false;
    generation_ = 0;
    set_following(true);
    dirty_ = true;
    refresh();
}

void PlotPanel::set_two_chamber(bool two_chamber) {
    two_chamber_ = two_chamber;
    apply_signal_visibility();
}

void PlotPanel::set_window_s(double seconds) { window_->setValue(seconds); }
double PlotPanel::window_s() const { return window_->value(); }
void PlotPanel::show_time_range(double lower_s, double upper_s) {
    set_following(false);
    sync_time_range(lower_s, upper_s);
    dirty_ = true;
    refresh();
}

void PlotPanel::set_following(bool follow) { live_->setChecked(follow); }
bool PlotPanel::following() const { return live_->isChecked(); }

void PlotPanel::set_internal_visible(bool visible) {
    if (internal_->isChecked() != visible) internal_->setChecked(visible);
    plots_[kInternal]->setVisible(visible);
    plots_[kError]->set_time_label(!visible);  // "t [s]" under the lowest plot only
    plots_[kInternal]->set_time_label(visible);
    dirty_ = true;
    refresh();
}

void PlotPanel::set_controller(ControllerKind kind) {
    if (kind == controller_) return;
    controller_ = kind;
    LivePlot* old = plots_[kInternal];
    LivePlot* fresh = internal_plot(find_controller(kind), area_);
    fresh->setObjectName(old->objectName());
    delete plots_layout_->replaceWidget(old, fresh);  // the old widget's layout item is ours
    plots_[kInternal] = fresh;
    delete old;
    wire(fresh);
    fresh->set_streaming(following());
    fresh->set_overlay_dashes(overlay_dashes_);
    const QCPRange r = plots_[kTheta]->time_range();
    fresh->set_time_range(r.lower, r.upper);
    apply_overlay(kInternal);
    if (measuring()) fresh->set_measure(measure_s_[0], measure_s_[1]);
    label_internal();
    set_internal_visible(internal_->isChecked());
}

void PlotPanel::wire(LivePlot* p) {
    p->setMinimumHeight(std::max(kMinPlotHeightPx, p->axisRectCount() * kMinRowHeightPx));
    p->set_streaming(true);
    connect(p, &LivePlot::user_interacted, this, [this] { set_following(false); });
    connect(p, &LivePlot::time_range_changed, this,
            [this](const QCPRange& r) { sync_time_range(r.lower, r.upper); });
    connect(p, &LivePlot::cursor_moved, this, &PlotPanel::show_cursor);
    connect(p, &LivePlot::measure_dragged, this, [this](int which, double t_s) {
        double t[2] = {measure_s_[0], measure_s_[1]};
        t[which] = t_s;
        set_measure(t[0], t[1]);
    });
    if (p == plots_[kTheta]) connect(p, &QCustomPlot::afterReplot, this, [this] { ++replots_; });
}

// "e_2…e_5": the plotted internal signals of the controller, first to last.
void PlotPanel::label_internal() {
    QStringList symbols;
    const ControllerInfo* info = find_controller(controller_);
    for (const SignalInfo& signal : info ? info->internal_signals : std::span<const SignalInfo>{}) {
        if (signal.plotted) symbols << app::qt_text(signal.symbol);
    }
    internal_->setText(symbols.isEmpty()     ? QString("internal signals")
                       : symbols.size() == 1 ? symbols.front()
                                             : symbols.front() + "…" + symbols.back());
    internal_->setToolTip(info ? "the " + app::qt_text(info->label) +
                                     " controller's internal signals"
                               : QString("the controller's internal signals"));
}

QVector<double> PlotPanel::change_marks_s() const { return plots_[kTheta]->markers(); }

void PlotPanel::add_event(double t_s, Event event) {
    // Faults purple when they take effect, grey when they clear; a safety rule red.
    const QColor color = event == Event::FaultOn    ? kPurple
                         : event == Event::FaultOff ? QColor(140, 140, 140)
                                                    : kRed;
    for (LivePlot* p : plots_) p->add_event_marker(t_s, color);
    dirty_ = true;
}

QVector<double> PlotPanel::event_marks_s() const { return plots_[kTheta]->event_markers(); }

void PlotPanel::set_estimates(bool available) {
    estimates_ = available;
    apply_signal_visibility();
}

void PlotPanel::set_measured_theta(bool shown) {
    measured_theta_ = shown;
    apply_signal_visibility();
}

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

bool PlotPanel::export_png(const QString& path, QString* error, QSize size) const {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QImage image;
    if (size.isEmpty()) {
        image = area_->grab().toImage();
    } else {
        image = QImage(size, QImage::Format_ARGB32);
        image.fill(Qt::white);
        QCPPainter painter(&image);
        paint_plots(painter, double(size.width()) / area_->width(),
                    double(size.height()) / area_->height());
    }
    image.setDotsPerMeterX(3780);  // 96 dpi
    image.setDotsPerMeterY(3780);
    if (image.isNull() || !image.save(&buffer, "PNG")) {
        *error = "cannot draw the PNG for " + path;
        return false;
    }
    return app::write_whole_file(path, bytes, error) == app::kExitOk;  // the checked writer
}

bool PlotPanel::export_pdf(const QString& path, QString* error) const {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (!draw_pdf(buffer)) {
        *error = "cannot draw the PDF for " + path;
        return false;
    }
    return app::write_whole_file(path, bytes, error) == app::kExitOk;
}

bool PlotPanel::draw_pdf(QIODevice& device) const {
    QPdfWriter writer(&device);
    writer.setResolution(72);
    writer.setPageMargins(QMarginsF(0, 0, 0, 0));
    writer.setPageSize(QPageSize(QSizeF(area_->width(), area_->height()), QPageSize::Point));
    writer.setTitle("HIL Bench plots");
    writer.setCreator("hilbench");
    QCPPainter painter(&writer);
    if (!painter.isActive()) return false;
    paint_plots(painter, 1.0, 1.0);  // vector, not a bitmap
    painter.end();
    return true;
}

// Each shown plot drawn again (laid out anew, not a bitmap) in its share of the area scaled by
// sx × sy: the PDF at the screen's size, a PNG at the size asked for.
void PlotPanel::paint_plots(QCPPainter& painter, double sx, double sy) const {
    for (LivePlot* p : plots_) {
        if (!p->isVisible()) continue;
        const QRect r = p->geometry();
        painter.save();
        painter.translate(std::round(r.x() * sx), std::round(r.y() * sy));
        p->toPainter(&painter, int(std::round(r.width() * sx)), int(std::round(r.height() * sy)));
        painter.restore();
    }
}

}  // namespace hil::ui
