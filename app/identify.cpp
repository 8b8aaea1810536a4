#include "identify.h"

#include <QFileInfo>
#include <chrono>
#include <cmath>

#include "core/format.h"
#include "core/units.h"
#include "json_fields.h"
#include "json_reader.h"
#include "sweep_pool.h"

namespace hil::app {

namespace {

using ident::Channel;

// A parameter the base leaves at 0 cannot start in log space: it starts at 10 % of its range.
constexpr double kStartOffZero = 0.1;

double column_scale(Channel c) { return ident::channel_info(c).display_scale; }

std::string array_json(const std::vector<double>& values) {
    std::string out = "[";
    for (std::size_t i = 0; i < values.size(); ++i) out += (i ? "," : "") + shortest(values[i]);
    return out + "]";
}

std::string channels_json(const std::vector<ident::ChannelFit>& fits) {
    std::string out = "[";
    for (std::size_t i = 0; i < fits.size(); ++i) {
        const ident::ChannelInfo& info = ident::channel_info(fits[i].channel);
        JsonFields f;
        f.text("column", info.column)
            .number("sigma", fits[i].sigma * info.display_scale)
            .number("residual_rms", fits[i].residual_rms * info.display_scale)
            .count("clipped_samples", fits[i].clipped)
            .number("nrmse_fit_percent", fits[i].nrmse_percent)
            .number("autocorrelation_outside_fraction", fits[i].whiteness_outside);
        out += (i ? "," : "") + f.object();
    }
    return out + "]";
}

double mean_log_rms(const ident::Result& r) {
    double sum = 0.0, samples = 0.0;
    for (const ident::ChannelFit& c : r.channels) {
        const auto n = static_cast<double>(c.samples);
        sum += n * std::log(std::max(c.residual_rms, 1e-300));
        samples += n;
    }
    return samples > 0.0 ? sum / samples : 0.0;
}

// Shifts the measured channels d rows earlier: a sensor d periods late is then aligned with u.
ident::Data delayed(const ident::Data& data, int d) {
    ident::Data out = data;
    const auto n = data.rows() - static_cast<std::size_t>(d);
    out.u_a.resize(n);
    for (auto& y : out.y) {
        if (y.empty()) continue;
        y.erase(y.begin(), y.begin() + d);
    }
    return out;
}

std::string report_json(const IdentifyRequest& request, const IdentifyPlan& plan,
                        const IdentifyOutcome& o) {
    const ident::Result& r = o.fit;
    std::string estimates = "[";
    for (std::size_t j = 0; j < r.estimates.size(); ++j) {
        const ident::Estimate& e = r.estimates[j];
        const double s = plan.unknowns[j].parameter ? 1.0 : column_scale(plan.unknowns[j].channel);
        JsonFields f;
        f.text("name", e.name)
            .text("unit", plan.units[j])
            .number("start", e.start * s)
            .number("estimate", e.value * s)
            .number("std_error", e.std_error * s)
            .raw("ci95", array_json({e.low95 * s, e.high95 * s}));
        estimates += (j ? "," : "") + f.object();
    }
    estimates += "]";
    std::string names = "[", matrix = "[", flagged = "[";
    bool any_flag = false;
    for (std::size_t i = 0; i < r.estimates.size(); ++i) {
        names += (i ? "," : "") + std::string("\"") + json_escaped(r.estimates[i].name) + "\"";
        matrix += (i ? "," : "") + array_json(r.correlation[i]);
        for (std::size_t j = i + 1; j < r.estimates.size(); ++j) {
            if (std::abs(r.correlation[i][j]) <= kCorrelationFlag) continue;
            JsonFields f;
            f.text("a", r.estimates[i].name)
                .text("b", r.estimates[j].name)
                .number("correlation", r.correlation[i][j]);
            flagged += (any_flag ? "," : "") + f.object();
            any_flag = true;
        }
    }
    names += "]";
    matrix += "]";
    flagged += "]";
    std::string scan = "[";
    for (std::size_t i = 0; i < o.delay_scan.size(); ++i) {
        JsonFields f;
        f.count("periods", static_cast<std::uint64_t>(o.delay_scan[i].periods))
            .number("chi2_per_residual", o.delay_scan[i].chi2_per_residual)
            .number("mean_log_residual_rms", o.delay_scan[i].mean_log_rms);
        scan += (i ? "," : "") + f.object();
    }
    scan += "]";
    JsonFields correlation;
    correlation.raw("names", names).raw("matrix", matrix).raw("not_identifiable", flagged);
    JsonFields report;
    report.text("status", r.converged() ? "converged" : "not_converged")
        .text("stopped", r.stopped)
        .text("message", any_flag ? r.message + (r.message.empty() ? "" : "; ") +
                                        "some parameters cannot be told apart from this "
                                        "recording (correlation above 0.95): see "
                                        "correlation.not_identifiable"
                                  : r.message)
        .text("recording", request.recording.toStdString())
        .text("validation_recording", request.validate.toStdString())
        .text("plant_model", name_of(request.base.plant_model))
        .count("rows", o.data.rows())
        .number("dt_s", o.data.dt_s)
        .number("segment_s", request.segment_s)
        .count("segments", r.segments)
        .count("residuals", r.residuals)
        .count("iterations", static_cast<std::uint64_t>(r.iterations))
        .count("evaluations", static_cast<std::uint64_t>(r.evaluations))
        .number("chi2", r.chi2)
        .number("seconds", o.seconds)
        .raw("estimates", estimates)
        .raw("correlation", correlation.object())
        .count("delay_periods", static_cast<std::uint64_t>(o.delay_periods))
        .raw("delay_scan", scan)
        .raw("fit", channels_json(r.channels));
    if (o.validation) {
        JsonFields v;
        v.raw("multiple_shooting", channels_json(o.validation->shooting))
            .raw("free_run", channels_json(o.validation->free_run));
        report.raw("validation", v.object());
    }
    std::string notes = "[";
    for (qsizetype i = 0; i < plan.notes.size(); ++i)
        notes +=
            (i ? "," : "") + std::string("\"") + json_escaped(plan.notes[i].toStdString()) + "\"";
    report.raw("notes", notes + "]");
    return report.object();
}

}  // namespace

std::optional<IdentifyPlan> plan_identify(const IdentifyRequest& request, QStringList* errors) {
    IdentifyPlan plan;
    QStringList seen;
    for (const QString& raw : request.params) {
        const QString name = raw.trimmed();
        if (seen.contains(name)) {
            errors->append("--params: " + name + " is listed twice");
            continue;
        }
        seen.append(name);
        if (name == "delay" || name.startsWith("delay:")) {
            bool ok = true;
            const int max = name == "delay" ? 5 : name.mid(6).toInt(&ok);
            if (!ok || max < 1 || max > kMaxDelayScan) {
                errors->append(QString("--params %1: expected delay or delay:N with N a whole "
                                       "number of periods in [1, %2]")
                                   .arg(name)
                                   .arg(kMaxDelayScan));
                continue;
            }
            plan.max_delay = max;
            continue;
        }
        if (name.startsWith("offset.")) {
            bool found = false;
            for (Channel c : ident::all_channels()) {
                if (name.mid(7) != ident::channel_info(c).key) continue;
                ident::Unknown u;
                u.channel = c;
                plan.unknowns.push_back(u);
                plan.units.push_back(ident::channel_info(c).display_unit);
                found = true;
            }
            if (!found)
                errors->append("--params " + name +
                               ": unknown offset; allowed: offset.theta, offset.theta_dot, "
                               "offset.p1, offset.p2, offset.p_L, offset.x_v");
            continue;
        }
        const ParameterInfo* info = find_parameter(name.toStdString());
        if (!info) {
            QStringList allowed;
            for (const ParameterInfo& p : parameter_table())
                if (ident::estimable(p).empty()) allowed.append(qt_text(p.key));
            errors->append("--params " + name + ": not a plant parameter; estimable: " +
                           allowed.join(", ") + ", offset.CHANNEL, delay[:N]");
            continue;
        }
        if (const std::string why = ident::estimable(*info); !why.empty()) {
            errors->append("--params " + name + ": " + QString::fromStdString(why));
            continue;
        }
        ident::Unknown u;
        u.parameter = info;
        u.start = request.base.plant.*info->member;
        if (!(u.start > 0.0)) {
            u.start = info->min > 0.0 ? info->min : kStartOffZero * info->max;
            plan.notes.append(QString("%1 starts at %2 %3, not the base's 0: it is fitted in log "
                                      "space")
                                  .arg(name, number_text(u.start), qt_text(info->unit)));
        }
        plan.unknowns.push_back(u);
        plan.units.push_back(std::string(info->unit));
    }
    if (plan.unknowns.empty() && errors->isEmpty())
        errors->append(
            "--params: nothing to fit (delay alone is scanned, not fitted: add a "
            "parameter)");
    if (!errors->isEmpty()) return std::nullopt;
    return plan;
}

std::optional<ident::Data> read_identify_data(const QString& path,
                                              const std::vector<ColumnMapping>& columns,
                                              double i_max, QString* error) {
    std::vector<RecordingColumn> asked{{"u_A", true}};
    for (Channel c : ident::all_channels())
        asked.push_back({ident::channel_info(c).column, c == Channel::Theta});
    const auto rec = read_recording(path, asked, columns, error);
    if (!rec) return std::nullopt;
    *error = current_beyond(*rec, 0, "u_A", i_max, "plant.parameters.i_max of the base config");
    if (!error->isEmpty()) return std::nullopt;
    ident::Data data;
    data.dt_s = rec->dt_s;
    data.u_a = rec->values[0];
    for (Channel c : ident::all_channels()) {
        auto& y = data.y[static_cast<std::size_t>(c)];
        y = rec->values[1 + static_cast<std::size_t>(c)];
        for (double& v : y) v /= column_scale(c);  // deg → rad
    }
    return data;
}

std::optional<IdentifyOutcome> identify(
    const IdentifyRequest& request, const std::function<void(const IdentifyProgress&)>& progress,
    const std::atomic<bool>* stop, QStringList* errors) {
    const auto started = std::chrono::steady_clock::now();
    const auto plan = plan_identify(request, errors);
    if (!plan) return std::nullopt;
    if (!(request.segment_s >= kSegmentRange.min && request.segment_s <= kSegmentRange.max)) {
        errors->append("--segment " + number_text(request.segment_s) + ": outside " +
                       range_text(kSegmentRange, "s"));
        return std::nullopt;
    }
    QString error;
    auto data =
        read_identify_data(request.recording, request.columns, request.base.plant.i_max, &error);
    if (!data) {
        errors->append(error);
        return std::nullopt;
    }
    IdentifyOutcome o;
    if (!request.validate.isEmpty()) {
        o.validation_data =
            read_identify_data(request.validate, request.columns, request.base.plant.i_max, &error);
        if (!o.validation_data) {
            errors->append("--validate " + error);
            return std::nullopt;
        }
    }
    ident::Options options;
    options.plant_kind = request.base.plant_model;
    options.base = request.base.plant;
    options.integrator = request.base.integrator;
    options.segment_s = request.segment_s;
    options.sigma = request.sigma;
    options.max_iterations = request.max_iterations;
    options.stop = stop;
    if (const int jobs = request.jobs; jobs > 1) {  // one job: the fit's own loop
        options.parallel = [jobs](std::size_t count, const std::function<void(std::size_t)>& work) {
            run_pool(count, jobs, nullptr, work);
        };
    }
    // The sensor delay is scanned: a fit per delay, the lowest χ² per residual kept.
    std::optional<ident::Result> best;
    double best_log_rms = 0.0;
    for (int d = 0; d <= plan->max_delay; ++d) {
        if (stop && stop->load()) break;
        if (static_cast<std::size_t>(d) >= data->rows()) break;
        const ident::Data shifted = delayed(*data, d);
        options.progress = [&progress, d](int iteration, double cost, int evaluations) {
            if (progress) progress({d, iteration, evaluations, cost});
        };
        try {
            ident::Result r = ident::fit(shifted, plan->unknowns, options);
            const IdentifyOutcome::DelayFit scanned{
                d, r.chi2 / static_cast<double>(std::max<std::size_t>(1, r.residuals)),
                mean_log_rms(r)};
            o.delay_scan.push_back(scanned);
            const bool better =
                !best || (r.stopped != "out_of_range" &&
                          (best->stopped == "out_of_range" || scanned.mean_log_rms < best_log_rms));
            if (better) {
                best = std::move(r);
                best_log_rms = scanned.mean_log_rms;
                o.delay_periods = d;
                o.data = shifted;
            }
        } catch (const std::invalid_argument& e) {
            errors->append(request.recording + ": " + QString::fromUtf8(e.what()));
            return std::nullopt;
        }
    }
    if (!best) {
        errors->append("identify: cancelled before the first fit");
        return std::nullopt;
    }
    o.fit = std::move(*best);
    o.fitted = request.base;
    o.fitted.plant = ident::apply(request.base.plant, o.fit.estimates);
    o.fitted.description =
        "fitted by hilbench identify to " + QFileInfo(request.recording).fileName().toStdString() +
        (request.base_name.isEmpty() ? std::string() : " from " + request.base_name.toStdString()) +
        " (" + o.fit.stopped + ")";
    if (o.validation_data && o.fit.stopped != "out_of_range") {
        try {
            o.validation =
                ident::validate(delayed(*o.validation_data, o.delay_periods), o.fitted.plant,
                                ident::offsets_of(o.fit.estimates), options);
        } catch (const std::invalid_argument& e) {
            errors->append("--validate " + request.validate + ": " + QString::fromUtf8(e.what()));
            return std::nullopt;
        }
    }
    o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    o.report_json = report_json(request, *plan, o);
    return o;
}

}  // namespace hil::app
