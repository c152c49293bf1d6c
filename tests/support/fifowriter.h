// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A real FIFO (mkfifo) fed by a writer thread, for tests of programs that
// read a file: the reader sees a pipe, not a regular file. Every wait is
// bounded: a reader that never opens the FIFO (a program that refused
// before reading) leaves the writer to give up at its deadline, and a
// reader that closes early ends the writer with EPIPE instead of a signal.
#include <QByteArray>
#include <QString>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <pthread.h>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace loco::testsupport {

class FifoWriter
{
public:
    // Makes the FIFO at `path` and writes `content` into it once a reader
    // opens it; with `endless`, writes `content` again and again until the
    // reader closes it (or the deadline passes).
    FifoWriter(const QString &path, QByteArray content, bool endless = false,
               std::chrono::milliseconds deadline = std::chrono::seconds(60))
        : m_path(path.toLocal8Bit())
    {
        m_made = ::mkfifo(m_path.constData(), 0600) == 0;
        if (m_made)
            m_thread = std::thread([this, content = std::move(content), endless, deadline] { feed(content, endless, deadline); });
    }
    ~FifoWriter()
    {
        m_stop = true;
        if (m_thread.joinable())
            m_thread.join();
        ::unlink(m_path.constData());
    }
    FifoWriter(const FifoWriter &) = delete;
    FifoWriter &operator=(const FifoWriter &) = delete;

    bool made() const { return m_made; }
    // A reader opened the FIFO (the program got as far as reading it).
    bool opened() const { return m_opened; }
    // What went into the FIFO. Call it once the reader is done: it stops the
    // writer and waits for it, so the last write is counted (the reader can
    // have the bytes before the writer has added them up).
    long long written()
    {
        m_stop = true;
        if (m_thread.joinable())
            m_thread.join();
        return m_written;
    }

private:
    void feed(const QByteArray &content, bool endless, std::chrono::milliseconds deadline)
    {
        // A reader that stops early ends the write with EPIPE: SIGPIPE is
        // blocked in this thread only, so neither the test nor the programs
        // it starts change how they handle it.
        sigset_t pipe;
        sigemptyset(&pipe);
        sigaddset(&pipe, SIGPIPE);
        pthread_sigmask(SIG_BLOCK, &pipe, nullptr);
        const auto end = std::chrono::steady_clock::now() + deadline;
        int fd = -1;
        // Non-blocking open fails with ENXIO until a reader has the FIFO open.
        while (fd < 0 && !m_stop && std::chrono::steady_clock::now() < end) {
            fd = ::open(m_path.constData(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
            if (fd < 0)
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        if (fd < 0)
            return;
        m_opened = true;
        ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK); // then write as any writer does
        do {
            for (qsizetype at = 0; at < content.size();) {
                const ssize_t n = ::write(fd, content.constData() + at, static_cast<size_t>(content.size() - at));
                if (n < 0 && errno == EINTR)
                    continue;
                if (n <= 0) {
                    ::close(fd);
                    return; // EPIPE: the reader is done
                }
                at += n;
                m_written += n;
            }
        } while (endless && !m_stop && std::chrono::steady_clock::now() < end);
        ::close(fd);
    }

    QByteArray m_path;
    bool m_made = false;
    std::atomic<bool> m_opened{false};
    std::atomic<bool> m_stop{false};
    std::atomic<long long> m_written{0};
    std::thread m_thread;
};

} // namespace loco::testsupport
