// SPDX-License-Identifier: GPL-3.0-or-later
#include "rendercommand.h"

#include "clisupport.h"
#include "exitcode.h"
#include "fitness/evaluation.h"
#include "gaitsetup.h"
#include "render/camera.h"
#include "render/clipencoder.h"
#include "render/offscreenrenderer.h"

#include <QDir>
#include <QImage>

#include <cmath>
#include <cstdio>

namespace loco::cli {

int runRender(const QStringList &arguments)
{
    const QString verb = QStringLiteral("render");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Render a simulated gait to numbered PNG frames or a clip."));
    parser.addPositionalArgument(QStringLiteral("robot"), QStringLiteral("Robot file (.grid)."), QStringLiteral("ROBOT"));
    parser.addOptions({
        {QStringLiteral("gait"), QStringLiteral("Gait file (JSON)."), QStringLiteral("G")},
        {QStringLiteral("seconds"), QStringLiteral("Seconds of gait (default 10)."), QStringLiteral("S")},
        {QStringLiteral("fps"), QStringLiteral("Frames per simulated second (default 25)."), QStringLiteral("N")},
        {QStringLiteral("out"), QStringLiteral("Directory for frame-00000.png, ... (created)."), QStringLiteral("DIR")},
        {QStringLiteral("width"), QStringLiteral("Frame width (default 640)."), QStringLiteral("W")},
        {QStringLiteral("height"), QStringLiteral("Frame height (default 480)."), QStringLiteral("H")},
        {QStringLiteral("fail"), QStringLiteral("Failures MODULE:STATE[=VALUE],... ('none': healthy)."),
         QStringLiteral("SCENARIO")},
        {QStringLiteral("clip"), QStringLiteral("Animated GIF or MP4 file (by extension; needs ffmpeg)."),
         QStringLiteral("FILE")},
    });
    if (auto stop = parseVerbArguments(parser, arguments, verb))
        return *stop;
    if (parser.positionalArguments().size() != 1 || !parser.isSet(QStringLiteral("gait"))
        || !(parser.isSet(QStringLiteral("out")) || parser.isSet(QStringLiteral("clip")))) {
        printUsageError(verb, QStringLiteral("usage: loco render ROBOT --gait G (--out DIR | --clip FILE)"));
        return BadInput;
    }
    bool bad = false;
    const double seconds = numberOption(parser, QStringLiteral("seconds"), verb, bad).value_or(10.0);
    const double fps = numberOption(parser, QStringLiteral("fps"), verb, bad).value_or(25.0);
    const double width = numberOption(parser, QStringLiteral("width"), verb, bad).value_or(640);
    const double height = numberOption(parser, QStringLiteral("height"), verb, bad).value_or(480);
    if (bad)
        return BadInput;
    const QString clipPath = parser.value(QStringLiteral("clip"));
    if (!clipPath.isEmpty() && !ClipEncoder::formatFor(clipPath.toStdString())) {
        printUsageError(verb, QStringLiteral("--clip: the file name must end in .gif or .mp4"));
        return BadInput;
    }
    if (!(seconds > 0 && seconds <= 600) || !(fps > 0 && fps <= 240) || !(width >= 16 && width <= 4096)
        || !(height >= 16 && height <= 4096)) {
        printUsageError(verb, QStringLiteral("need 0 < seconds <= 600, 0 < fps <= 240, 16 <= width, height <= 4096"));
        return BadInput;
    }
    auto loaded = loadRobotAndGait(parser.positionalArguments().front(), parser.value(QStringLiteral("gait")));
    if (!loaded)
        return BadInput;
    const auto chosen = failOption(parser, loaded->organism.moduleCount(), loaded->gait.failures);
    if (!chosen)
        return BadInput;
    const FailureScenario failures = *chosen;

    // Checked before anything is rendered: a clip is the point of the run.
    if (!clipPath.isEmpty() && !ClipEncoder::isAvailable()) {
        std::fprintf(stderr, "loco render: %s\n", ClipEncoder::missingFfmpegMessage().c_str());
        return RuntimeFailure;
    }
    const QString outDir = parser.value(QStringLiteral("out"));
    if (!outDir.isEmpty() && !QDir().mkpath(outDir)) {
        std::fprintf(stderr, "%s: cannot create the directory\n", qPrintable(outDir));
        return RuntimeFailure;
    }
    OffscreenRenderer renderer(static_cast<int>(width), static_cast<int>(height));
    if (!renderer.isValid()) {
        std::fprintf(stderr, "loco render: %s\n", renderer.lastError().c_str());
        return RuntimeFailure;
    }

    const SimConfig &config = loaded->gait.config;
    const Simulator simulator(loaded->organism, config, failures);
    SimOptions options;
    options.observeEvery = std::max(1, static_cast<int>(std::lround(1.0 / (fps * config.dt))));
    ClipEncoder clip;
    if (!clipPath.isEmpty()) {
        // The rate the frame spacing really gives, so the clip plays in real time.
        const double clipFps = 1.0 / (options.observeEvery * config.dt);
        if (auto done = clip.open(clipPath.toStdString(), renderer.width(), renderer.height(), clipFps); !done) {
            std::fprintf(stderr, "%s\n", done.error().toString().c_str());
            return RuntimeFailure;
        }
    }
    int frame = 0;
    bool failed = false;
    Camera camera;
    options.observer = [&](const WorldSnapshot &snapshot) {
        if (frame == 0)
            camera = Camera::framing(snapshot, width / height);
        else
            camera.follow(snapshot);
        if (!renderer.render(snapshot, camera)) {
            std::fprintf(stderr, "loco render: %s\n", renderer.lastError().c_str());
            failed = true;
            return false;
        }
        if (clip.isOpen()) {
            if (auto done = clip.addFrame(renderer.rgba()); !done) {
                std::fprintf(stderr, "%s\n", done.error().toString().c_str());
                failed = true;
                return false;
            }
        }
        if (!outDir.isEmpty()) {
            const QImage image(renderer.rgba().data(), renderer.width(), renderer.height(),
                               QImage::Format_RGBA8888);
            const QString path =
                QDir(outDir).filePath(QStringLiteral("frame-%1.png").arg(frame, 5, 10, QLatin1Char('0')));
            if (!image.save(path)) {
                std::fprintf(stderr, "%s: cannot write the frame\n", qPrintable(path));
                failed = true;
                return false;
            }
        }
        ++frame;
        return true;
    };
    const Evaluation result = evaluate(simulator, loaded->gait.kind, loaded->gait.parameters,
                                       {loaded->gait.task, loaded->gait.weights, seconds}, options);
    if (failed)
        return RuntimeFailure; // the encoder's destructor removes a partial clip
    if (clip.isOpen()) {
        if (auto done = clip.finish(); !done) {
            std::fprintf(stderr, "%s\n", done.error().toString().c_str());
            return RuntimeFailure;
        }
    }
    const QString where = outDir.isEmpty()   ? clipPath
                          : clipPath.isEmpty() ? outDir
                                               : outDir + QStringLiteral(" and ") + clipPath;
    std::printf("%d frames in %s (fitness %.6f%s)\n", frame, qPrintable(where), result.fitness,
                result.sim.unstable ? ", unstable" : "");
    return Success;
}

} // namespace loco::cli
