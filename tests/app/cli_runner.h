#pragma once

#include <QProcess>
#include <QString>
#include <QStringList>

// Runs the real hilbench binary, as a user would, and keeps what it said.
struct CliResult {
    int exit_code = -1;
    QString out;
    QString err;
};

inline CliResult run_hilbench(const QStringList& args, const QString& working_dir = {}) {
    QProcess process;
    if (!working_dir.isEmpty()) process.setWorkingDirectory(working_dir);
    process.start(QStringLiteral(HILBENCH_BINARY), args);
    process.waitForFinished(120000);
    return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1,
            QString::fromUtf8(process.readAllStandardOutput()),
            QString::fromUtf8(process.readAllStandardError())};
}
