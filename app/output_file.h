#pragma once

#include <QByteArray>
#include <QString>
#include <cstdint>

namespace hil::app {

// The one checked writer: every file a command writes (results, tuned or saved configs,
// figures, merged tables) goes through it, so every failure is seen and said the same way.
//
// Whole: the bytes go to a temporary file beside PATH, renamed into place by commit(), so PATH
// is the old file or the whole new one, never half of it. Stream: the bytes go to PATH as they
// come (a sweep's rows), so a run cut short leaves the prefix that was written. Either way a
// PATH that exists and is not a regular file (/dev/null, /dev/stdout, a FIFO, /dev/full) is
// written in place: a rename would replace the device by a file.
//
// Every write(2) and the close are checked. On the first failure the errno is kept and later
// writes are refused; error() says "PATH: what (N bytes written)". A path that is wrong in
// itself (a directory, a folder that does not exist, an empty name) is bad input:
// path_refused() tells it from a failure of the disk.
class OutputFile {
  public:
    enum class Mode { Whole, Stream };

    OutputFile() = default;
    ~OutputFile();  // an uncommitted Whole file's temporary is removed: PATH is left as it was
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    // "" (or "-") is stdout, in Stream mode.
    bool open(const QString& path, Mode mode);
    bool write(const char* data, std::size_t size);
    bool write(const QByteArray& bytes) { return write(bytes.constData(), bytes.size()); }
    bool flush();  // what is buffered to the kernel now (Stream: a row is on disk when said)
    // Stream mode: the bytes so far end a whole record (a row). If a later write fails, a
    // regular file is cut back to the last record that reached the disk whole, so it never
    // ends in half a row.
    void end_record() {
        record_end_ = written_ + std::uint64_t(buffer_.size());
        ++records_;
    }
    // Records (end_record calls) whose bytes are all on the disk.
    std::uint64_t records_on_disk() const { return records_on_disk_; }
    // Flushes, closes (and for Whole renames into place). False if anything failed.
    bool commit();

    bool failed() const { return !error_.isEmpty(); }
    bool path_refused() const { return refused_; }
    QString error() const { return error_; }
    std::uint64_t bytes_written() const { return written_; }
    QString path() const { return path_; }

  private:
    bool fail(int error_number, const QString& what);
    bool write_through(const char* data, std::size_t size);

    QString path_;
    QByteArray native_path_;
    QByteArray temp_path_;  // Whole mode on a regular file: where the bytes go first
    int fd_ = -1;
    bool owns_fd_ = false;
    bool refused_ = false;
    QByteArray buffer_;
    std::uint64_t written_ = 0;
    std::uint64_t record_end_ = 0;          // where the last whole record ends in the stream
    std::uint64_t record_end_on_disk_ = 0;  // the same, for records the kernel took whole
    std::uint64_t records_ = 0, records_on_disk_ = 0;
    QString error_;
};

// A whole file at once through OutputFile (Mode::Whole). Returns 0 on success, else the exit
// status to give (2: the path is refused, 1: writing failed) with *error in words.
int write_whole_file(const QString& path, const QByteArray& bytes, QString* error);

// Whether `path` names a figure the plots write: it ends in .png or .pdf, in either case.
bool is_figure_path(const QString& path);

}  // namespace hil::app
