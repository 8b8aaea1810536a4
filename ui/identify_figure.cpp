#include "identify_figure.h"

#include <qcustomplot.h>

#include <QApplication>
#include <cmath>
#include <memory>

#include "app/commands.h"
#include "app/identify.h"
#include "figure_file.h"

namespace hil::ui {

namespace {

constexpr int kWidth = 1500, kRowHeight = 260, kBins = 41;

QCPAxisRect* add_rect(QCustomPlot& plot, int row, int column, const QString& x, const QString& y) {
    auto* rect = new QCPAxisRect(&plot);
    plot.plotLayout()->addElement(row, column, rect);
    rect->axis(QCPAxis::atBottom)->setLabel(x);
    rect->axis(QCPAxis::atLeft)->setLabel(y);
    return rect;
}

QCPGraph* add_line(QCustomPlot& plot, QCPAxisRect* rect, const QVector<double>& x,
                   const QVector<double>& y, const QColor& colour, const QString& name) {
    auto* graph = plot.addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    graph->setData(x, y, true);
    graph->setPen(QPen(colour, 1.2));
    graph->setName(name);
    return graph;
}

// Row `row`: channel c's measured and simulated values, its residual, the residual's histogram.
void draw_channel(QCustomPlot& plot, int row, const app::IdentifyOutcome& o,
                  const ident::ChannelFit& fit) {
    const ident::ChannelInfo& info = ident::channel_info(fit.channel);
    const std::vector<double>& measured = o.data.of(fit.channel);
    const std::vector<double>& simulated = o.fit.simulated[static_cast<std::size_t>(fit.channel)];
    const std::vector<char> kept = ident::off_the_rails(measured);
    const double scale = info.display_scale;
    const QString unit = QString("%1 [%2]").arg(info.column, info.display_unit);
    QVector<double> t, y, model, t_used, residual, z;
    for (std::size_t k = 0; k < measured.size() && k < simulated.size(); ++k) {
        const double at = static_cast<double>(k) * o.data.dt_s;
        t << at;
        y << measured[k] * scale;
        model << simulated[k] * scale;
        if (!kept[k] || !std::isfinite(simulated[k])) continue;
        t_used << at;
        residual << (measured[k] - simulated[k]) * scale;
        z << (measured[k] - simulated[k]) / fit.sigma;
    }
    QCPAxisRect* values = add_rect(plot, row, 0, "t [s]", unit);
    add_line(plot, values, t, y, QColor(150, 150, 150), "measured");
    add_line(plot, values, t, model, QColor(31, 119, 180), "simulated");
    values->axis(QCPAxis::atLeft)->rescale();
    values->axis(QCPAxis::atBottom)->rescale();
    auto* legend = new QCPLegend;
    values->insetLayout()->addElement(legend, Qt::AlignTop | Qt::AlignRight);
    legend->setLayer("legend");
    for (int g = plot.graphCount() - 2; g < plot.graphCount(); ++g)
        legend->addItem(new QCPPlottableLegendItem(legend, plot.graph(g)));

    QCPAxisRect* error = add_rect(plot, row, 1, "t [s]",
                                  QString("residual [%1], NRMSE fit %2 %")
                                      .arg(info.display_unit)
                                      .arg(fit.nrmse_percent, 0, 'f', 2));
    add_line(plot, error, t_used, residual, QColor(214, 39, 40), "residual");
    error->axis(QCPAxis::atLeft)->rescale();
    error->axis(QCPAxis::atBottom)->rescale();

    QCPAxisRect* histogram = add_rect(plot, row, 2, "residual / σ", "samples");
    const double width = 8.0 / kBins;  // ±4 σ
    QVector<double> centre(kBins), count(kBins, 0.0), normal(kBins);
    for (int b = 0; b < kBins; ++b) centre[b] = -4.0 + (b + 0.5) * width;
    for (double v : z)
        if (std::abs(v) < 4.0) count[std::clamp(int((v + 4.0) / width), 0, kBins - 1)] += 1;
    for (int b = 0; b < kBins; ++b)
        normal[b] = static_cast<double>(z.size()) * width * std::exp(-0.5 * centre[b] * centre[b]) /
                    std::sqrt(2.0 * M_PI);
    auto* bars = new QCPBars(histogram->axis(QCPAxis::atBottom), histogram->axis(QCPAxis::atLeft));
    bars->setData(centre, count, true);
    bars->setWidth(width * 0.92);
    bars->setBrush(QColor(31, 119, 180, 160));
    bars->setPen(Qt::NoPen);
    add_line(plot, histogram, centre, normal, QColor(0, 0, 0), "N(0, 1)");
    histogram->axis(QCPAxis::atBottom)->setRange(-4.0, 4.0);
    histogram->axis(QCPAxis::atLeft)
        ->setRange(0.0, 1.1 * std::max(*std::max_element(count.begin(), count.end()),
                                       *std::max_element(normal.begin(), normal.end())));
}

}  // namespace

int draw_identify_figure(const app::IdentifyOutcome& o, const QString& path) {
    QCustomPlot plot;
    plot.setAutoAddPlottableToLegend(false);  // each row's values have a legend of their own
    plot.legend->setVisible(false);
    plot.plotLayout()->clear();
    int row = 0;
    QFont bold = plot.font();
    bold.setBold(true);
    plot.plotLayout()->addElement(
        row++, 0,
        new QCPTextElement(&plot,
                           QString("%1, %2 iterations, sensor delay %3 periods")
                               .arg(QString::fromStdString(o.fitted.description))
                               .arg(o.fit.iterations)
                               .arg(o.delay_periods),
                           bold));
    for (const ident::ChannelFit& fit : o.fit.channels) draw_channel(plot, row++, o, fit);
    const int height = 40 + kRowHeight * static_cast<int>(o.fit.channels.size());
    return save_figure(plot, "--plot", path, kWidth, height);
}

int identify_command(int argc, char** argv) {
    bool plot = false;
    for (int i = 1; i < argc; ++i) plot = plot || std::string(argv[i]) == "--plot";
    std::unique_ptr<QCoreApplication> application;
    if (plot) {
        qputenv("QT_QPA_PLATFORM", "offscreen");  // the figure goes to a file, never a window
        application = std::make_unique<QApplication>(argc, argv);
    } else {
        application = std::make_unique<QCoreApplication>(argc, argv);
    }
    return app::identify_command(QCoreApplication::arguments().mid(2), draw_identify_figure);
}

}  // namespace hil::ui
