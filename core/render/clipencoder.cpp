// SPDX-License-Identifier: GPL-3.0-or-later
#include "clipencoder.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QRandomGenerator>
#include <QStandardPaths>
#include <QStringList>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace loco {

namespace {

// ffmpeg takes a frame within milliseconds unless it is stuck; a minute
// tells "stuck" from "busy machine" without hanging an export forever.
constexpr int kWriteTimeoutMs = 60'000;
constexpr int kStartTimeoutMs = 30'000;
// A long GIF is only encoded once its palette is known, at the very end.
constexpr qint64 kFinishTimeoutMs = 10 * 60'000;
constexpr int kPollMs = 100;
constexpr std::size_t kStderrKeep = 4096;
constexpr int kTailLines = 6;
constexpr int kMaxSize = 16384;

QString qpath(const std::string &path)
{
    return QString::fromStdString(path);
}

std::string fpsText(double fps)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", fps);
    return text;
}

// Whether this ffmpeg build has the encoder; Debian's has libx264, but a
// rebuilt or trimmed ffmpeg may not.
bool hasEncoder(const QString &ffmpeg, const QString &name)
{
    QProcess probe;
    probe.setStandardInputFile(QProcess::nullDevice());
    probe.start(ffmpeg, {QStringLiteral("-hide_banner"), QStringLiteral("-encoders")});
    if (!probe.waitForStarted(kStartTimeoutMs) || !probe.waitForFinished(kStartTimeoutMs))
        return false;
    const QByteArray out = probe.readAllStandardOutput();
    for (const QByteArray &line : out.split('\n')) {
        const QList<QByteArray> words = line.simplified().split(' ');
        if (words.size() >= 2 && words[1] == name.toLatin1())
            return true;
    }
    return false;
}

} // namespace

std::string ClipEncoder::ffmpegPath()
{
    return QStandardPaths::findExecutable(QStringLiteral("ffmpeg")).toStdString();
}

bool ClipEncoder::isAvailable()
{
    return !ffmpegPath().empty();
}

std::optional<ClipEncoder::Format> ClipEncoder::formatFor(const std::string &path)
{
    const QString suffix = QFileInfo(qpath(path)).suffix().toLower();
    if (suffix == QLatin1String("gif"))
        return Format::Gif;
    if (suffix == QLatin1String("mp4"))
        return Format::Mp4;
    return std::nullopt;
}

std::pair<int, int> ClipEncoder::outputSize(Format format, int width, int height)
{
    if (format == Format::Mp4)
        return {width + width % 2, height + height % 2};
    return {width, height};
}

std::string ClipEncoder::missingFfmpegMessage()
{
    return "ffmpeg not found: install Debian's ffmpeg to export clips";
}

ClipEncoder::ClipEncoder() = default;

ClipEncoder::~ClipEncoder()
{
    abort();
}

Error ClipEncoder::error(const std::string &message) const
{
    return Error{m_path, 0, 0, message};
}

Result<void> ClipEncoder::open(const std::string &path, int width, int height, double fps)
{
    abort();
    m_path = path;
    m_stderr.clear();
    m_frames = 0;
    const auto format = formatFor(path);
    if (!format)
        return error("unknown clip format: the file name must end in .gif or .mp4");
    if (width < 1 || height < 1 || width > kMaxSize || height > kMaxSize)
        return error("the clip size must be 1..16384 pixels each way");
    if (!(fps > 0 && fps <= 1000))
        return error("the frame rate must be above 0 and at most 1000 per second");
    const QString ffmpeg = QString::fromStdString(ffmpegPath());
    if (ffmpeg.isEmpty())
        return error(missingFfmpegMessage());

    const QFileInfo target(qpath(path));
    if (target.isDir())
        return error("is a directory");
    const QDir dir = target.absoluteDir();
    if (!dir.exists())
        return error("no such directory: " + dir.path().toStdString());
    // A hidden, unique name in the target's directory: the final rename then
    // never crosses file systems, and a crash leaves only a dot file behind.
    // Created here (not by ffmpeg) so "cannot write there" is reported
    // before any frame is rendered, with the mode a new file gets anyway.
    QString temporary;
    QString createError;
    for (int attempt = 0; attempt < 8 && temporary.isEmpty(); ++attempt) {
        const QString name = QStringLiteral(".%1.%2.part")
                                 .arg(target.fileName())
                                 .arg(QRandomGenerator::global()->generate(), 8, 16, QLatin1Char('0'));
        QFile file(dir.filePath(name));
        if (file.open(QIODevice::WriteOnly | QIODevice::NewOnly))
            temporary = file.fileName();
        else
            createError = file.errorString();
    }
    if (temporary.isEmpty())
        return error("cannot create a file in " + dir.path().toStdString() + ": " + createError.toStdString());

    const QString size = QStringLiteral("%1x%2").arg(width).arg(height);
    QStringList arguments{QStringLiteral("-hide_banner"), QStringLiteral("-nostats"),
                          QStringLiteral("-loglevel"), QStringLiteral("error"),
                          QStringLiteral("-f"), QStringLiteral("rawvideo"),
                          QStringLiteral("-pix_fmt"), QStringLiteral("rgba"),
                          QStringLiteral("-s"), size,
                          QStringLiteral("-r"), QString::fromStdString(fpsText(fps)),
                          QStringLiteral("-i"), QStringLiteral("-")};
    if (*format == Format::Gif) {
        // One palette for the whole clip, from every frame; no entry wasted
        // on transparency since the frames are opaque.
        arguments << QStringLiteral("-filter_complex")
                  << QStringLiteral("[0:v]split[a][b];[a]palettegen=reserve_transparent=0[p];[b][p]paletteuse")
                  << QStringLiteral("-loop") << QStringLiteral("0") << QStringLiteral("-f") << QStringLiteral("gif");
    } else {
        // yuv420p halves chroma both ways, so H.264 needs even sizes; pad
        // rather than scale so the picture is not resampled.
        arguments << QStringLiteral("-vf") << QStringLiteral("pad=ceil(iw/2)*2:ceil(ih/2)*2");
        if (hasEncoder(ffmpeg, QStringLiteral("libx264")))
            arguments << QStringLiteral("-c:v") << QStringLiteral("libx264") << QStringLiteral("-crf")
                      << QStringLiteral("20");
        else
            arguments << QStringLiteral("-c:v") << QStringLiteral("mpeg4") << QStringLiteral("-q:v")
                      << QStringLiteral("3");
        arguments << QStringLiteral("-pix_fmt") << QStringLiteral("yuv420p") << QStringLiteral("-movflags")
                  << QStringLiteral("+faststart") << QStringLiteral("-f") << QStringLiteral("mp4");
    }
    arguments << QStringLiteral("-y") << temporary;

    m_temporary = temporary.toStdString();
    m_format = *format;
    m_width = width;
    m_height = height;
    m_process = std::make_unique<QProcess>();
    m_process->setStandardOutputFile(QProcess::nullDevice());
    m_process->start(ffmpeg, arguments);
    if (!m_process->waitForStarted(kStartTimeoutMs)) {
        const std::string why = m_process->errorString().toStdString();
        abort();
        return error("cannot start ffmpeg: " + why);
    }
    return success();
}

Result<void> ClipEncoder::addFrame(std::span<const std::uint8_t> rgba)
{
    if (!m_process)
        return error("the clip is not open");
    const std::size_t bytes = static_cast<std::size_t>(m_width) * static_cast<std::size_t>(m_height) * 4u;
    if (rgba.size() != bytes) {
        abort();
        return error("a frame must have " + std::to_string(bytes) + " bytes, not " + std::to_string(rgba.size()));
    }
    const auto failure = [this](const std::string &what) {
        drainStderr();
        std::string message = what;
        if (m_process->state() == QProcess::NotRunning)
            message = "ffmpeg stopped (exit code " + std::to_string(m_process->exitCode()) + ")";
        const std::string tail = stderrTail();
        if (!tail.empty())
            message += ": " + tail;
        abort();
        return error(message);
    };
    if (m_process->write(reinterpret_cast<const char *>(rgba.data()), static_cast<qint64>(bytes))
        != static_cast<qint64>(bytes))
        return failure("cannot send a frame to ffmpeg");
    // Without an event loop nothing moves the buffer into the pipe but
    // these waits; each returns once some bytes went out.
    while (m_process->bytesToWrite() > 0) {
        if (!m_process->waitForBytesWritten(kWriteTimeoutMs))
            return failure("ffmpeg took no frame for a minute");
    }
    drainStderr();
    ++m_frames;
    return success();
}

Result<void> ClipEncoder::finish(const std::function<bool()> &stop)
{
    if (!m_process)
        return error("the clip is not open");
    if (m_frames == 0) {
        abort();
        return error("a clip needs at least one frame");
    }
    m_process->closeWriteChannel();
    QElapsedTimer clock;
    clock.start();
    while (m_process->state() != QProcess::NotRunning) {
        m_process->waitForFinished(kPollMs);
        drainStderr();
        if (stop && stop()) {
            abort();
            return error("cancelled");
        }
        if (clock.elapsed() > kFinishTimeoutMs) {
            abort();
            return error("ffmpeg did not finish within 10 minutes");
        }
    }
    drainStderr();
    if (m_process->exitStatus() != QProcess::NormalExit || m_process->exitCode() != 0) {
        std::string message = m_process->exitStatus() != QProcess::NormalExit
                                  ? std::string("ffmpeg crashed")
                                  : "ffmpeg failed (exit code " + std::to_string(m_process->exitCode()) + ")";
        const std::string tail = stderrTail();
        if (!tail.empty())
            message += ": " + tail;
        abort();
        return error(message);
    }
    const QString temporary = qpath(m_temporary);
    const QString target = qpath(m_path);
    if (QFileInfo(temporary).size() <= 0) {
        abort();
        return error("ffmpeg wrote an empty file");
    }
    // Replacing a file keeps its permissions, as QSaveFile does.
    if (QFileInfo::exists(target))
        QFile::setPermissions(temporary, QFile::permissions(target));
    // rename(2) replaces the target atomically; QFile::rename would refuse
    // an existing target.
    if (std::rename(QFile::encodeName(temporary).constData(), QFile::encodeName(target).constData()) != 0) {
        const std::string why = std::strerror(errno);
        abort();
        return error("cannot replace the file: " + why);
    }
    m_temporary.clear();
    m_process.reset();
    return success();
}

void ClipEncoder::abort()
{
    if (m_process) {
        if (m_process->state() != QProcess::NotRunning) {
            m_process->kill();
            m_process->waitForFinished(kStartTimeoutMs);
        }
        m_process.reset();
    }
    if (!m_temporary.empty()) {
        QFile::remove(qpath(m_temporary));
        m_temporary.clear();
    }
}

void ClipEncoder::drainStderr()
{
    if (!m_process)
        return;
    m_stderr += m_process->readAllStandardError().toStdString();
    if (m_stderr.size() > kStderrKeep)
        m_stderr.erase(0, m_stderr.size() - kStderrKeep);
}

std::string ClipEncoder::stderrTail()
{
    const QStringList lines =
        QString::fromStdString(m_stderr).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QStringList tail;
    for (qsizetype i = std::max<qsizetype>(0, lines.size() - kTailLines); i < lines.size(); ++i)
        tail << lines[i].trimmed();
    return tail.join(QStringLiteral(" / ")).toStdString();
}

} // namespace loco
