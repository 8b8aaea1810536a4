#include "output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QFile>
#include <QFileInfo>
#include <cerrno>
#include <cstring>

#include "exit_status.h"

namespace hil::app {

namespace {

constexpr qsizetype kBufferBytes = 64 * 1024;

QString errno_text(int error_number) { return QString::fromLocal8Bit(std::strerror(error_number)); }

}  // namespace

OutputFile::~OutputFile() {
    if (fd_ >= 0 && owns_fd_) ::close(fd_);
    if (!temp_path_.isEmpty()) ::unlink(temp_path_.constData());
}

bool OutputFile::fail(int error_number, const QString& what) {
    if (error_.isEmpty())
        error_ = QString("%1: %2: %3 (%4 bytes written)")
                     .arg(path_, what, errno_text(error_number))
                     .arg(written_);
    return false;
}

bool OutputFile::open(const QString& path, Mode mode) {
    path_ = path.isEmpty() || path == "-" ? QString("stdout") : path;
    if (path.isEmpty() || path == "-") {
        fd_ = STDOUT_FILENO;
        return true;
    }
    native_path_ = QFile::encodeName(path);
    struct stat info {};
    const bool exists = ::stat(native_path_.constData(), &info) == 0;
    if (exists && S_ISDIR(info.st_mode)) {
        refused_ = true;
        error_ = path + ": is a directory, expected a file name";
        return false;
    }
    const QString folder = QFileInfo(path).absolutePath();
    if (!exists && !QFileInfo(folder).isDir()) {
        refused_ = true;
        error_ = path + ": the folder " + folder + " does not exist";
        return false;
    }
    owns_fd_ = true;
    if (mode == Mode::Whole && (!exists || S_ISREG(info.st_mode))) {
        temp_path_ = native_path_ + ".partial-XXXXXX";
        fd_ = ::mkstemp(temp_path_.data());
        if (fd_ < 0) {
            temp_path_.clear();
            return fail(errno, "cannot create a file beside it");
        }
        // mkstemp makes it 0600: give it the old file's mode, or what open(2) would give.
        const mode_t mask = ::umask(0);
        ::umask(mask);
        ::fchmod(fd_, exists ? (info.st_mode & 07777) : (0666 & ~mask));
        return true;
    }
    // O_NONBLOCK only for the open: a FIFO without a reader is refused at once (ENXIO).
    fd_ = ::open(native_path_.constData(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NONBLOCK,
                 0644);
    if (fd_ < 0) return fail(errno, "cannot write");
    ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
    return true;
}

bool OutputFile::write_through(const char* data, std::size_t size) {
    while (size > 0) {
        const ssize_t n = ::write(fd_, data, size);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) return fail(errno, "writing failed");
        if (n == 0) return fail(EIO, "writing failed");
        written_ += static_cast<std::uint64_t>(n);
        data += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

bool OutputFile::write(const char* data, std::size_t size) {
    if (fd_ < 0 || failed()) return false;
    if (buffer_.size() + qsizetype(size) > kBufferBytes && !flush()) return false;
    if (qsizetype(size) >= kBufferBytes) {  // too big to buffer: through flush's bookkeeping
        buffer_.append(data, qsizetype(size));
        return flush();
    }
    buffer_.append(data, qsizetype(size));
    return true;
}

bool OutputFile::flush() {
    if (fd_ < 0 || failed()) return false;
    const bool ok = write_through(buffer_.constData(), std::size_t(buffer_.size()));
    buffer_.clear();
    if (ok) {
        record_end_on_disk_ = record_end_;
        records_on_disk_ = records_;
    } else if (owns_fd_ && temp_path_.isEmpty() && written_ > record_end_on_disk_) {
        struct stat info {};
        // Only a regular file can be cut; what a device or pipe took is gone either way.
        if (::fstat(fd_, &info) == 0 && S_ISREG(info.st_mode) &&
            ::ftruncate(fd_, off_t(record_end_on_disk_)) == 0)
            written_ = record_end_on_disk_;
    }
    return ok;
}

bool OutputFile::commit() {
    if (fd_ < 0) return false;
    bool ok = flush();
    // A regular file's bytes must be on the disk before it replaces the old one (ext4's
    // delayed allocation can otherwise leave an empty file after a crash).
    if (ok && !temp_path_.isEmpty() && ::fsync(fd_) != 0) ok = fail(errno, "writing failed");
    if (owns_fd_ && ::close(fd_) != 0 && ok) ok = fail(errno, "closing failed");
    fd_ = -1;
    if (ok && !temp_path_.isEmpty()) {
        if (::rename(temp_path_.constData(), native_path_.constData()) != 0)
            ok = fail(errno, "cannot replace it");
        else
            temp_path_.clear();
    }
    return ok;
}

int write_whole_file(const QString& path, const QByteArray& bytes, QString* error) {
    OutputFile file;
    if (file.open(path, OutputFile::Mode::Whole) && file.write(bytes) && file.commit())
        return kExitOk;
    *error = file.error();
    return file.path_refused() ? kExitBadInput : kExitFailure;
}

bool is_figure_path(const QString& path) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix == "png" || suffix == "pdf";
}

}  // namespace hil::app
