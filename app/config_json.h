#pragma once

#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <optional>

#include "app/run_config.h"

namespace hil::app {

// JSON ↔ RunConfig. The key paths are the ones `--set` takes (docs/config.md).
// `base_dir` resolves a reference trajectory file given relative to the config.
std::optional<RunConfig> parse_config(const QJsonObject& json, const QString& base_dir,
                                      class ConfigErrors& errors);
QJsonObject config_to_json(const RunConfig& config);

// Reads a config file (or a built-in preset ":/presets/NAME.json"), applies `--set` lines,
// validates everything. On failure returns nullopt and fills `errors` with one line per
// problem, each naming the file (or --set), the key path, the value and what is allowed.
std::optional<RunConfig> load_config(const QString& path, const QStringList& set_lines,
                                     QStringList* errors);
// The same on a config's bytes already read; `path` names it in messages, `base_dir` resolves
// a trajectory file.
std::optional<RunConfig> parse_config_text(const QByteArray& bytes, const QString& path,
                                           const QStringList& set_lines, const QString& base_dir,
                                           QStringList* errors);
// Through the checked writer (output_file.h), whole or not at all; *status (if given) is the
// exit status to give: 0, 1 (writing failed) or 2 (the path is refused, e.g. a directory).
// A config read and checked as JSON once, to be completed by many sets of `--set` lines (a
// sweep's points, a tuner's evaluations): with(lines) gives what load_config(path, lines)
// gives, without reading and parsing the file again.
class ConfigTemplate {
  public:
    static std::optional<ConfigTemplate> load(const QString& path, QStringList* errors);
    static std::optional<ConfigTemplate> from_text(const QByteArray& bytes, const QString& path,
                                                   const QString& base_dir, QStringList* errors);
    // `sources` (optional, one per line) is what each line is called in messages, where the
    // user typed it (a sweep spec's key); by default "--set LINE".
    std::optional<RunConfig> with(const QStringList& set_lines, QStringList* errors,
                                  const QStringList* sources = nullptr) const;
    const QString& path() const { return path_; }
    // This thread's own deep copy: Qt's JSON shares its nodes through atomic reference counts,
    // and threads reading one shared copy millions of times spend their time passing those
    // counts' cache lines between cores.
    const ConfigTemplate& for_this_thread() const;

    ConfigTemplate() = default;  // empty, until assigned one that was loaded

  private:
    ConfigTemplate(QString path, QString base_dir, QJsonObject json);

    QString path_, base_dir_;
    QJsonObject json_;
    std::uint64_t id_ = 0;  // the same for every copy of one load
};

bool save_config(const RunConfig& config, const QString& path, QString* error,
                 int* status = nullptr);

// The built-in presets (resources/presets), by name without ".json".
QStringList preset_names();
QString preset_path(const QString& name);
// A CONFIG argument as a command takes it: a file, or a built-in preset by its name
// ("paper_pid"); a file of that name wins.
QString config_argument(const QString& arg);

}  // namespace hil::app
