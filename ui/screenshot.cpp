#include "ui/screenshot.h"

#include <qcustomplot.h>

#include <QApplication>
#include <QBuffer>
#include <QLabel>
#include <QTimer>
#include <cstdio>

#include "app/exit_status.h"
#include "app/output_file.h"
#include "ui/exact_spin_box.h"
#include "ui/main_window.h"
#include "ui/plot_panel.h"
#include "ui/run_panel.h"

namespace hil::ui {

Screenshot::Screenshot(MainWindow& window, QString path, double run_for_s, View view)
    : window_(window), path_(std::move(path)), run_for_s_(run_for_s), view_(view) {}

void Screenshot::begin() {
    if (run_for_s_ > 0) {
        window_.run_panel()->duration()->set_si(run_for_s_);
        // As the Duration field does when typed: t_ss may not exceed the run; said, not hidden.
        ExactSpinBox* t_ss = window_.run_panel()->t_ss();
        if (t_ss->si() > run_for_s_) {
            std::fprintf(stderr,
                         "hilbench --screenshot: t_ss moved from %g s to %g s (--run-for)\n",
                         t_ss->si(), run_for_s_);
            t_ss->set_si(run_for_s_);
        }
    }
    window_.run_panel()->set_mode({true, false});  // real time, as the window starts by default
    connect(&window_.run(), &RunBridge::run_ended, this, [this] {
        QTimer::singleShot(300, this,
                           &Screenshot::finish);  // let the last replot and the docks settle
    });
    if (!window_.start_run()) {
        std::fprintf(stderr, "hilbench --screenshot: the run did not start: %s\n",
                     qPrintable(window_.banner()->text()));
        started_ = false;
        QTimer::singleShot(300, this, &Screenshot::finish);  // the window shows why; render that
        return;
    }
    // A guard: a run that cannot end in time (e.g. a stalled machine) is rendered as it is.
    const double duration = window_.run().session()->config().duration_s;
    QTimer::singleShot(static_cast<int>(duration * 3000 + 20000), this, &Screenshot::finish);
}

void Screenshot::finish() {
    if (done_) return;
    done_ = true;
    if (window_.run().active()) window_.stop_run();
    if (view_.upper_s > view_.lower_s)
        window_.plots()->show_time_range(view_.lower_s, view_.upper_s);
    window_.plots()->refresh();
    for (QCustomPlot* plot : window_.findChildren<QCustomPlot*>())
        plot->replot(QCustomPlot::rpImmediateRefresh);
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QString error = "cannot draw the window";
    const bool saved = window_.grab().save(&buffer, "PNG") &&
                       app::write_whole_file(path_, bytes, &error) == app::kExitOk;
    if (!saved) std::fprintf(stderr, "hilbench --screenshot: %s\n", qPrintable(error));
    QApplication::exit(saved && started_
                           ? app::kExitOk
                           : app::kExitFailure);  // a run that never started is no success
}

}  // namespace hil::ui
