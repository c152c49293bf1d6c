// SPDX-License-Identifier: GPL-3.0-or-later
#include "boundedfile.h"

#include <QFile>

#include <cerrno>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace loco {

namespace {

// Closes the descriptor on every way out.
class Descriptor
{
public:
    explicit Descriptor(int fd) : m_fd(fd) {}
    ~Descriptor()
    {
        if (m_fd >= 0)
            ::close(m_fd);
    }
    Descriptor(const Descriptor &) = delete;
    Descriptor &operator=(const Descriptor &) = delete;
    int get() const { return m_fd; }

private:
    int m_fd;
};

// strerror()'s text without its shared buffer (threads may read files).
std::string reason(int error)
{
    return std::error_code(error, std::generic_category()).message();
}

// Reads `native` (the path as the system spells it); messages name `path`.
Result<QByteArray> readBounded(const QByteArray &native, const std::string &path, const FileKind &kind)
{
    auto failure = [&](std::string message) { return Error{path, 0, 0, std::move(message)}; };
    const auto tooLarge = [&] {
        return failure("file is larger than the " + fileLimitText(kind.limit) + " limit for " + kind.plural);
    };

    // O_NONBLOCK is not used: a FIFO is read as its writer writes it.
    int fd = -1;
    do
        fd = ::open(native.constData(), O_RDONLY | O_CLOEXEC | O_NOCTTY);
    while (fd < 0 && errno == EINTR);
    if (fd < 0) {
        const int error = errno;
        if (error == ENOENT)
            return failure("cannot open: no such file");
        return failure("cannot open: " + reason(error));
    }
    const Descriptor file(fd);
    struct stat info = {};
    if (::fstat(fd, &info) != 0)
        return failure("cannot read: " + reason(errno));
    if (S_ISDIR(info.st_mode))
        return failure(std::string("cannot open: is a directory, expected ") + kind.expected);
    if (S_ISREG(info.st_mode) && info.st_size > kind.limit)
        return tooLarge();

    // Streams (FIFOs, pipes, devices) have no size: read until the end or
    // one byte past the limit, whichever comes first.
    QByteArray bytes;
    const std::int64_t expected = S_ISREG(info.st_mode) ? static_cast<std::int64_t>(info.st_size) : 0;
    bytes.resize(static_cast<qsizetype>(std::min<std::int64_t>(std::max<std::int64_t>(expected + 1, 64 * files::kKiB),
                                                               kind.limit + 1)));
    std::int64_t filled = 0;
    for (;;) {
        if (filled == static_cast<std::int64_t>(bytes.size())) {
            const std::int64_t grown = std::min<std::int64_t>(2 * filled, kind.limit + 1);
            bytes.resize(static_cast<qsizetype>(grown));
        }
        const auto room = static_cast<std::size_t>(bytes.size() - filled);
        const ssize_t got = ::read(fd, bytes.data() + filled, room);
        if (got < 0) {
            if (errno == EINTR)
                continue;
            return failure("cannot read: " + reason(errno));
        }
        if (got == 0)
            break;
        filled += got;
        if (filled > kind.limit)
            return tooLarge();
    }
    bytes.truncate(static_cast<qsizetype>(filled));
    return bytes;
}

} // namespace

std::string fileLimitText(std::int64_t bytes)
{
    if (bytes > files::kMiB && bytes % files::kMiB == 0)
        return std::to_string(bytes / files::kMiB) + " MiB";
    if (bytes % files::kKiB == 0)
        return std::to_string(bytes / files::kKiB) + " KiB";
    return std::to_string(bytes) + " bytes";
}

Result<QByteArray> readBoundedFile(const QString &path, const FileKind &kind)
{
    return readBounded(QFile::encodeName(path), path.toStdString(), kind);
}

Result<void> checkBoundedFile(const QString &path, const FileKind &kind)
{
    struct stat info = {};
    if (::stat(QFile::encodeName(path).constData(), &info) != 0) {
        const int error = errno;
        return Error{path.toStdString(), 0, 0,
                     error == ENOENT ? std::string("cannot open: no such file") : "cannot open: " + reason(error)};
    }
    if (S_ISDIR(info.st_mode))
        return Error{path.toStdString(), 0, 0, std::string("cannot open: is a directory, expected ") + kind.expected};
    if (S_ISREG(info.st_mode) && info.st_size > kind.limit)
        return Error{path.toStdString(), 0, 0,
                     "file is larger than the " + fileLimitText(kind.limit) + " limit for " + kind.plural};
    return success();
}

Result<QByteArray> readBoundedFile(const std::string &path, const FileKind &kind)
{
    return readBoundedFile(QString::fromStdString(path), kind);
}

} // namespace loco
