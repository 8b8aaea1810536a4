#pragma once

#include <qcustomplot.h>

#include <QColor>
#include <QList>
#include <QMap>
#include <QPointF>
#include <QString>
#include <QVector>
#include <limits>

namespace hil::ui {

// One QCustomPlot of the live view: one or more rows (axis rects) sharing the time axis, each
// with a left (and optionally a right) value axis and its series. Data is appended in batches
// (one call per series per tick) and trimmed to a bounded history; vertical lines mark the
// moments a live change reached the loop; a cursor line follows the mouse.
class LivePlot : public QCustomPlot {
    Q_OBJECT
  public:
    struct Row {
        QString left_label;
        QString right_label;  // empty: no right axis
    };
    struct Series {
        QString name;
        QColor color;
        int row = 0;
        bool right = false;
        Qt::PenStyle style = Qt::SolidLine;
        // Its unit when it differs from its axis label's (a signal added to another plot, see
        // add_series); empty: the axis label's.
        QString unit = {};
    };

    LivePlot(const QList<Row>& rows, const QList<Series>& series, QWidget* parent = nullptr);

    int series_count() const { return static_cast<int>(graphs_.size()); }
    const Series& series(int index) const { return specs_[index]; }
    QCPGraph* series_graph(int index) const { return graphs_[index]; }
    // A series added after construction (a signal chosen from another plot), hidden until
    // set_series_visible; on the right axis when `s.right` (its label then lists the right
    // axis's shown series). Returns its index.
    int add_series(const Series& s);
    void set_series_visible(int index, bool visible);
    void set_time_label(bool shown);  // "t [s]" under the last row
    // Streaming: lines drawn without antialiasing (about twice as fast); inspecting: smooth.
    void set_streaming(bool streaming);

    void append(int index, const QVector<double>& t_s, const QVector<double>& values);
    void trim_before(double t_s);
    void clear_data();
    void set_time_range(double lower_s, double upper_s);
    QCPRange time_range() const;
    void autoscale_values();

    void add_marker(double t_s);
    void trim_markers_before(double t_s);
    QVector<double> markers() const { return marker_times_; }
    // A run's event (a fault taking effect or clearing, a safety rule firing): a solid line in
    // `color` across every row, kept and trimmed like the change markers but listed apart.
    void add_event_marker(double t_s, const QColor& color);
    QVector<double> event_markers() const { return event_times_; }

    // Up to kMaxOverlays earlier runs, each in its slot, drawn under series `index` (same axes),
    // below the current run's lines, with a legend entry; not trimmed with the history.
    // clear_overlay removes them all. `run` names the overlay in the legend ("Run 2"); its lines
    // are thinner than the current run's, in the series' hue darkened (slot 0) or mixed with the
    // slot's own tint, each slot with its own dash (overlay_pen).
    static constexpr int kMaxOverlays = 4;
    void set_overlay(int slot, int index, const QVector<double>& t_s, const QVector<double>& values,
                     const QString& run = {});
    void clear_overlay();
    QCPGraph* overlay_graph(int index, int slot = 0) const {
        return overlays_[slot].value(index, nullptr);
    }
    static QPen overlay_pen(const QColor& series, Qt::PenStyle series_style, int slot);
    void set_overlay_dashes(bool dashed);  // off: every overlay solid, its colour and width kept
    // The colour of slot's θ line, opaque: what the Runs list and the compare table name it by.
    static QColor overlay_color(int slot);

    // Two measuring cursors A and B (NaN hides one); dragged with the mouse when shown.
    void set_measure(double a_s, double b_s);
    double measure(int which) const { return measure_s_[which]; }
    // The sample of series `index` nearest t: its time and value (NaN if it has none).
    QPointF sample_near(int index, double t_s) const;

    QString unit(int index) const;  // of series `index`, from its axis label ("deg")

    void set_cursor(double t_s);  // NaN hides it
    // "θ 3.210 deg  θ_d 3.300 deg" at the sample nearest t.
    QString readout(double t_s) const;

  signals:
    void user_interacted();  // the user dragged or zoomed
    void time_range_changed(QCPRange range);
    void cursor_moved(double t_s);
    void measure_dragged(int which, double t_s);  // the user moved cursor A (0) or B (1)

  protected:
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void leaveEvent(QEvent* event) override;

  private:
    QCPGraph* new_graph(const Series& s);
    void create_legend();
    QPen current_overlay_pen(int slot, int index) const;  // overlay_pen, solid if dashes are off
    void update_legend();  // the shown series of the first row, then one entry per overlay
    void fit_legend();     // in one row, or two for five entries or more
    void update_right_axis(int row);

    QList<QCPAxisRect*> rects_;
    QStringList right_labels_;  // per row, as constructed (empty: no right axis then)
    QList<Series> specs_;
    QList<QCPGraph*> graphs_;
    QList<int> trimmed_;  // points removed since the last in-place compaction, per series
    QList<QCPItemStraightLine*> cursors_;
    QList<QList<QCPItemStraightLine*>> marker_items_;  // per marker, one line per row
    QVector<double> marker_times_;
    QList<QList<QCPItemStraightLine*>> event_items_;
    QVector<double> event_times_;
    QList<QCPItemStraightLine*> vertical_lines(double t_s, const QPen& pen);
    QMap<int, QCPGraph*> overlays_[kMaxOverlays];  // per slot, by series index
    bool overlay_dashes_ = true;
    QList<QCPItemStraightLine*> measure_lines_[2];  // per cursor, one line per row
    double measure_s_[2] = {std::numeric_limits<double>::quiet_NaN(),
                            std::numeric_limits<double>::quiet_NaN()};
    int dragging_ = -1;
    bool syncing_ = false;
};

}  // namespace hil::ui
