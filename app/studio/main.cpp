// SPDX-License-Identifier: GPL-3.0-or-later
// locostudio: the LocoStudio desktop application.
#include "boundedfile.h"
#include "languageswitcher.h"
#include "mainwindow.h"
#include "organism/gridfile.h"
#include "performanceprobe.h"
#include "document/projectfile.h"
#include "document/studiodocument.h"
#include "studioapplication.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QTimer>
#include <QSettings>

#include <cmath>
#include <cstdio>

namespace {

// `--measure-performance S [FILE]`: the seconds and the robot or project,
// checked before the window opens it, so that bad input is a message on
// stderr and exit status 2 rather than a dialog nobody answers. Without FILE
// the probe measures the robot the studio opens by default (snake5); with a
// project, what that project plays. Empty when the input is bad.
QString robotToMeasure(const QString &secondsText, const QStringList &files, double &seconds)
{
    bool ok = false;
    seconds = secondsText.toDouble(&ok);
    if (!ok || !(seconds > 0) || !std::isfinite(seconds)) {
        std::fprintf(stderr, "locostudio: --measure-performance needs a positive number of seconds, got '%s'\n"
                             "usage: locostudio --measure-performance S [ROBOT.grid | PROJECT.locoproj]\n",
                     qPrintable(secondsText));
        return QString();
    }
    const QString file = files.isEmpty() ? loco::MainWindow::robotsDirectory() + QStringLiteral("/snake5.grid")
                                         : files.front();
    const bool project = file.endsWith(QLatin1String(".locoproj"), Qt::CaseInsensitive);
    if (!project && !file.endsWith(QLatin1String(".grid"), Qt::CaseInsensitive)) {
        std::fprintf(stderr,
                     "locostudio: --measure-performance measures a robot (.grid) or a project (.locoproj), not '%s'\n",
                     qPrintable(file));
        return QString();
    }
    if (const auto readable = loco::checkBoundedFile(file, project ? loco::files::kProject : loco::files::kRobot);
        !readable) {
        std::fprintf(stderr, "%s\n", readable.error().toString().c_str());
        return QString();
    }
    // A regular file is parsed here too; a FIFO or pipe can be read only
    // once, by the window that opens it.
    if (!QFileInfo(file).isFile())
        return file;
    if (project) {
        loco::StudioDocument scratch;
        if (const auto error = loco::ProjectFile::load(file, scratch)) {
            std::fprintf(stderr, "%s\n", error->toString().c_str());
            return QString();
        }
        return file;
    }
    const loco::GridParseResult robot = loco::loadGridFile(file.toStdString());
    if (!robot.ok()) {
        for (const loco::Error &e : robot.errors)
            std::fprintf(stderr, "%s\n", e.toString().c_str());
        return QString();
    }
    return file;
}

} // namespace

int main(int argc, char **argv)
{
    loco::StudioApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("LocoStudio"));
    QApplication::setApplicationName(QStringLiteral("LocoStudio"));
    QApplication::setApplicationVersion(QStringLiteral(LOCO_VERSION));

    QSettings settings;
    loco::LanguageSwitcher languages;
    languages.setLanguage(loco::LanguageSwitcher::initialLanguage(settings.value(QStringLiteral("language")).toString()));

    QCommandLineParser parser;
    parser.setApplicationDescription(QApplication::translate("main", "LocoStudio: modular-robot locomotion studio"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("file"), QApplication::translate("main", "Robot file (.grid) to open."),
                                 QStringLiteral("[FILE]"));
    const QCommandLineOption measure(
        QStringLiteral("measure-performance"),
        QApplication::translate("main", "Measure start-up, frame rate, GUI latency and memory during a PSO run of S "
                                        "seconds on two threads with FILE (default: snake5); print JSON and quit."),
        QStringLiteral("S"));
    parser.addOption(measure);
    parser.process(app);

    const QStringList files = parser.positionalArguments();
    if (!files.isEmpty()) {
        // A file named here that cannot be read at all (missing, a folder,
        // over the size limit) is refused as the command-line tools refuse
        // it, before any window; one that reads but is not valid opens with
        // the studio's questions (a draft, say).
        const QString &file = files.front();
        const loco::FileKind &kind = file.endsWith(QLatin1String(".locoproj"), Qt::CaseInsensitive) ? loco::files::kProject
                                     : file.endsWith(QLatin1String(".json"), Qt::CaseInsensitive)   ? loco::files::kGait
                                                                                                      : loco::files::kRobot;
        if (const auto readable = loco::checkBoundedFile(file, kind); !readable) {
            std::fprintf(stderr, "%s\n", readable.error().toString().c_str());
            return 2;
        }
    }
    double seconds = 0;
    const QString measured = parser.isSet(measure) ? robotToMeasure(parser.value(measure), files, seconds) : QString();
    if (parser.isSet(measure) && measured.isEmpty())
        return 2;

    loco::MainWindow window(settings, languages);
    if (parser.isSet(measure)) {
        if (!window.openFile(measured))
            return 2;
        loco::PerformanceProbe probe(window, seconds);
        window.show();
        probe.start();
        return app.exec();
    }
    window.useRecoveryFolder(loco::MainWindow::defaultRecoveryFolder());
    window.show();
    // The file asked for opens first (without one, the shipped snake5); the
    // question about another window's lost work comes once the window is up.
    const QString snake5 = loco::MainWindow::robotsDirectory() + QStringLiteral("/snake5.grid");
    if (!files.isEmpty())
        window.openFile(files.front());
    else if (QFileInfo::exists(snake5))
        window.openFile(snake5);
    QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });
    return app.exec();
}
