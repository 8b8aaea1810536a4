#include "config_replay.h"

#include <QDir>

#include "core/controllers/replay.h"
#include "recording_file.h"

namespace hil::app {

using namespace Qt::StringLiterals;

void read_replay(ObjectReader& controller, RunConfig& c, const QString& base_dir) {
    const QJsonObject object = controller.object(u"replay"_s);
    ObjectReader r(object, controller.path_of("replay"), controller.errors());
    const QString path = r.string(u"path"_s, QString::fromStdString(c.replay.path));
    const QString column = r.string(u"column"_s, QString::fromStdString(c.replay.column));
    r.finish("a replay");
    c.replay.path = path.toStdString();
    c.replay.column = column.toStdString();
    c.replay.track.reset();
    if (path.isEmpty()) {
        controller.errors().add(r.path_of("path"),
                                "a replay controller needs \"path\": the CSV of a recording "
                                "with t_s and a u_A column (docs/identify.md)");
        return;
    }
    QString error;
    const auto rec = read_recording(QDir(base_dir).filePath(path), {{column, true}}, {}, &error);
    if (!rec) {
        controller.errors().add(r.path_of("path"), error);
        return;
    }
    if (const QString beyond =
            current_beyond(*rec, 0, column, c.plant.i_max, "plant.parameters.i_max");
        !beyond.isEmpty()) {
        controller.errors().add(r.path_of("column"), beyond);
        return;
    }
    auto track = std::make_shared<ReplayTrack>();
    track->u_a = rec->values[0];
    track->dt_s = rec->dt_s;
    c.replay.track = std::move(track);
    c.replay.last_line = rec->lines.back();
}

void check_replay_covers(const RunConfig& c, ConfigErrors& errors) {
    if (!controller_info(c.controller).uses_replay || !c.replay.track) return;
    const ReplayTrack& track = *c.replay.track;
    // The run's last period starts at (N − 1)·T and must lie inside the recording's rows.
    const double last_start = (static_cast<double>(period_count(c)) - 1.0) * c.control_period_s;
    if (last_start >= track.covered_s() - 1e-9 * track.dt_s) {
        errors.add("controller.replay.path",
                   QString("%1 covers %2 s (%3 rows at %4 s; its last row is line %5), shorter "
                           "than the run's simulation.duration_s = %6 s: shorten the run or "
                           "record longer")
                       .arg(QString::fromStdString(c.replay.path), number_text(track.covered_s()))
                       .arg(track.u_a.size())
                       .arg(number_text(track.dt_s))
                       .arg(c.replay.last_line)
                       .arg(number_text(c.duration_s)));
    }
}

QJsonObject replay_json(const ReplayConfig& replay) {
    return {{"path", QString::fromStdString(replay.path)},
            {"column", QString::fromStdString(replay.column)}};
}

}  // namespace hil::app
