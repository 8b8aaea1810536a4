#pragma once

#include <QByteArray>
#include <QString>
#include <optional>

namespace hil::app {

// Largest file the program reads, per kind (docs/cli.md has the table). A config is a few kB; a
// sweep spec a few hundred bytes (a grid written out value by value over 1e5 values is about
// 2 MiB); a trajectory of one day at 1 kHz in CSV is about 2 GB, far past any use, so 64 MiB;
// a run's recording at 1 kHz is about 200 kB a second (1 GiB: over an hour); a sweep's results
// about 400 bytes a point (1 GiB: 2.5 M points); a key is 32 bytes.
inline constexpr qint64 kMaxConfigBytes = 1 << 20;
inline constexpr qint64 kMaxSpecBytes = 4 << 20;
inline constexpr qint64 kMaxTrajectoryBytes = 64 << 20;
inline constexpr qint64 kMaxRecordingBytes = qint64(1) << 30;
inline constexpr qint64 kMaxResultsBytes = qint64(1) << 30;
inline constexpr qint64 kMaxKeyBytes = 4096;

// Reads a whole input file (a config, a trajectory CSV, a key file) or a built-in resource
// (":/..."). Refuses, with *error naming the path, anything that is not a regular file (a FIFO
// with no writer would block forever, /dev/zero never ends) and anything above max_bytes; opens
// without blocking, so the check itself cannot hang.
std::optional<QByteArray> read_input_file(const QString& path, qint64 max_bytes, QString* error);

}  // namespace hil::app
