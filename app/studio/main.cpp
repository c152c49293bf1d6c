// locostudio: the LocoStudio desktop application.
#include "languageswitcher.h"
#include "mainwindow.h"
#include "performanceprobe.h"
#include "studioapplication.h"

#include "boundedfile.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QTimer>
#include <QSettings>

#include <cstdio>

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
                                        "seconds on two threads; print JSON and quit."),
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

    loco::MainWindow window(settings, languages);
    if (parser.isSet(measure)) {
        const double seconds = parser.value(measure).toDouble();
        if (!(seconds > 0) || files.isEmpty() || !window.openFile(files.front()))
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
