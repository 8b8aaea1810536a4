#pragma once

#include <QByteArray>
#include <QString>
#include <QStringList>
#include <atomic>
#include <functional>
#include <optional>
#include <vector>

namespace hil::app {

// The one CSV reader: every CSV a command reads (a sweep's results and shards, a reference
// trajectory, a supply-pressure profile) is split by it, so one rule holds for all of them:
// - UTF-8 text; lines end in \n or \r\n;
// - a line whose first non-blank character is '#' is a comment, a blank line is skipped;
// - fields are separated by commas and may be quoted (RFC 4180: "a, ""b""" is a, "b"); a
//   quoted field ends on its own line;
// - no field holds a control character (NUL, a raw tab or escape, U+007F ...);
// - the caller's size limit, through the input gate (input_file.h).
// Every problem names the file and the line.
struct CsvRow {
    int line = 0;  // 1-based, in the file
    QStringList fields;
};

struct CsvText {
    QStringList comments;      // the comment lines, '#' and the blanks after it removed
    std::vector<CsvRow> rows;  // every other line, the header (if any) first
};

// Reads the rows one at a time: on_row gets each (the header first) and returns false, with
// *error set, to end the scan there; comment lines go to *comments (optional). For files too
// large to hold as fields (a recording). `stop` (optional) is polled every few thousand lines:
// once set the scan ends with *error "interrupted".
bool scan_csv(const QByteArray& bytes, const QString& name,
              const std::function<bool(const CsvRow&)>& on_row, QStringList* comments,
              QString* error, const std::atomic<bool>* stop = nullptr);
// Every row at once.
std::optional<CsvText> parse_csv(const QByteArray& bytes, const QString& name, QString* error,
                                 const std::atomic<bool>* stop = nullptr);
// One field as a number: C's syntax, '.' decimals whatever the locale, surrounding blanks
// allowed, nothing else ("nan" and "inf" parse: callers that need finite values check).
bool read_number(const QString& field, double& value);

std::optional<CsvText> read_csv_file(const QString& path, qint64 max_bytes, QString* error,
                                     const std::atomic<bool>* stop = nullptr);

}  // namespace hil::app
