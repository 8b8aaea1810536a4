#include "ui/status_panel.h"

#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <cmath>

#include "app/step_response_summary.h"
#include "daq/comedi_signal_path.h"
#include "ui/latency_chart.h"
#include "ui/run_bridge.h"
#include "ui/units.h"

namespace hil::ui {

namespace {

QString us(double ns) { return QString::number(ns * kUsPerNs, 'f', ns < 1e5 ? 1 : 0); }

QString metrics_text(const RunMetrics& m) {
    return QString("rms %1°  max %2°  ss max %3°")
        .arg(m.rms_error_deg, 0, 'g', 4)
        .arg(m.max_error_deg, 0, 'g', 4)
        .arg(m.ss_max_error_deg, 0, 'g', 4);
}

const char* kLabels[StatusPanel::kFieldCount] = {"State",    "Real time", "Period",    "Latency",
                                                 "Overruns", "End stops", "Clipped u", "Plots",
                                                 "CSV",      "Error",     "Step",      "Board"};

// "rise 52.0 ms · overshoot 3.1 % · settling 180 ms · ss error 0.0021° (the step of 10° at
// 0.5 s)": the figures of app/step_response_summary.h, in the units the eye reads them in.
QString step_text(const StepResponse& m) {
    if (!m.valid) return "no step yet";
    auto ms = [](double s, const char* missing) {
        return std::isfinite(s) ? QString("%1 ms").arg(s * 1e3, 0, 'g', 4) : QString(missing);
    };
    return QString(
               "rise %1 · overshoot %2 % · settling %3 · ss error %4° (the step of %5° at %6 s)")
        .arg(ms(m.rise_time_s, "not yet at 90 %"))
        .arg(m.overshoot_pct, 0, 'g', 3)
        .arg(ms(m.settling_time_s, "not settled (2 %)"))
        .arg(m.ss_error_deg, 0, 'g', 3)
        .arg(m.step_deg, 0, 'g', 4)
        .arg(m.step_t_s, 0, 'g', 6);
}

// "/dev/comedi0 (board) · 2 insnlists a period, 6000 so far · clipped in 0, out 0 · outputs
// safe": the board a run goes through, live from its counters and, once ended, its report.
QString board_text(const rt::RunEngine& engine, const app::RunSummary* summary) {
    const auto* board = dynamic_cast<const daq::ComediSignalPath*>(&engine.signal_path());
    if (!board) return "—";
    const daq::ComediIo& io = board->io();
    QString text = QString("%1 (%2) · %3 insnlists · clipped in %4, out %5")
                       .arg(QString::fromStdString(io.board().info().device),
                            QString::fromStdString(io.board().info().board))
                       .arg(io.exchanges())
                       .arg(io.clipped_inputs())
                       .arg(io.clipped_outputs());
    if (summary && summary->comedi)
        text += summary->comedi->outputs_safe ? " · outputs safe" : " · OUTPUTS NOT ALL SAFE";
    return text;
}

QString size_text(qint64 bytes) {
    if (bytes < 0) return "unknown";
    if (bytes < 10LL * 1024 * 1024) return QString("%1 kB").arg(bytes / 1024);
    if (bytes < 10LL * 1024 * 1024 * 1024) return QString("%1 MB").arg(bytes / (1024 * 1024));
    return QString("%1 GB").arg(static_cast<double>(bytes) / (1024.0 * 1024 * 1024), 0, 'f', 1);
}

// The current run's recording: rows so far (or the recorder's final word), file size, where, and
// the disk's free space.
QString csv_text(const RunBridge& run, bool final) {
    const RunSession* session = run.session();
    const QString rows = final && session->finished()
                             ? QString::fromStdString(session->summary().engine.recorder.text())
                             : QString("%1 rows so far").arg(run.csv_rows_so_far());
    return QString("%1 · %2 in %3 · disk %4 free")
        .arg(rows, size_text(run.csv_bytes()), QFileInfo(run.csv_path()).fileName(),
             size_text(run.free_bytes()));
}

}  // namespace

StatusPanel::StatusPanel(QWidget* parent) : QWidget(parent), histogram_(new LatencyChart(this)) {
    auto* form = form_ = new QFormLayout;
    form->setContentsMargins(0, 0, 0, 0);
    form->setVerticalSpacing(3);
    for (int f = 0; f < kFieldCount; ++f) {
        fields_[f] = new QLabel("—", this);
        fields_[f]->setWordWrap(true);
        fields_[f]->setTextInteractionFlags(Qt::TextSelectableByMouse);
        form->addRow(QString(kLabels[f]) + ":", fields_[f]);
    }
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(form);
    layout->addWidget(histogram_, 1);
    histogram_age_.start();
}

void StatusPanel::show_setup(const RunConfig& config, RunMode mode) {
    fields_[kState]->setText("Idle: ready to start");
    fields_[kRealtime]->setText(mode.paced
                                    ? "paced: SCHED_FIFO is requested when the run starts"
                                    : "not real-time: free-running (as fast as the CPU goes)");
    fields_[kRealtime]->setStyleSheet({});
    fields_[kPeriod]->setText(QString("%1 ms, %2 RK4 sub-steps, %3")
                                  .arg(config.control_period_s * 1e3, 0, 'g', 4)
                                  .arg(config.integrator.substeps)
                                  .arg(mode.continuous
                                           ? QString("continuous")
                                           : QString("%1 s").arg(config.duration_s, 0, 'g', 6)));
    for (int f = kLatency; f < kFieldCount; ++f) fields_[f]->setText("—");
    show_step_row(app::reports_step_metrics(config));
    form_->setRowVisible(fields_[kBoard], config.daq.backend == daq::Backend::Comedi);
    histogram_->clear();
}

void StatusPanel::show_step_row(bool shown) { form_->setRowVisible(fields_[kStep], shown); }

void StatusPanel::show_common(const RunBridge& run, bool final) {
    const RunSession* session = run.session();
    if (!session) return;
    const rt::RunEngine& engine = session->engine();
    const RunConfig& config = session->config();
    const bool paced = session->mode().paced;
    const rt::RtStatus& rt = engine.rt_status();
    if (!paced) {
        fields_[kRealtime]->setText("not real-time: free-running (as fast as the CPU goes)");
        fields_[kRealtime]->setStyleSheet("QLabel { color: #7a5200; }");
    } else {
        fields_[kRealtime]->setText(QString::fromStdString(rt.text()));
        fields_[kRealtime]->setStyleSheet(rt.realtime ? "QLabel { color: #205020; }"
                                                      : "QLabel { color: #a00000; }");
    }
    const double t = run.last_time_s();
    const std::uint64_t periods = engine.periods_done();
    fields_[kPeriod]->setText(QString("%1 ms, %2 RK4 sub-steps; t = %3 s, %4 periods")
                                  .arg(config.control_period_s * 1e3, 0, 'g', 4)
                                  .arg(config.integrator.substeps)
                                  .arg(t, 0, 'f', 3)
                                  .arg(periods));
    const rt::LiveLatency::Snapshot latency = engine.live_latency().snapshot();
    if (!paced) {
        fields_[kLatency]->setText("— (free-running: no deadlines to be late for)");
    } else if (latency.count) {
        fields_[kLatency]->setText(QString("min %1 · mean %2 · p99 %3 · max %4 µs")
                                       .arg(us(static_cast<double>(latency.min_ns)),
                                            us(latency.mean_ns),
                                            us(static_cast<double>(latency.percentile_ns(0.99))),
                                            us(static_cast<double>(latency.max_ns))));
    }
    const std::uint64_t live_overruns = run.live_ring_overruns();
    fields_[kOverruns]->setText(QString("missed deadlines %1 · plot ring %2 · CSV ring %3")
                                    .arg(engine.missed_periods())
                                    .arg(live_overruns)
                                    .arg(engine.record_overruns()));
    const RunMetrics m = final && run.summary() ? run.summary()->metrics() : run.live_metrics();
    fields_[kEndstops]->setText(m.endstop_hits ? QString("%1 hit(s)").arg(m.endstop_hits)
                                               : QString("none"));
    fields_[kEndstops]->setStyleSheet(
        m.endstop_hits ? "QLabel { color: #a05000; font-weight: bold; }" : "");
    const double run_s = std::max(t + config.control_period_s, config.control_period_s);
    fields_[kClipped]->setText(QString("%1 s (%2 %)")
                                   .arg(m.clipped_time_s, 0, 'g', 4)
                                   .arg(100.0 * m.clipped_time_s / run_s, 0, 'f', 1));
    const FrameRate& rate = run.frame_rate();
    fields_[kView]->setText(
        QString("%1 samples, %2 · drawn at %3 Hz%4")
            .arg(run.samples_seen())
            .arg(run.view_lost() ? QString("%1 lost").arg(run.view_lost()) : QString("none lost"))
            .arg(rate.hz())
            .arg(rate.slowed() ? QString(" (the display's %1 Hz was more than this machine "
                                         "could draw)")
                                     .arg(rate.target_hz())
                               : QString()));
    fields_[kMetrics]->setText(metrics_text(m));
    const bool step = app::reports_step_metrics(config);
    show_step_row(step);
    if (step) {
        const app::RunSummary* summary = final ? run.summary() : nullptr;
        fields_[kStep]->setText(
            step_text(summary && summary->step ? *summary->step : run.live_step()));
    }
    fields_[kBoard]->setText(board_text(engine, final ? run.summary() : nullptr));
    fields_[kCsv]->setText(csv_text(run, final));
    fields_[kCsv]->setToolTip(run.csv_path());
    if (paced && (final || histogram_age_.elapsed() > 500)) {
        histogram_->show_histogram(latency);
        histogram_age_.restart();
    }
}

void StatusPanel::show_live(const RunBridge& run) {
    fields_[kState]->setText(run.state() == RunBridge::State::Paused ? "Paused" : "Running");
    fields_[kState]->setStyleSheet({});
    // 5 Hz is plenty for reading numbers, and repaints less of the window than every tick.
    if (text_age_.isValid() && text_age_.elapsed() < 200 &&
        run.state() == RunBridge::State::Running)
        return;
    text_age_.restart();
    show_common(run, false);
}

void StatusPanel::show_result(const RunBridge& run) {
    show_common(run, true);
    const app::RunSummary* s = run.summary();
    if (!s) return;
    QString state;
    switch (s->outcome) {
        case app::RunOutcome::Completed:
            state = "Finished";
            break;
        case app::RunOutcome::Interrupted:
            state = "Stopped: " + QString::fromStdString(s->message);
            break;
        case app::RunOutcome::NonFinite:
            state = "FAILED: " + QString::fromStdString(s->message);
            break;
        case app::RunOutcome::CsvFailed:
            state = "CSV incomplete: " + QString::fromStdString(s->message);
            break;
        case app::RunOutcome::Failed:
            state = "FAILED: " + QString::fromStdString(s->message);
            break;
        case app::RunOutcome::SafetyStop:
            state = "SAFETY STOP: " + QString::fromStdString(s->message);
            break;
        case app::RunOutcome::DaqFailed:
            state = "DAQ FAILED: " + QString::fromStdString(s->message);
            break;
        case app::RunOutcome::PlantFailed:
            state = "PLANT FAILED: " + QString::fromStdString(s->message);
            break;
    }
    const bool bad =
        s->outcome != app::RunOutcome::Completed && s->outcome != app::RunOutcome::Interrupted;
    fields_[kState]->setText(state + QString(" after %1 s wall (%2× real time)")
                                         .arg(s->engine.wall_time_s, 0, 'g', 3)
                                         .arg(s->realtime_factor, 0, 'g', 3));
    fields_[kState]->setStyleSheet(bad ? "QLabel { color: #a00000; font-weight: bold; }" : "");
}

}  // namespace hil::ui
