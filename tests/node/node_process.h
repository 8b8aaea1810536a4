#pragma once

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QString>
#include <QStringList>

#include "cli_runner.h"
#include "free_ports.h"

// One hilbench node running as its own process, as a user starts it. HILBENCH_BINARY comes
// from the build (cli_runner.h's convention).
class NodeProcess {
  public:
    NodeProcess() = default;
    NodeProcess(const NodeProcess&) = delete;
    NodeProcess& operator=(const NodeProcess&) = delete;
    ~NodeProcess() {
        if (process_.state() != QProcess::NotRunning) {
            process_.kill();
            process_.waitForFinished(5000);
        }
    }

    bool start(const QStringList& args) {
        process_.start(QStringLiteral(HILBENCH_BINARY), args);
        return process_.waitForStarted(5000);
    }
    qint64 pid() const { return process_.processId(); }
    void terminate() { process_.terminate(); }  // SIGTERM
    void kill() { process_.kill(); }            // SIGKILL

    // Waits for the end and keeps what it said (exit_code −1 if it did not exit normally).
    CliResult finish(int timeout_ms = 30000) {
        process_.waitForFinished(timeout_ms);
        return {process_.exitStatus() == QProcess::NormalExit &&
                        process_.state() == QProcess::NotRunning
                    ? process_.exitCode()
                    : -1,
                QString::fromUtf8(process_.readAllStandardOutput()),
                QString::fromUtf8(process_.readAllStandardError())};
    }

  private:
    QProcess process_;
};

// The summary line a node printed on stdout (an empty object if there is none).
inline QJsonObject summary_of(const CliResult& r) {
    const QStringList lines = r.out.split('\n', Qt::SkipEmptyParts);
    return lines.isEmpty() ? QJsonObject{}
                           : QJsonDocument::fromJson(lines.last().toUtf8()).object();
}

// The udp preset with the run's ports, plus more arguments.
inline QStringList node_args(const char* command, const NodePorts& ports,
                             const QStringList& more = {}) {
    QStringList args{command, ":/presets/paper_backstepping_2_udp.json",
                     "--set", QString("daq.plant_port=%1").arg(ports.plant),
                     "--set", QString("daq.controller_port=%1").arg(ports.controller)};
    return args + more;
}
