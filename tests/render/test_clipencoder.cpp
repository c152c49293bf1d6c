// SPDX-License-Identifier: GPL-3.0-or-later
// ClipEncoder and `loco render --clip` with the real ffmpeg: files are read
// back with ffprobe, failures must leave no file behind.
#include "../support/resultsupport.h"
#include "cpg/cpg.h"
#include "cpg/travellingwave.h"
#include "gait/gait.h"
#include "organism/gridfile.h"
#include "render/camera.h"
#include "render/clipencoder.h"
#include "render/offscreenrenderer.h"
#include "sim/simulator.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QProcessEnvironment>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <thread>
#include <unistd.h>

using namespace loco;
using loco::testsupport::succeeded;

namespace {

const QString kSourceDir = QStringLiteral(LOCO_SOURCE_DIR);

#define SKIP_WITHOUT_FFMPEG()                                                \
    do {                                                                     \
        if (!ClipEncoder::isAvailable())                                     \
            GTEST_SKIP() << "ffmpeg is not installed";                       \
    } while (0)

struct Probe
{
    int frames = -1;
    int width = 0;
    int height = 0;
    QString codec;
    QString pixelFormat;
};

// What ffprobe reads back from the file: decoded frame count and size.
Probe probe(const QString &path)
{
    Probe p;
    QProcess ffprobe;
    ffprobe.start(QStandardPaths::findExecutable(QStringLiteral("ffprobe")),
                  {QStringLiteral("-v"), QStringLiteral("error"), QStringLiteral("-count_frames"),
                   QStringLiteral("-select_streams"), QStringLiteral("v:0"), QStringLiteral("-show_entries"),
                   QStringLiteral("stream=codec_name,width,height,pix_fmt,nb_read_frames"), QStringLiteral("-of"),
                   QStringLiteral("default=noprint_wrappers=1"), path});
    if (!ffprobe.waitForFinished(60000) || ffprobe.exitCode() != 0) {
        ADD_FAILURE() << "ffprobe failed on " << path.toStdString() << ": "
                      << ffprobe.readAllStandardError().toStdString();
        return p;
    }
    for (const QString &line : QString::fromUtf8(ffprobe.readAllStandardOutput()).split(QLatin1Char('\n'))) {
        const QString key = line.section(QLatin1Char('='), 0, 0);
        const QString value = line.section(QLatin1Char('='), 1).trimmed();
        if (key == QLatin1String("nb_read_frames"))
            p.frames = value.toInt();
        else if (key == QLatin1String("width"))
            p.width = value.toInt();
        else if (key == QLatin1String("height"))
            p.height = value.toInt();
        else if (key == QLatin1String("codec_name"))
            p.codec = value;
        else if (key == QLatin1String("pix_fmt"))
            p.pixelFormat = value;
    }
    return p;
}

QByteArray head(const QString &path, int bytes)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return file.read(bytes);
}

// Files in `dir` other than the ones expected: leftovers of a failed export.
QStringList entries(const QString &dir)
{
    return QDir(dir).entryList(QDir::Files | QDir::Hidden | QDir::System, QDir::Name);
}

// snake5 walking the thesis's travelling wave, rendered with a following
// camera into `encoder`: returns the frames fed.
int renderWave(ClipEncoder &encoder, int width, int height, double fps, double seconds)
{
    const GridParseResult parsed = loadGridFile((kSourceDir + QStringLiteral("/robots/snake5.grid")).toStdString());
    EXPECT_TRUE(parsed.ok());
    const Organism &organism = parsed.organism;
    const Gait gait = gaitFor(organism, CpgKind::Sine,
                              travellingWave(organism.moduleCount(), -3.0, std::numbers::pi / 5, 0.2));
    const Simulator simulator(organism, gait.config, gait.failures);
    auto cpg = makeCpg(gait.kind, organism.moduleCount(), gait.parameters);
    OffscreenRenderer renderer(width, height);
    EXPECT_TRUE(renderer.isValid()) << renderer.lastError();
    SimOptions options;
    options.duration = seconds;
    options.observeEvery = std::max(1, static_cast<int>(std::lround(1.0 / (fps * gait.config.dt))));
    int frames = 0;
    Camera camera;
    options.observer = [&](const WorldSnapshot &snapshot) {
        if (frames == 0)
            camera = Camera::framing(snapshot, double(width) / height);
        else
            camera.follow(snapshot);
        if (!renderer.render(snapshot, camera)) {
            ADD_FAILURE() << renderer.lastError();
            return false;
        }
        if (auto added = encoder.addFrame(renderer.rgba()); !added) {
            ADD_FAILURE() << added.error().toString();
            return false;
        }
        ++frames;
        return true;
    };
    simulator.run(*cpg, options);
    return frames;
}

// A flat grey frame: for tests about files, not pictures.
std::vector<std::uint8_t> greyFrame(int width, int height, std::uint8_t level)
{
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width) * height * 4, level);
    for (std::size_t i = 3; i < rgba.size(); i += 4)
        rgba[i] = 255;
    return rgba;
}

} // namespace

TEST(ClipEncoder, FormatFollowsTheExtension)
{
    EXPECT_EQ(ClipEncoder::formatFor("a/b/walk.gif"), ClipEncoder::Format::Gif);
    EXPECT_EQ(ClipEncoder::formatFor("walk.GIF"), ClipEncoder::Format::Gif);
    EXPECT_EQ(ClipEncoder::formatFor("walk.mp4"), ClipEncoder::Format::Mp4);
    EXPECT_FALSE(ClipEncoder::formatFor("walk.avi"));
    EXPECT_FALSE(ClipEncoder::formatFor("walk"));
    EXPECT_EQ(ClipEncoder::outputSize(ClipEncoder::Format::Mp4, 161, 121), std::make_pair(162, 122));
    EXPECT_EQ(ClipEncoder::outputSize(ClipEncoder::Format::Gif, 161, 121), std::make_pair(161, 121));
}

TEST(ClipEncoder, GifOfSnake5Wave)
{
    SKIP_WITHOUT_FFMPEG();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("wave.gif"));
    ClipEncoder encoder;
    ASSERT_TRUE(succeeded(encoder.open(path.toStdString(), 160, 120, 10)));
    const int frames = renderWave(encoder, 160, 120, 10, 1.0);
    EXPECT_EQ(frames, 10);
    ASSERT_TRUE(succeeded(encoder.finish()));
    EXPECT_EQ(head(path, 6), QByteArray("GIF89a"));
    const Probe p = probe(path);
    EXPECT_EQ(p.codec, QStringLiteral("gif"));
    EXPECT_EQ(p.frames, 10);
    EXPECT_EQ(p.width, 160);
    EXPECT_EQ(p.height, 120);
    EXPECT_EQ(entries(dir.path()), QStringList{QStringLiteral("wave.gif")}); // no temporary left
}

TEST(ClipEncoder, Mp4OfSnake5Wave)
{
    SKIP_WITHOUT_FFMPEG();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("wave.mp4"));
    ClipEncoder encoder;
    ASSERT_TRUE(succeeded(encoder.open(path.toStdString(), 160, 120, 10)));
    EXPECT_EQ(renderWave(encoder, 160, 120, 10, 1.0), 10);
    ASSERT_TRUE(succeeded(encoder.finish()));
    EXPECT_EQ(head(path, 8).mid(4), QByteArray("ftyp"));
    const Probe p = probe(path);
    EXPECT_EQ(p.codec, QStringLiteral("h264"));
    EXPECT_EQ(p.pixelFormat, QStringLiteral("yuv420p"));
    EXPECT_EQ(p.frames, 10);
    EXPECT_EQ(p.width, 160);
    EXPECT_EQ(p.height, 120);
    EXPECT_EQ(entries(dir.path()), QStringList{QStringLiteral("wave.mp4")});
}

TEST(ClipEncoder, OddSizedMp4IsPaddedToEven)
{
    SKIP_WITHOUT_FFMPEG();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("odd.mp4"));
    ClipEncoder encoder;
    ASSERT_TRUE(succeeded(encoder.open(path.toStdString(), 161, 121, 25)));
    for (int i = 0; i < 5; ++i)
        ASSERT_TRUE(succeeded(encoder.addFrame(greyFrame(161, 121, static_cast<std::uint8_t>(40 * i)))));
    ASSERT_TRUE(succeeded(encoder.finish()));
    const Probe p = probe(path);
    EXPECT_EQ(p.frames, 5);
    EXPECT_EQ(p.width, 162);
    EXPECT_EQ(p.height, 122);
}

// The encoder runs in the clip job's worker thread, which has no event loop.
TEST(ClipEncoder, WorksInAThreadWithoutEventLoop)
{
    SKIP_WITHOUT_FFMPEG();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("thread.gif"));
    Result<void> done;
    std::thread worker([&] {
        ClipEncoder encoder;
        done = encoder.open(path.toStdString(), 64, 48, 10);
        for (int i = 0; i < 4 && done; ++i)
            done = encoder.addFrame(greyFrame(64, 48, static_cast<std::uint8_t>(60 * i)));
        if (done)
            done = encoder.finish();
    });
    worker.join();
    ASSERT_TRUE(succeeded(done));
    EXPECT_EQ(probe(path).frames, 4);
}

TEST(ClipEncoder, UnwritableDirectoryLeavesNoFile)
{
    SKIP_WITHOUT_FFMPEG();
    QTemporaryDir dir;
    // A regular file where the directory should be: unwritable even for root.
    const QString notADir = dir.filePath(QStringLiteral("plain"));
    {
        QFile file(notADir);
        ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    }
    ClipEncoder encoder;
    const auto opened = encoder.open((notADir + QStringLiteral("/clip.gif")).toStdString(), 64, 48, 10);
    ASSERT_FALSE(opened);
    EXPECT_NE(opened.error().message.find("no such directory"), std::string::npos) << opened.error().toString();
    EXPECT_FALSE(encoder.isOpen());
    EXPECT_EQ(entries(dir.path()), QStringList{QStringLiteral("plain")});

    if (::geteuid() != 0) { // permissions do not stop root
        const QString locked = dir.filePath(QStringLiteral("locked"));
        ASSERT_TRUE(QDir().mkdir(locked));
        QFile::setPermissions(locked, QFile::ReadOwner | QFile::ExeOwner);
        const auto denied = encoder.open((locked + QStringLiteral("/clip.mp4")).toStdString(), 64, 48, 10);
        ASSERT_FALSE(denied);
        EXPECT_NE(denied.error().message.find("cannot create a file"), std::string::npos) << denied.error().toString();
        QFile::setPermissions(locked, QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
        EXPECT_TRUE(entries(locked).isEmpty());
    }
}

TEST(ClipEncoder, FailedOrAbortedExportKeepsTheOldFile)
{
    SKIP_WITHOUT_FFMPEG();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("clip.gif"));
    {
        QFile old(path);
        ASSERT_TRUE(old.open(QIODevice::WriteOnly));
        old.write("old clip");
    }
    const auto oldIsIntact = [&] {
        QFile file(path);
        return file.open(QIODevice::ReadOnly) && file.readAll() == "old clip";
    };
    {
        ClipEncoder encoder;
        ASSERT_TRUE(succeeded(encoder.open(path.toStdString(), 64, 48, 10)));
        ASSERT_TRUE(succeeded(encoder.addFrame(greyFrame(64, 48, 100))));
        EXPECT_TRUE(QFile::exists(QString::fromStdString(encoder.temporaryPath())));
        // A wrong-sized frame is an error and ends the clip.
        EXPECT_FALSE(encoder.addFrame(greyFrame(32, 48, 100)));
        EXPECT_FALSE(encoder.isOpen());
        EXPECT_TRUE(oldIsIntact());
        EXPECT_EQ(entries(dir.path()), QStringList{QStringLiteral("clip.gif")});
    }
    {
        ClipEncoder encoder;
        ASSERT_TRUE(succeeded(encoder.open(path.toStdString(), 64, 48, 10)));
        EXPECT_FALSE(encoder.finish()); // no frame: nothing to write
        EXPECT_TRUE(oldIsIntact());
    }
    {
        // Going out of scope mid-clip (a cancelled export) aborts it.
        ClipEncoder encoder;
        ASSERT_TRUE(succeeded(encoder.open(path.toStdString(), 64, 48, 10)));
        ASSERT_TRUE(succeeded(encoder.addFrame(greyFrame(64, 48, 100))));
    }
    EXPECT_TRUE(oldIsIntact());
    EXPECT_EQ(entries(dir.path()), QStringList{QStringLiteral("clip.gif")});
    {
        ClipEncoder encoder;
        ASSERT_TRUE(succeeded(encoder.open(path.toStdString(), 64, 48, 10)));
        for (int i = 0; i < 3; ++i)
            ASSERT_TRUE(succeeded(encoder.addFrame(greyFrame(64, 48, static_cast<std::uint8_t>(50 * i)))));
        ASSERT_TRUE(succeeded(encoder.finish()));
    }
    EXPECT_EQ(head(path, 6), QByteArray("GIF89a"));
    EXPECT_EQ(probe(path).frames, 3);
    EXPECT_EQ(entries(dir.path()), QStringList{QStringLiteral("clip.gif")});
}

TEST(ClipEncoder, RefusesBadSettings)
{
    QTemporaryDir dir;
    ClipEncoder encoder;
    EXPECT_FALSE(encoder.open(dir.filePath(QStringLiteral("clip.avi")).toStdString(), 64, 48, 10));
    EXPECT_FALSE(encoder.open(dir.filePath(QStringLiteral("clip.gif")).toStdString(), 0, 48, 10));
    EXPECT_FALSE(encoder.open(dir.filePath(QStringLiteral("clip.gif")).toStdString(), 64, 48, 0));
    EXPECT_TRUE(entries(dir.path()).isEmpty());
}

// --- loco render --clip, through the real binary --------------------------

namespace {

struct LocoRun
{
    int exitCode = -1;
    QString out;
    QString err;
};

LocoRun runLoco(const QStringList &arguments, const QProcessEnvironment &environment = QProcessEnvironment::systemEnvironment())
{
    QProcess process;
    process.setWorkingDirectory(kSourceDir);
    process.setProcessEnvironment(environment);
    process.start(QStringLiteral(LOCO_BIN), arguments);
    LocoRun run;
    if (!process.waitForFinished(120000)) {
        ADD_FAILURE() << "loco " << arguments.join(QLatin1Char(' ')).toStdString() << " did not finish";
        process.kill();
        process.waitForFinished(5000);
        return run;
    }
    run.exitCode = process.exitCode();
    run.out = QString::fromUtf8(process.readAllStandardOutput());
    run.err = QString::fromUtf8(process.readAllStandardError());
    return run;
}

QString waveGait(const QTemporaryDir &dir)
{
    const QString path = dir.filePath(QStringLiteral("wave.json"));
    const LocoRun run = runLoco({QStringLiteral("gait"), QStringLiteral("wave"), QStringLiteral("robots/snake5.grid"),
                          QStringLiteral("--out"), path});
    EXPECT_EQ(run.exitCode, 0) << run.err.toStdString();
    return path;
}

QStringList clipArguments(const QString &gait, const QString &clip)
{
    return {QStringLiteral("render"), QStringLiteral("robots/snake5.grid"), QStringLiteral("--gait"), gait,
            QStringLiteral("--clip"), clip, QStringLiteral("--seconds"), QStringLiteral("1"),
            QStringLiteral("--fps"), QStringLiteral("10"), QStringLiteral("--width"), QStringLiteral("160"),
            QStringLiteral("--height"), QStringLiteral("120")};
}

} // namespace

TEST(RenderClip, CliWritesGif)
{
    SKIP_WITHOUT_FFMPEG();
    QTemporaryDir dir;
    const QString clip = dir.filePath(QStringLiteral("walk.gif"));
    const LocoRun run = runLoco(clipArguments(waveGait(dir), clip));
    ASSERT_EQ(run.exitCode, 0) << run.err.toStdString();
    EXPECT_TRUE(run.out.startsWith(QStringLiteral("10 frames in "))) << run.out.toStdString();
    EXPECT_EQ(head(clip, 6), QByteArray("GIF89a"));
    const Probe p = probe(clip);
    EXPECT_EQ(p.frames, 10);
    EXPECT_EQ(p.width, 160);
    EXPECT_EQ(p.height, 120);
}

TEST(RenderClip, CliWritesMp4AndFramesTogether)
{
    SKIP_WITHOUT_FFMPEG();
    QTemporaryDir dir;
    const QString clip = dir.filePath(QStringLiteral("walk.mp4"));
    const QString frames = dir.filePath(QStringLiteral("frames"));
    const LocoRun run = runLoco(clipArguments(waveGait(dir), clip) << QStringLiteral("--out") << frames);
    ASSERT_EQ(run.exitCode, 0) << run.err.toStdString();
    EXPECT_EQ(head(clip, 8).mid(4), QByteArray("ftyp"));
    EXPECT_EQ(probe(clip).frames, 10);
    EXPECT_EQ(QDir(frames).entryList({QStringLiteral("frame-*.png")}, QDir::Files).size(), 10);
}

TEST(RenderClip, CliWithoutFfmpegFailsAndWritesNothing)
{
    QTemporaryDir dir;
    const QString gait = waveGait(dir);
    // A PATH with no ffmpeg on it is what a machine without the package has.
    const QString emptyBin = dir.filePath(QStringLiteral("bin"));
    ASSERT_TRUE(QDir().mkdir(emptyBin));
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert(QStringLiteral("PATH"), emptyBin);
    const QString clip = dir.filePath(QStringLiteral("walk.gif"));
    const LocoRun run = runLoco(clipArguments(gait, clip), environment);
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_TRUE(run.err.contains(QStringLiteral("ffmpeg not found: install Debian's ffmpeg to export clips")))
        << run.err.toStdString();
    EXPECT_FALSE(QFile::exists(clip));
}

TEST(RenderClip, CliRefusesUnknownClipFormat)
{
    QTemporaryDir dir;
    const QString clip = dir.filePath(QStringLiteral("walk.avi"));
    const LocoRun run = runLoco(clipArguments(waveGait(dir), clip));
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_TRUE(run.err.contains(QStringLiteral(".gif or .mp4"))) << run.err.toStdString();
    EXPECT_FALSE(QFile::exists(clip));
}
