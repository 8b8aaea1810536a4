#pragma once

#include <sys/stat.h>

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>
#include <QThread>
#include <random>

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

    bool start(const QStringList& args) { return start(QStringLiteral(HILBENCH_BINARY), args); }
    // Another program that runs hilbench (e.g. `ip netns exec NAME hilbench ...`).
    bool start(const QString& program, const QStringList& args) {
        process_.start(program, args);
        return process_.waitForStarted(5000);
    }
    // Waits until stderr has said `needle` (kept for finish()); the text so far either way.
    QString wait_for_err(const QString& needle, int timeout_ms = 5000) {
        QDeadlineTimer deadline(timeout_ms);
        while (!err_.contains(needle) && !deadline.hasExpired() &&
               process_.state() != QProcess::NotRunning) {
            process_.waitForReadyRead(50);
            err_ += QString::fromUtf8(process_.readAllStandardError());
        }
        return err_;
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
                err_ + QString::fromUtf8(process_.readAllStandardError())};
    }

  private:
    QProcess process_;
    QString err_;
};

// This test process's link key: 32 random bytes in a file only its owner can read, as a user
// makes one (umask 077; head -c 32 /dev/urandom > FILE).
inline const QString& test_key_file() {
    static QTemporaryDir dir;
    static const QString path = [] {
        const QString file = dir.filePath("hil.key");
        QFile out(file);
        out.open(QIODevice::WriteOnly);
        std::random_device random;
        QByteArray key(32, '\0');
        for (char& b : key) b = static_cast<char>(random());
        out.write(key);
        out.close();
        ::chmod(file.toLocal8Bit().constData(), 0600);
        return file;
    }();
    return path;
}

// The key's bytes, for a test that crafts datagrams the nodes take as authentic.
inline QByteArray test_key() {
    QFile in(test_key_file());
    in.open(QIODevice::ReadOnly);
    return in.readAll();
}

// The summary line a node printed on stdout (an empty object if there is none).
inline QJsonObject summary_of(const CliResult& r) {
    const QStringList lines = r.out.split('\n', Qt::SkipEmptyParts);
    return lines.isEmpty() ? QJsonObject{}
                           : QJsonDocument::fromJson(lines.last().toUtf8()).object();
}

// The udp preset with the run's ports and the test's key file, plus more arguments.
inline QStringList node_args(const char* command, const NodePorts& ports,
                             const QStringList& more = {}) {
    QStringList args{command, ":/presets/paper_backstepping_2_udp.json",
                     "--set", QString("daq.plant_port=%1").arg(ports.plant),
                     "--set", QString("daq.controller_port=%1").arg(ports.controller),
                     "--set", "daq.key_file=" + test_key_file()};
    return args + more;
}

// One split run as a user starts it: the controller node first (it waits for the plant), the
// plant 200 ms later. `sets`: --set lines both nodes get (they read the same config);
// `plant_more`: arguments for the plant only (e.g. --csv FILE).
struct SplitRun {
    CliResult plant, controller;
    QJsonObject p, c;
};

inline SplitRun run_split(const QStringList& sets = {}, const QStringList& plant_more = {}) {
    SplitRun run;
    const NodePorts ports;
    NodeProcess controller, plant;
    QStringList more;
    for (const QString& s : sets) more << "--set" << s;
    controller.start(node_args("controller-node", ports, more));
    QThread::msleep(200);
    plant.start(node_args("plant-node", ports, more + plant_more));
    run.plant = plant.finish(30000);
    run.controller = controller.finish(10000);
    run.p = summary_of(run.plant);
    run.c = summary_of(run.controller);
    return run;
}
