#pragma once

// Runs the real hilbench binary (HILBENCH_BINARY, set by CMake), or another program, and keeps
// what it said: the rt_ suites that test the command line as a user runs it.
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QString>
#include <QStringList>

struct ProcessResult {
    int exit_code = -1;  // -1: crashed or timed out
    bool timed_out = false;
    QString out;
    QString err;
};

inline ProcessResult run_program(const QString& program, const QStringList& args,
                                 int timeout_ms = 60'000) {
    QProcess process;
    process.start(program, args);
    ProcessResult r;
    if (!process.waitForFinished(timeout_ms)) {
        r.timed_out = true;
        process.kill();
        process.waitForFinished(5'000);
    }
    if (!r.timed_out && process.exitStatus() == QProcess::NormalExit)
        r.exit_code = process.exitCode();
    r.out = QString::fromUtf8(process.readAllStandardOutput());
    r.err = QString::fromUtf8(process.readAllStandardError());
    return r;
}

inline ProcessResult run_hilbench(const QStringList& args, int timeout_ms = 60'000) {
    return run_program(QStringLiteral(HILBENCH_BINARY), args, timeout_ms);
}

// The last line of `out` that is a JSON object, parsed; empty when there is none.
inline QJsonObject last_json_line(const QString& out) {
    const QStringList lines = out.split('\n', Qt::SkipEmptyParts);
    for (auto it = lines.crbegin(); it != lines.crend(); ++it) {
        if (it->startsWith('{')) return QJsonDocument::fromJson(it->toUtf8()).object();
    }
    return {};
}
