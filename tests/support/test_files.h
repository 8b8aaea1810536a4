#pragma once

// Small files the CLI suites write and read back: a SPEC or config, a sweep's results CSV.
#include <sys/stat.h>

#include <QFile>
#include <QList>
#include <QString>
#include <QStringList>

inline QString write_file(const QString& path, const QByteArray& text) {
    QFile file(path);
    if (file.open(QIODevice::WriteOnly)) file.write(text);
    return path;
}

// A FIFO (named pipe) at path, replacing whatever is there: an input that would block a reader.
inline QString make_fifo(const QString& path) {
    QFile::remove(path);
    if (mkfifo(QFile::encodeName(path).constData(), 0600) != 0)
        qFatal("mkfifo %s failed", qPrintable(path));
    return path;
}

// The whole file, or empty when it cannot be read.
inline QByteArray file_bytes(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

struct Csv {
    QStringList comments;
    QStringList header;
    QList<QStringList> rows;
    // The values of one column, as numbers (0 where a cell is not one).
    QList<double> column(const QString& name) const {
        QList<double> values;
        const qsizetype c = header.indexOf(name);
        for (const QStringList& row : rows) values.append(c >= 0 ? row.value(c).toDouble() : 0.0);
        return values;
    }
};

// Comment lines (#), the header, then the rows; fields hold no commas in these tests.
inline Csv read_csv(const QString& path) {
    Csv csv;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return csv;
    for (const QString& line : QString::fromUtf8(file.readAll()).split('\n', Qt::SkipEmptyParts)) {
        if (line.startsWith('#'))
            csv.comments.append(line);
        else if (csv.header.isEmpty())
            csv.header = line.split(',');
        else
            csv.rows.append(line.split(','));
    }
    return csv;
}
