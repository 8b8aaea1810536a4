#include "results_plot.h"

#include <qcustomplot.h>

#include <QApplication>
#include <QFileInfo>
#include <cmath>
#include <cstdio>
#include <optional>

#include "app/cli_args.h"
#include "app/csv_reader.h"
#include "app/exit_status.h"
#include "app/input_file.h"
#include "app/json_fields.h"
#include "app/output_file.h"
#include "app/stop_signals.h"
#include "app/sweep_results.h"
#include "figure_file.h"
#include "results_figures.h"

namespace hil::ui {

namespace {

using app::error_line;

struct PlotArgs {
    QString results, x, y = "ss_max_error_deg", group, out, title;
    bool y_given = false;
    bool log = false;
    int bins = 20;
    int width = 900, height = 600;
};

std::optional<PlotArgs> parse_plot_args(const QStringList& args) {
    PlotArgs a;
    for (int i = 0; i < args.size(); ++i) {
        const QString& arg = args[i];
        if (arg == "--log") {
            a.log = true;
            continue;
        }
        if (!arg.startsWith('-')) {
            if (!a.results.isEmpty()) {
                error_line("only one RESULTS.csv may be given; got " + a.results + " and " + arg);
                return std::nullopt;
            }
            a.results = arg;
            continue;
        }
        if (i + 1 >= args.size()) {
            error_line(arg + " needs a value (or is not an option of plot)");
            return std::nullopt;
        }
        const QString value = args[++i];
        bool ok = false;
        if (arg == "--x") {
            a.x = value;
        } else if (arg == "--y") {
            a.y = value;
            a.y_given = true;
        } else if (arg == "--group") {
            a.group = value;
        } else if (arg == "-o" || arg == "--out") {
            a.out = value;
        } else if (arg == "--title") {
            a.title = value;
        } else if (arg == "--bins") {
            a.bins = value.toInt(&ok);
            if (!ok || a.bins < 1 || a.bins > 1000) {
                error_line("--bins " + value + ": expected a whole number in [1, 1000]");
                return std::nullopt;
            }
        } else if (arg == "--size") {
            const QStringList wh = value.split('x');
            a.width = wh.value(0).toInt(&ok);
            bool ok_h = false;
            a.height = wh.value(1).toInt(&ok_h);
            if (wh.size() != 2 || !ok || !ok_h || a.width < 200 || a.width > 8000 ||
                a.height < 200 || a.height > 8000) {
                error_line("--size " + value + ": expected WxH in pixels, each in [200, 8000]");
                return std::nullopt;
            }
        } else {
            error_line("unknown option " + arg +
                       " for plot (allowed: --x, --y, --group, -o, --log, --bins, --size, "
                       "--title)");
            return std::nullopt;
        }
    }
    if (a.results.isEmpty() || a.x.isEmpty() || a.out.isEmpty()) {
        error_line("plot needs RESULTS.csv, --x KEY and -o FIG.png|FIG.pdf");
        return std::nullopt;
    }
    if (!app::is_figure_path(a.out)) {
        error_line("-o " + a.out + ": expected a file name ending in .png or .pdf");
        return std::nullopt;
    }
    return a;
}

// The rows with status ok, and each asked-for column of them as numbers.
struct Columns {
    std::vector<std::vector<double>> values;
    std::size_t skipped = 0;  // rows whose status is not ok
};

std::optional<Columns> numeric(const app::ResultsTable& t, const QStringList& names,
                               QString* error) {
    const int status = t.column("status");
    Columns out;
    out.values.resize(std::size_t(names.size()));
    for (const QStringList& row : t.rows) {
        if (row[status] != "ok") {
            ++out.skipped;
            continue;
        }
        for (qsizetype n = 0; n < names.size(); ++n) {
            bool ok = false;
            const double v = row[t.column(names[n])].toDouble(&ok);
            if (!ok || !std::isfinite(v)) {
                *error = names[n] + ": \"" + row[t.column(names[n])] + "\" at index " + row[0] +
                         " is not a finite number";
                return std::nullopt;
            }
            out.values[std::size_t(n)].push_back(v);
        }
    }
    return out;
}

// The table's columns as a figure sees them: the varied keys and the metrics around the status
// column, and the grid axes (the file's "# grid:" line; a file without one: every varied key
// but daq.seed).
struct TableAxes {
    QStringList keys, metrics, grid;
    QString there;  // " (varied keys: ...; metrics: ...)", for the messages
};

TableAxes table_axes(const app::ResultsTable& table) {
    TableAxes axes;
    const int status = table.column("status");
    axes.keys = table.columns.mid(1, status - 1);
    axes.metrics = table.columns.mid(status + 1);
    axes.grid = table.grid;
    if (!table.grid_known) {
        axes.grid = axes.keys;
        axes.grid.removeAll("daq.seed");
    }
    axes.there = " (varied keys: " + (axes.keys.isEmpty() ? "none" : axes.keys.join(", ")) +
                 "; metrics: " + axes.metrics.join(", ") + ")";
    return axes;
}

// Which figure --x, --y and --group ask for, and the columns it reads.
struct Figure {
    QString kind;        // histogram, points, lines or heat_map
    QString heat_map_y;  // a heat map's y: the grid axis neither on x nor grouping
    QStringList wanted;  // x, then y, group, heat_map_y where they are drawn
    bool histogram() const { return kind == "histogram"; }
};

// The figure the arguments ask of the table, or nullopt (said in a line) where they do not fit
// it: a metric on x is a histogram of its own, a grid key on x a line plot or a heat map.
std::optional<Figure> choose_figure(const PlotArgs& a, const TableAxes& axes) {
    if (!axes.keys.contains(a.x) && !axes.metrics.contains(a.x)) {
        error_line("--x " + a.x + ": not a column of " + a.results + axes.there);
        return std::nullopt;
    }
    const bool histogram = axes.metrics.contains(a.x);
    if (!histogram && !axes.metrics.contains(a.y)) {
        error_line("--y " + a.y + ": not a metric column of " + a.results + axes.there);
        return std::nullopt;
    }
    if (histogram && (a.y_given || !a.group.isEmpty())) {
        error_line(QString(a.y_given ? "--y" : "--group") + ": --x " + a.x +
                   " is a metric, drawn as a histogram of its own; give a varied key as --x to "
                   "plot a metric against it" +
                   axes.there);
        return std::nullopt;
    }
    if (!a.group.isEmpty() && (!axes.grid.contains(a.group) || a.group == a.x)) {
        error_line("--group " + a.group + ": not another grid key of " + a.results +
                   " (grid keys: " + (axes.grid.isEmpty() ? "none" : axes.grid.join(", ")) + ")");
        return std::nullopt;
    }
    // The grid axes neither on x nor grouping: one may be the heat map's y, no more.
    QStringList rest = axes.grid;
    rest.removeAll(a.x);
    rest.removeAll(a.group);
    const bool on_grid = axes.grid.contains(a.x);
    if (on_grid && (rest.size() > 1 || (rest.size() == 1 && !a.group.isEmpty()))) {
        error_line("--x " + a.x + ": the grid has more axes (" + rest.join(", ") +
                   ") than a figure shows: x and --group (lines) or x and one other (a heat map)");
        return std::nullopt;
    }
    Figure figure;
    figure.kind = histogram        ? "histogram"
                  : !on_grid       ? "points"
                  : rest.isEmpty() ? "lines"
                                   : "heat_map";
    figure.wanted = {a.x};
    if (!histogram) figure.wanted.append(a.y);
    if (!a.group.isEmpty()) figure.wanted.append(a.group);
    if (figure.kind == "heat_map") {
        figure.heat_map_y = rest.first();
        figure.wanted.append(figure.heat_map_y);
    }
    return figure;
}

// Draws the figure of the wanted columns' values v (in Figure::wanted's order).
FigureSummary draw(QCustomPlot& plot, const PlotArgs& a, const Figure& figure,
                   const std::vector<std::vector<double>>& v) {
    plot.resize(a.width, a.height);
    if (figure.histogram()) return draw_histogram(plot, a.x, v[0], a.bins);
    if (figure.kind == "heat_map") {
        return draw_heat_map(plot, a.x, figure.heat_map_y, a.y, v[0], v.back(), v[1], a.log);
    }
    return draw_lines(plot, a.x, a.y, a.group, v[0], v[1],
                      a.group.isEmpty() ? std::vector<double>{} : v[2], figure.kind == "lines",
                      a.log);
}

// The title above the plot: --title, else the results file's name.
void add_title(QCustomPlot& plot, const PlotArgs& a) {
    plot.plotLayout()->insertRow(0);
    QFont bold = plot.font();
    bold.setBold(true);
    bold.setPointSizeF(bold.pointSizeF() * 1.2);
    plot.plotLayout()->addElement(
        0, 0,
        new QCPTextElement(&plot, a.title.isEmpty() ? QFileInfo(a.results).fileName() : a.title,
                           bold));
}

// Writes the figure to -o through the checked writer; the exit status (0, 1 or 2).
int save(QCustomPlot& plot, const PlotArgs& a) {
    return save_figure(plot, "-o", a.out, a.width, a.height);
}

// The command's JSON line on stdout: what was drawn, from how many rows, and where.
void print_figure(const PlotArgs& a, const Figure& figure, const Columns& columns,
                  const FigureSummary& drawn) {
    app::JsonFields out;
    out.text("status", "ok")
        .text("kind", figure.kind.toStdString())
        .count("rows", columns.values[0].size())
        .count("skipped", columns.skipped)
        .count("series", std::uint64_t(drawn.series))
        .number("min", drawn.min)
        .number("max", drawn.max)
        .text("out", a.out.toStdString());
    std::printf("%s\n", out.object().c_str());
}

// Whether the file is a run's CSV (its first line that is not a comment starts with t_s), not a
// sweep's results.
bool is_run_csv(const QByteArray& bytes) {
    for (qsizetype from = 0; from < bytes.size();) {
        qsizetype end = bytes.indexOf('\n', from);
        if (end < 0) end = bytes.size();
        const QByteArray line = bytes.mid(from, end - from).trimmed();
        from = end + 1;
        if (line.isEmpty() || line.startsWith('#')) continue;
        return line.startsWith("t_s,");
    }
    return false;
}

// A run's CSV: --y's columns (comma-separated) as lines against --x; the exit status.
int plot_run(const PlotArgs& a, const QByteArray& bytes) {
    QString error;
    const auto csv = app::parse_csv(bytes, a.results, &error, &app::stop_signal_received());
    if (!csv) {
        error_line(error);
        return app::kExitBadInput;
    }
    const QStringList& header = csv->rows.front().fields;
    const QStringList y_keys = a.y.split(',', Qt::SkipEmptyParts);
    if (!a.y_given || !a.group.isEmpty() || a.log) {
        error_line(a.results +
                   " is a run's CSV: give --y COLUMN[,COLUMN...] to draw against --x "
                   "(no --group, no --log)");
        return app::kExitBadInput;
    }
    for (const QString& key : QStringList{a.x} + y_keys) {
        if (!header.contains(key)) {
            error_line(key + ": not a column of " + a.results + " (columns: " + header.join(", ") +
                       ")");
            return app::kExitBadInput;
        }
    }
    std::vector<double> x;
    std::vector<std::vector<double>> y(std::size_t(y_keys.size()));
    for (std::size_t r = 1; r < csv->rows.size(); ++r) {
        const app::CsvRow& row = csv->rows[r];
        double v = 0.0;
        if (!app::read_number(row.fields.value(header.indexOf(a.x)), v) || !std::isfinite(v)) {
            error_line(
                QString("%1:%2: %3 is not a finite number").arg(a.results).arg(row.line).arg(a.x));
            return app::kExitBadInput;
        }
        x.push_back(v);
        for (qsizetype c = 0; c < y_keys.size(); ++c) {
            const QString field = row.fields.value(header.indexOf(y_keys[c]));
            y[std::size_t(c)].push_back(app::read_number(field, v) ? v : std::nan(""));
        }
    }
    if (x.empty()) {
        error_line(a.results + ": no rows to plot");
        return app::kExitFailure;
    }
    QCustomPlot plot;
    plot.resize(a.width, a.height);
    const FigureSummary drawn = draw_series(plot, a.x, y_keys, x, y);
    add_title(plot, a);
    if (const int status = save(plot, a); status != app::kExitOk) return status;
    app::JsonFields out;
    out.text("status", "ok")
        .text("kind", "series")
        .count("rows", x.size())
        .count("series", std::uint64_t(drawn.series))
        .number("min", drawn.min)
        .number("max", drawn.max)
        .text("out", a.out.toStdString());
    std::printf("%s\n", out.object().c_str());
    return app::kExitOk;
}

}  // namespace

int plot_command(int argc, char** argv) {
    // Offscreen whatever the session: the figure goes to a file, never to a window.
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication application(argc, argv);
    const auto a = parse_plot_args(QApplication::arguments().mid(2));
    if (!a) return app::kExitBadInput;
    QString error;
    app::install_stop_signals();
    // Through the input gate first (a FIFO or a huge file is refused, never waited on).
    const auto bytes = app::read_input_file(a->results, app::kMaxRecordingBytes, &error);
    if (!bytes) {
        error_line(error);
        return app::kExitBadInput;
    }
    if (is_run_csv(*bytes)) return plot_run(*a, *bytes);
    const auto table = app::read_results(a->results, &error, &app::stop_signal_received());
    if (!table) {
        error_line(error);
        return app::kExitBadInput;
    }
    const auto figure = choose_figure(*a, table_axes(*table));
    if (!figure) return app::kExitBadInput;
    const auto columns = numeric(*table, figure->wanted, &error);
    if (!columns) {
        error_line(a->results + ": " + error);
        return app::kExitBadInput;
    }
    if (columns->values[0].empty()) {
        error_line(a->results + ": no row with status ok to plot (" +
                   QString::number(columns->skipped) + " rows not ok)");
        return app::kExitFailure;
    }
    QCustomPlot plot;
    const FigureSummary drawn = draw(plot, *a, *figure, columns->values);
    add_title(plot, *a);
    if (const int status = save(plot, *a); status != app::kExitOk) return status;
    print_figure(*a, *figure, *columns, drawn);
    return app::kExitOk;
}

}  // namespace hil::ui
