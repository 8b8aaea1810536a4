#include "figure_file.h"

#include <qcustomplot.h>

#include <QBuffer>
#include <QFile>
#include <QTemporaryDir>

#include "app/cli_args.h"
#include "app/exit_status.h"
#include "app/output_file.h"

namespace hil::ui {

QByteArray figure_bytes(QCustomPlot& plot, const QString& out, int width, int height) {
    QByteArray bytes;
    if (!out.endsWith(".pdf", Qt::CaseInsensitive)) {
        QImage image = plot.toPixmap(width, height).toImage();
        image.setDotsPerMeterX(3780);  // 96 dpi, as savePng writes it
        image.setDotsPerMeterY(3780);
        QBuffer buffer(&bytes);
        buffer.open(QIODevice::WriteOnly);
        if (!image.save(&buffer, "PNG")) return {};
        return bytes;
    }
    // QCustomPlot prints a PDF only to a named file: one in a private folder, read back whole.
    QTemporaryDir folder;
    const QString pdf = folder.filePath("figure.pdf");
    if (!folder.isValid() || !plot.savePdf(pdf, width, height)) return {};
    QFile file(pdf);
    if (!file.open(QIODevice::ReadOnly)) return {};
    bytes = file.readAll();
    return bytes.trimmed().endsWith("%%EOF") ? bytes : QByteArray();
}

int save_figure(QCustomPlot& plot, const QString& option, const QString& out, int width,
                int height) {
    const QByteArray bytes = figure_bytes(plot, out, width, height);
    if (bytes.isEmpty()) {
        app::error_line(option + " " + out + ": the figure could not be drawn");
        return app::kExitFailure;
    }
    QString error;
    const int status = app::write_whole_file(out, bytes, &error);
    if (status != app::kExitOk)
        app::error_line(option + " " + error + ": the figure was not written");
    return status;
}

}  // namespace hil::ui
