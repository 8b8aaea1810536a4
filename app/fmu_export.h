#pragma once

#include <QByteArray>
#include <QString>

#include "app/run_config.h"

// The exported joint FMU's text files (docs/fmi.md): its modelDescription.xml, the start values
// its binary reads from resources/, and documentation/index.html. The binary is built by
// fmi/CMakeLists.txt and compiled into hilbench as ":/fmi/hilbench_joint.so".
namespace hil::app {

inline constexpr char kJointModelIdentifier[] = "hilbench_joint";

struct JointFmuFiles {
    QString guid;
    QByteArray model_description, start_values, documentation;
};

// The files for `config` (its plant model, parameters, T / n_sub); the GUID is a hash of the
// model, its values and the version, so two exports of one config agree.
JointFmuFiles joint_fmu_files(const RunConfig& config);

// The whole FMU for `config` written as a zip at `zip_path` (a scratch file: callers that write
// a user's file pass it on through the checked writer). Empty on success, else what failed.
QString write_joint_fmu(const RunConfig& config, const QString& zip_path, QString* guid = nullptr);

}  // namespace hil::app
