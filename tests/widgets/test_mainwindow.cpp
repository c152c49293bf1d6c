// SPDX-License-Identifier: GPL-3.0-or-later
// The studio's first window, driven offscreen: open a robot, refuse a bad
// file without losing the robot, recent files, and live language switching.
#include "documentexports.h"
#include "documentfiles.h"
#include "userguide.h"
#include "export/cfirmwarewriter.h"
#include "export/mjcfwriter.h"
#include "export/urdfwriter.h"
#include "document/wavegait.h"
#include "languageswitcher.h"
#include "document/setcellscommand.h"
#include "organism/gridfile.h"
#include "mainwindow.h"
#include "editor/organismeditor.h"
#include "document/projectfile.h"
#include "document/studiodocument.h"
#include "view3d/simview.h"

#include "optimizer/optimizationform.h"
#include "optimizer/optimizerpanel.h"
#include "optimizer/progressplot.h"
#include "failures/failurepanel.h"
#include "failures/signalsplot.h"
#include "plot/qcustomplotheader.h"

#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QLineEdit>
#include <QScrollArea>
#include <QSpinBox>
#include <QMenuBar>
#include <QAbstractButton>
#include <QMessageBox>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QLockFile>
#include <QLocale>

#include <cerrno>
#include <csignal>

using namespace loco;

namespace {

QString robot(const char *name)
{
    return QStringLiteral(LOCO_SOURCE_DIR "/robots/") + QLatin1String(name);
}

QStringList menuTitles(const QMainWindow &window)
{
    QStringList titles;
    for (QAction *action : window.menuBar()->actions())
        titles << action->text();
    return titles;
}

// Clicks the accepting button ("Open as Draft") of the next message box.
void acceptNextMessageBox(QObject *context)
{
    QTimer::singleShot(0, context, [] {
        auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
        if (!box)
            return;
        for (QAbstractButton *b : box->buttons())
            if (box->buttonRole(b) == QMessageBox::AcceptRole)
                b->click();
    });
}

// A process id no process has now (for a lock whose owner is gone).
qint64 deadPid()
{
    for (qint64 pid = 4000000; pid > 1000; --pid)
        if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
            return pid;
    return -1;
}

// A recovery copy at `copy` whose lock names a process that has ended, as a
// crashed studio leaves it: the lock's own format, another pid.
bool leaveOrphan(const QString &source, const QString &copy)
{
    const QString lockPath = copy.left(copy.size() - 9) + QStringLiteral(".lock");
    QByteArray content;
    {
        QLockFile lock(lockPath);
        if (!lock.tryLock(0))
            return false;
        QFile written(lockPath);
        if (!written.open(QIODevice::ReadOnly))
            return false;
        content = written.readAll();
    } // unlocked: the file is gone
    QList<QByteArray> lines = content.split('\n');
    lines[0] = QByteArray::number(deadPid());
    QFile lockFile(lockPath);
    return QFile::copy(source, copy) && lockFile.open(QIODevice::WriteOnly) && lockFile.write(lines.join('\n')) > 0;
}

// Answers "Discard" to the next "save changes?" question.
void discardNextQuestion(QObject *context)
{
    QTimer::singleShot(0, context, [] {
        if (auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget()))
            if (QAbstractButton *discard = box->button(QMessageBox::Discard))
                discard->click();
    });
}

// Answers the next modal question with `button`, keeping its text in `asked`.
void answerNextQuestion(QObject *context, QMessageBox::StandardButton button, QString *asked)
{
    QTimer::singleShot(0, context, [button, asked] {
        if (auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget())) {
            if (asked)
                *asked = box->text();
            if (QAbstractButton *b = box->button(button))
                b->click();
        }
    });
}

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class TestMainWindow : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void init()
    {
        QVERIFY(m_dir.isValid());
        m_settings = std::make_unique<QSettings>(m_dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
        m_settings->clear();
    }
    void cleanup() { m_settings.reset(); }

    void opensRobotAndTitlesWindow()
    {
        LanguageSwitcher languages;
        MainWindow window(*m_settings, languages);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openFile(robot("snake5.grid")));
        QCOMPARE(window.document()->organism()->moduleCount(), 5);
        QVERIFY(window.windowTitle().startsWith(QStringLiteral("snake5")));
        // The editor shows the robot's modules over its background.
        const QImage image = window.editor()->grab().toImage();
        const QColor background = image.pixelColor(2, 2);
        int coloured = 0;
        for (int y = 0; y < image.height(); y += 3)
            for (int x = 0; x < image.width(); x += 3)
                coloured += image.pixelColor(x, y) != background ? 1 : 0;
        QVERIFY2(coloured > 100, "the organism editor drew no modules");
        // The 3D view simulates it.
        QTRY_VERIFY_WITH_TIMEOUT(window.simView()->isShowingSimulation() && window.simView()->simulatedTime() > 0, 10000);
    }

    void invalidFileShowsMessageAndKeepsRobot()
    {
        LanguageSwitcher languages;
        MainWindow window(*m_settings, languages);
        QVERIFY(window.openFile(robot("cross.grid")));
        const QString bad = m_dir.filePath(QStringLiteral("bad.grid"));
        QFile file(bad);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("name: broken\n>>x>\n");
        file.close();

        QString shownText;
        QTimer::singleShot(0, this, [&] {
            auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
            if (box) {
                shownText = box->text() + QLatin1Char('\n') + box->informativeText();
                box->accept();
            }
        });
        QVERIFY(!window.openFile(bad));
        QVERIFY2(shownText.contains(bad + QStringLiteral(":2:3: unknown character 'x'")), qPrintable(shownText));
        QCOMPARE(window.document()->organism()->name(), std::string("cross"));
        QVERIFY(window.windowTitle().startsWith(QStringLiteral("cross")));
    }

    void recentFilesListNewestFirst()
    {
        LanguageSwitcher languages;
        {
            MainWindow window(*m_settings, languages);
            QVERIFY(window.openFile(robot("snake3.grid")));
            QVERIFY(window.openFile(robot("lizard.grid")));
        }
        MainWindow reopened(*m_settings, languages);
        QMenu *recent = nullptr;
        for (QMenu *menu : reopened.findChildren<QMenu *>())
            if (menu->title() == QStringLiteral("Open &Recent"))
                recent = menu;
        QVERIFY(recent);
        const auto actions = recent->actions();
        QVERIFY(actions.size() >= 2);
        QVERIFY(actions.at(0)->text().endsWith(QStringLiteral("lizard.grid")));
        QVERIFY(actions.at(1)->text().endsWith(QStringLiteral("snake3.grid")));
        actions.at(1)->trigger();
        QCOMPARE(reopened.document()->organism()->name(), std::string("snake3"));

        // The same file reached another way is one entry; another file of
        // the same name is told apart by its folder.
        QVERIFY(reopened.openFile(robot("../robots/snake3.grid")));
        const QString copy = m_dir.filePath(QStringLiteral("snake3.grid"));
        QVERIFY(QFile::copy(robot("snake3.grid"), copy));
        QVERIFY(reopened.openFile(copy));
        QStringList shown;
        for (QAction *a : recent->actions())
            if (a->text().contains(QStringLiteral(".grid")))
                shown << a->text();
        QCOMPARE(shown.size(), 3); // the copy, snake3, lizard
        QVERIFY2(shown.at(0).contains(QDir::toNativeSeparators(m_dir.path())), qPrintable(shown.join('|')));
        QVERIFY2(shown.at(1).contains(QStringLiteral("snake3.grid (in ")), qPrintable(shown.join('|')));
    }

    void aboutBoxStatesTheLicence()
    {
        LanguageSwitcher languages;
        MainWindow window(*m_settings, languages);
        QVERIFY2(window.aboutText().contains(QStringLiteral("GPL-3.0-or-later")), qPrintable(window.aboutText()));
        QVERIFY(window.aboutText().contains(QStringLiteral("GNU General Public License")));
        QVERIFY(languages.setLanguage(QStringLiteral("cs")));
        QTRY_VERIFY2(window.aboutText().contains(QStringLiteral("svobodný software")), qPrintable(window.aboutText()));
        QVERIFY(window.aboutText().contains(QStringLiteral("GPL-3.0-or-later")));
        QVERIFY(languages.setLanguage(QStringLiteral("en")));
    }

    void f1OpensTheUserGuideInTheStudiosLanguage()
    {
        LanguageSwitcher languages;
        MainWindow window(*m_settings, languages);
        auto *guideAction = window.findChild<QAction *>(QStringLiteral("userGuideAction"));
        QVERIFY(guideAction);
        QCOMPARE(guideAction->shortcut(), QKeySequence(QKeySequence::HelpContents));
        guideAction->trigger();
        auto *guide = window.findChild<UserGuide *>();
        QVERIFY(guide && guide->isVisible());
        QVERIFY(guide->markdown().startsWith(QStringLiteral("# LocoStudio user guide")));
        QVERIFY(guide->markdown().contains(QStringLiteral("failure map")));
        QVERIFY(languages.setLanguage(QStringLiteral("cs")));
        QTRY_VERIFY(guide->markdown().startsWith(QStringLiteral("# Uživatelská příručka")));
        QVERIFY(languages.setLanguage(QStringLiteral("en")));
        QTRY_VERIFY(guide->markdown().startsWith(QStringLiteral("# LocoStudio user guide")));
        // Every dock says what it is for (Shift+F1, then a click).
        for (QDockWidget *dock : window.findChildren<QDockWidget *>())
            QVERIFY2(!dock->widget()->whatsThis().isEmpty(), qPrintable(dock->objectName()));
        QVERIFY(!window.simView()->whatsThis().isEmpty());
    }

    void switchesLanguageLive()
    {
        LanguageSwitcher languages;
        MainWindow window(*m_settings, languages);
        QVERIFY(window.openFile(robot("snake4.grid")));
        QCOMPARE(menuTitles(window).value(0), QStringLiteral("&File"));
        // An edit made in English, undone later in Czech.
        GridCells longer = window.document()->cells();
        longer[{0, 4}] = longer.begin()->second;
        auto *edit = new SetCellsCommand(window.document(), window.document()->cells(), longer, QString());
        edit->setTextSources(QT_TRANSLATE_NOOP("loco::OrganismEditor", "Place module"), nullptr);
        window.document()->undoStack()->push(edit);
        auto *undo = window.findChild<QAction *>(QStringLiteral("undoAction"));
        QVERIFY(undo);
        QCOMPARE(undo->text(), QStringLiteral("&Undo Place module"));
        // A failure mark, said again in Czech too once undone to.
        window.failurePanel()->cycleFailure(2);
        QCOMPARE(undo->text(), QStringLiteral("&Undo Mark module 2 stuck"));
        QVERIFY(languages.setLanguage(QStringLiteral("cs")));
        // Qt posts LanguageChange to every top-level window.
        QTRY_COMPARE(menuTitles(window).value(0), QStringLiteral("&Soubor"));
        QCOMPARE(menuTitles(window).value(1), QStringLiteral("Úpr&avy"));
        QCOMPARE(undo->text(), QStringLiteral("&Zpět Označit modul 2: zaseknutý"));
        window.document()->undoStack()->undo();
        QCOMPARE(undo->text(), QStringLiteral("&Zpět Umístit modul"));
        QVERIFY(window.windowTitle().startsWith(QStringLiteral("snake4")));
        QVERIFY(languages.setLanguage(QStringLiteral("en")));
        QTRY_COMPARE(menuTitles(window).value(0), QStringLiteral("&File"));
        QCOMPARE(undo->text(), QStringLiteral("&Undo Place module"));
        auto *redo = window.findChild<QAction *>(QStringLiteral("redoAction"));
        QVERIFY(redo);
        QCOMPARE(redo->text(), QStringLiteral("&Redo Mark module 2 stuck"));
        QVERIFY(!languages.setLanguage(QStringLiteral("xx")));
    }

    void projectSavesAndReopensWithTheDirtyFlag()
    {
        LanguageSwitcher languages;
        const QString project = m_dir.filePath(QStringLiteral("s5.locoproj"));
        {
            MainWindow window(*m_settings, languages);
            QVERIFY(window.openFile(robot("snake5.grid")));
            QVERIFY(!window.isWindowModified());
            window.failurePanel()->cycleFailure(3); // healthy → stuck at 0, as Ctrl+click does
            QVERIFY(window.isWindowModified());
            QVERIFY(window.windowTitle().contains(QStringLiteral("[*]")));
            QVERIFY(window.saveProjectAs(project));
            QVERIFY(!window.isWindowModified());
        }
        MainWindow reopened(*m_settings, languages);
        QVERIFY(reopened.openFile(project));
        QCOMPARE(reopened.document()->organism()->name(), std::string("snake5"));
        QCOMPARE(reopened.document()->failures().toString(), std::string("3:stuck=0"));
        QVERIFY(!reopened.isWindowModified());
    }

    void physicsInTheOptimizerAreSavedAndDriveTheLiveView()
    {
        LanguageSwitcher languages;
        const QString project = m_dir.filePath(QStringLiteral("slippery.locoproj"));
        {
            MainWindow window(*m_settings, languages);
            QVERIFY(window.openFile(robot("cross.grid")));
            auto *friction = window.findChild<QDoubleSpinBox *>(QStringLiteral("frictionSpin"));
            auto *torque = window.findChild<QDoubleSpinBox *>(QStringLiteral("torqueSpin"));
            auto *weightB = window.findChild<QDoubleSpinBox *>(QStringLiteral("weightBSpin"));
            QVERIFY(friction && torque && weightB);
            QCOMPARE(friction->value(), 1.0); // SimConfig's defaults
            QCOMPARE(torque->value(), 16.0);
            QCOMPARE(weightB->value(), 2.0);
            auto *solver = window.findChild<QComboBox *>(QStringLiteral("solverCombo"));
            QVERIFY(solver);
            QCOMPARE(solver->currentIndex(), 0); // exact, the default
            friction->setValue(0.3);
            torque->setValue(9.5);
            solver->setCurrentIndex(1);
            weightB->setValue(1.0);
            // The next run and the travelling wave in the view use them.
            const OptimizationRequest request = window.optimizerPanel()->settings();
            QCOMPARE(request.sim.friction, 0.3);
            QCOMPARE(request.sim.torqueLimit, 9.5);
            QCOMPARE(request.weights.b, 1.0);
            QVERIFY(request.sim.solver == StepSolver::QuickStep);
            QCOMPARE(window.simView()->scene()->config.friction, 0.3);
            QVERIFY(window.simView()->scene()->config.solver == StepSolver::QuickStep);
            QCOMPARE(window.simView()->scene()->config.torqueLimit, 9.5);
            QVERIFY(window.saveProjectAs(project));
        }
        MainWindow reopened(*m_settings, languages);
        QVERIFY(reopened.openFile(project));
        QCOMPARE(reopened.optimizerPanel()->settings().sim.friction, 0.3);
        QCOMPARE(reopened.optimizerPanel()->settings().weights.b, 1.0);
        QCOMPARE(reopened.simView()->scene()->config.friction, 0.3);
        QCOMPARE(reopened.findChild<QDoubleSpinBox *>(QStringLiteral("torqueSpin"))->value(), 9.5);
        QVERIFY(reopened.optimizerPanel()->settings().sim.solver == StepSolver::QuickStep);
    }

    void openingAnotherRobotResetsEveryDock()
    {
        LanguageSwitcher languages;
        MainWindow window(*m_settings, languages);
        QVERIFY(window.openFile(robot("snake5.grid")));
        // Signals of the snake, a run in the progress plot, a status line.
        QSignalSpy simulated(window.signalsPlot(), &SignalsPlot::simulationFinished);
        QVERIFY(window.signalsPlot()->simulate(*window.document(), 1.0));
        QVERIFY(simulated.wait(30000));
        QCOMPARE(window.signalsPlot()->moduleCount(), 5);
        std::vector<ProgressRecord> history(3);
        for (int i = 0; i < 3; ++i) {
            history[static_cast<std::size_t>(i)].iteration = i + 1;
            history[static_cast<std::size_t>(i)].trueEvaluations = 100 * (i + 1);
            history[static_cast<std::size_t>(i)].bestFitness = 40.0 + i;
        }
        window.progressPlot()->addHistory(QStringLiteral("old run"), QString(), history, RunObjective());
        window.progressPlot()->replotNow();
        QCPAxis *fitness = window.progressPlot()->customPlot()->axisRect(0)->axis(QCPAxis::atLeft);
        QVERIFY(fitness->range().upper > 40);
        // A run still going when the next robot opens.
        QVERIFY(window.optimizerPanel()->start());
        QVERIFY(window.optimizerPanel()->isRunning());
        QVERIFY(!window.optimizerPanel()->statusText().isEmpty());

        for (const char *next : {"cross.grid", "snake5.grid"}) { // another robot, and the same one again
            discardNextQuestion(this);
            QVERIFY(window.openFile(robot(next)));
            // The old run stops and its gait does not land in the new project.
            QTRY_VERIFY_WITH_TIMEOUT(!window.optimizerPanel()->isRunning(), 60000);
            QVERIFY(window.document()->gaits().empty());
            QCOMPARE(window.signalsPlot()->moduleCount(), 0);
            QCOMPARE(window.progressPlot()->runCount(), 0);
            QVERIFY(fitness->range().upper < 40); // no axes left from the old run
            QVERIFY(!window.optimizerPanel()->isRunning());
            QVERIFY(window.optimizerPanel()->statusText().isEmpty());
            QVERIFY(window.failurePanel()->matrix().isEmpty());
        }
    }

    void invalidGridOpensAsDraftWhenAsked()
    {
        LanguageSwitcher languages;
        MainWindow window(*m_settings, languages);
        const QString bad = m_dir.filePath(QStringLiteral("split.grid"));
        QFile file(bad);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(">> >>\n");
        file.close();
        acceptNextMessageBox(this);
        QVERIFY(window.openFile(bad));
        QVERIFY(!window.document()->organism());
        QCOMPARE(window.document()->cells().size(), std::size_t(4));
        QVERIFY(!window.document()->validationErrors().empty());
    }

    void recoveryCopyIsWrittenWhenUnsaved()
    {
        LanguageSwitcher languages;
        MainWindow window(*m_settings, languages);
        window.setRecoveryPath(m_dir.filePath(QStringLiteral("recovery.locoproj")));
        QVERIFY(window.openFile(robot("cross.grid")));
        window.writeRecoveryCopy();
        QVERIFY(!QFile::exists(window.recoveryPath())); // nothing unsaved yet
        window.document()->markModified();
        window.writeRecoveryCopy();
        QVERIFY(QFile::exists(window.recoveryPath()));
        StudioDocument recovered;
        QVERIFY(!ProjectFile::load(window.recoveryPath(), recovered));
        QCOMPARE(recovered.organism()->name(), std::string("cross"));
    }

    void recoveryNeverTouchesALiveWindowsCopy()
    {
        LanguageSwitcher languages;
        const QString folder = m_dir.filePath(QStringLiteral("recovery"));
        MainWindow first(*m_settings, languages);
        QVERIFY(first.useRecoveryFolder(folder));
        QVERIFY(first.openFile(robot("cross.grid")));
        first.document()->markModified();
        first.writeRecoveryCopy();
        QVERIFY(QFile::exists(first.recoveryPath()));

        // A second window while the first runs: its own copy, no question.
        int questions = 0;
        QTimer watcher;
        connect(&watcher, &QTimer::timeout, this, [&questions] {
            if (auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget())) {
                ++questions;
                box->button(QMessageBox::No)->click();
            }
        });
        watcher.start(20);
        MainWindow second(*m_settings, languages);
        QVERIFY(second.useRecoveryFolder(folder));
        QVERIFY(second.recoveryPath() != first.recoveryPath());
        QVERIFY(!second.offerRecovery());
        QCOMPARE(questions, 0);
        QVERIFY(second.openFile(robot("snake3.grid")));
        second.document()->markModified();
        second.writeRecoveryCopy();
        StudioDocument kept;
        QVERIFY(!ProjectFile::load(first.recoveryPath(), kept));
        QCOMPARE(kept.organism()->name(), std::string("cross")); // not overwritten
        watcher.stop();

        // A copy whose window is gone is offered, dated in the user's locale.
        const QString orphan = folder + QStringLiteral("/instance-crashed-0.locoproj");
        QVERIFY(leaveOrphan(first.recoveryPath(), orphan));
        const QDateTime written = QFileInfo(orphan).lastModified();
        QString asked;
        QTimer::singleShot(0, this, [&asked] {
            if (auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget())) {
                asked = box->text();
                box->button(QMessageBox::Yes)->click();
            }
        });
        MainWindow third(*m_settings, languages);
        QVERIFY(third.useRecoveryFolder(folder));
        QVERIFY(third.offerRecovery());
        QVERIFY2(asked.contains(QLocale().toString(written, QLocale::LongFormat)), qPrintable(asked));
        QCOMPARE(third.document()->organism()->name(), std::string("cross"));
        QVERIFY(!QFile::exists(orphan));                // adopted: no longer offered
        QVERIFY(QFile::exists(first.recoveryPath()));  // the live windows' copies stay
        QVERIFY(QFile::exists(second.recoveryPath()));
    }

    void saveAsNamesAnUntitledRobot()
    {
        LanguageSwitcher languages;
        MainWindow window(*m_settings, languages);
        window.files()->newProject();
        QVERIFY(window.windowTitle().startsWith(QStringLiteral("Untitled")));
        // Drawn by hand: no name yet.
        const GridCells snake = StudioDocument::cellsOf(loadGridFile(robot("snake3.grid").toStdString()).organism);
        window.document()->setGrid(snake, QString(), QString());
        window.document()->markModified();
        QVERIFY(window.saveProjectAs(m_dir.filePath(QStringLiteral("walker.locoproj"))));
        QCOMPARE(window.document()->name(), QStringLiteral("walker"));
        QVERIFY2(window.windowTitle().startsWith(QStringLiteral("walker")), qPrintable(window.windowTitle()));
        // A named robot keeps its name under any file name.
        QVERIFY(window.openFile(robot("cross.grid")));
        QVERIFY(window.saveProjectAs(m_dir.filePath(QStringLiteral("other.locoproj"))));
        QCOMPARE(window.document()->name(), QStringLiteral("cross"));
    }

    void exportsFromTheFileMenuMatchTheCommandLine()
    {
        LanguageSwitcher languages;
        MainWindow window(*m_settings, languages);
        QVERIFY(window.openFile(robot("snake5.grid")));
        auto *urdf = window.findChild<QAction *>(QStringLiteral("exportUrdfAction"));
        auto *firmware = window.findChild<QAction *>(QStringLiteral("exportFirmwareAction"));
        auto *gaitFile = window.findChild<QAction *>(QStringLiteral("exportGaitAction"));
        QVERIFY(urdf && firmware && gaitFile);
        QVERIFY(urdf->isEnabled());
        // No gait chosen: the built-in wave is what plays, and what is exported.
        QVERIFY(firmware->isEnabled() && gaitFile->isEnabled());

        const auto read = [](const QString &path) {
            QFile f(path);
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        };
        const QString urdfPath = m_dir.filePath(QStringLiteral("snake5.urdf"));
        QVERIFY(window.exports()->exportUrdf(urdfPath).isEmpty());
        QCOMPARE(read(urdfPath), QByteArray::fromStdString(organismToUrdf(*window.document()->organism())));
        auto *mjcf = window.findChild<QAction *>(QStringLiteral("exportMjcfAction"));
        QVERIFY(mjcf && mjcf->isEnabled());
        const QString mjcfPath = m_dir.filePath(QStringLiteral("snake5.xml"));
        QVERIFY(window.exports()->exportMjcf(mjcfPath).isEmpty());
        QCOMPARE(read(mjcfPath), QByteArray::fromStdString(organismToMjcf(*window.document()->organism())));
        const QString builtIn = m_dir.filePath(QStringLiteral("built-in.json"));
        QVERIFY(window.exports()->exportGait(builtIn).isEmpty());
        const auto wavePlayed = loadGaitFile(builtIn.toStdString());
        QVERIFY(wavePlayed);
        QCOMPARE(wavePlayed->parameters, travellingWaveGait(*window.document()->organism()).parameters);

        const Gait wave = travellingWaveGait(*window.document()->organism());
        window.document()->setCurrentGait(window.document()->addGait({QStringLiteral("wave"), wave}));
        QVERIFY(firmware->isEnabled() && gaitFile->isEnabled());
        const QString cPath = m_dir.filePath(QStringLiteral("wave.c"));
        QVERIFY(window.exports()->exportFirmware(cPath).isEmpty());
        QCOMPARE(read(cPath), QByteArray::fromStdString(*gaitToC(wave, "wave")));
        const QString gaitPath = m_dir.filePath(QStringLiteral("wave.json"));
        QVERIFY(window.exports()->exportGait(gaitPath).isEmpty());
        const auto loaded = loadGaitFile(gaitPath.toStdString());
        QVERIFY(loaded);
        QCOMPARE(loaded->parameters, wave.parameters);
        QCOMPARE(loaded->organismHash, wave.organismHash);
    }

    void opensAGaitFileIntoTheProject()
    {
        LanguageSwitcher languages;
        MainWindow window(*m_settings, languages);
        QVERIFY(window.openFile(robot("snake3.grid")));
        Gait gait = gaitFor(*window.document()->organism(), CpgKind::Sine, std::vector<double>(9, 0.1));
        const QString path = m_dir.filePath(QStringLiteral("g.json"));
        QVERIFY(saveGaitFile(gait, path.toStdString()));
        QVERIFY(window.openFile(path));
        QCOMPARE(window.document()->gaits().size(), std::size_t(1));
        QCOMPARE(window.document()->currentGait(), 0);
        QVERIFY(window.document()->gaitFits(0));
        QVERIFY(window.isWindowModified());
    }

    void savesTheGridItWasOpenedFrom()
    {
        LanguageSwitcher languages;
        MainWindow window(*m_settings, languages);
        const QString path = m_dir.filePath(QStringLiteral("mine.grid"));
        QVERIFY(QFile::copy(robot("snake3.grid"), path));
        QVERIFY(window.openFile(path));
        // Drop the last module: one undoable edit, so the title marks it.
        StudioDocument *doc = window.document();
        GridCells after = doc->cells();
        after.erase(std::prev(after.end()));
        doc->undoStack()->push(new SetCellsCommand(doc, doc->cells(), after, QStringLiteral("erase")));
        QVERIFY(window.isWindowModified());
        QVERIFY(window.files()->save());
        QVERIFY(!window.isWindowModified());
        const GridParseResult reread = loadGridFile(path.toStdString());
        QVERIFY(reread.ok());
        QCOMPARE(reread.organism.moduleCount(), 2);
        QCOMPARE(window.currentFile(), QFileInfo(path).absoluteFilePath());
    }

    void savingOnlyTheGridKeepsGaitsUnsaved()
    {
        LanguageSwitcher languages;
        MainWindow window(*m_settings, languages);
        QVERIFY(window.openFile(robot("snake3.grid")));
        window.document()->addGait({QStringLiteral("g"), gaitFor(*window.document()->organism(), CpgKind::Sine,
                                                                   std::vector<double>(9, 0.1))});
        window.document()->markModified();
        const QString path = m_dir.filePath(QStringLiteral("shape-only.grid"));
        QVERIFY(window.files()->saveGrid(path));
        QVERIFY(loadGridFile(path.toStdString()).ok());
        // The gait lives only in the open document: closing must still ask.
        QVERIFY(window.isWindowModified());
    }

    void draftSavesAsGridAndReopensAsDraft()
    {
        LanguageSwitcher languages;
        MainWindow window(*m_settings, languages);
        StudioDocument *doc = window.document();
        GridCells cells;
        cells[{0, 0}] = Orientation{Direction::East, HingeKind::Pitch};
        cells[{0, 2}] = Orientation{Direction::East, HingeKind::Pitch}; // not docked: invalid
        doc->undoStack()->push(new SetCellsCommand(doc, doc->cells(), cells, QStringLiteral("paint")));
        QVERIFY(!doc->organism());
        const QString path = m_dir.filePath(QStringLiteral("draft.grid"));
        QVERIFY(window.files()->saveGrid(path));
        QVERIFY(!window.isWindowModified());
        QVERIFY(!loadGridFile(path.toStdString()).ok());
        acceptNextMessageBox(this);
        QVERIFY(window.openFile(path));
        QCOMPARE(window.document()->cells().size(), std::size_t(2));
    }


    // Issue 24: a physics change was lost without a word. Typed or turned
    // with the arrows, it marks the project, closing asks, undo brings the
    // old value back, and the project keeps the new one exactly.
    void aPhysicsChangeIsAnUnsavedChangeThatTheProjectKeeps()
    {
        LanguageSwitcher languages;
        const QString project = m_dir.filePath(QStringLiteral("T6.locoproj"));
        {
            MainWindow window(*m_settings, languages);
            window.show();
            QVERIFY(QTest::qWaitForWindowExposed(&window));
            QVERIFY(window.openFile(robot("cross.grid")));
            QVERIFY(window.saveProjectAs(project));
            QVERIFY(!window.isWindowModified());
            auto *friction = window.findChild<QDoubleSpinBox *>(QStringLiteral("frictionSpin"));
            QVERIFY(friction);
            QCOMPARE(friction->value(), 1.0);

            // Typed: 1.00 → 0.80.
            friction->setFocus();
            friction->selectAll();
            QTest::keyClicks(friction, QStringLiteral("0.8"));
            QCOMPARE(friction->value(), 0.8);
            QCOMPARE(window.document()->physics().friction, 0.8);
            QVERIFY(window.isWindowModified());
            QVERIFY(window.windowTitle().contains(QStringLiteral("[*]")));
            // Closing asks (Cancel keeps the window).
            QString asked;
            answerNextQuestion(this, QMessageBox::Cancel, &asked);
            QVERIFY(!window.close());
            QVERIFY2(asked.contains(QStringLiteral("unsaved changes")), qPrintable(asked));
            // The keystrokes are one step, and undo restores 1.00.
            auto *undo = window.findChild<QAction *>(QStringLiteral("undoAction"));
            QCOMPARE(undo->text(), QStringLiteral("&Undo Change “Friction”"));
            undo->trigger();
            QCOMPARE(friction->value(), 1.0);
            QCOMPARE(window.document()->physics().friction, 1.0);
            QVERIFY(!window.isWindowModified());

            // With the arrows: two presses, one step.
            QTest::keyClick(friction, Qt::Key_Down);
            QTest::keyClick(friction, Qt::Key_Down);
            QCOMPARE(friction->value(), 0.8);
            QVERIFY(window.isWindowModified());
            QCOMPARE(window.document()->undoStack()->count(), 1);
            // The built-in wave plays with it.
            QTRY_VERIFY(window.simView()->scene() && window.simView()->scene()->config.friction == 0.8);
            QVERIFY(window.files()->save()); // Ctrl+S: back into T6.locoproj
            QVERIFY(!window.isWindowModified());
        }
        MainWindow reopened(*m_settings, languages);
        QVERIFY(reopened.openFile(project));
        QCOMPARE(reopened.document()->physics().friction, 0.8);
        QCOMPARE(reopened.findChild<QDoubleSpinBox *>(QStringLiteral("frictionSpin"))->value(), 0.8);
        QCOMPARE(reopened.simView()->scene()->config.friction, 0.8);
        QVERIFY(!reopened.isWindowModified());
    }

    // The rest of the Optimizer dock is document state too: repeats and
    // the checkpoint file (once forgotten on save) come back with the seed.
    void theWholeOptimizerDockIsKeptByTheProject()
    {
        LanguageSwitcher languages;
        const QString project = m_dir.filePath(QStringLiteral("settings.locoproj"));
        const QString checkpoint = m_dir.filePath(QStringLiteral("run.ckpt"));
        {
            MainWindow window(*m_settings, languages);
            QVERIFY(window.openFile(robot("snake5.grid")));
            window.findChild<QSpinBox *>(QStringLiteral("seedSpin"))->setValue(17);
            window.findChild<QSpinBox *>(QStringLiteral("repeatsSpin"))->setValue(4);
            window.findChild<QLineEdit *>(QStringLiteral("checkpointEdit"))->setText(checkpoint);
            auto *method = window.findChild<QComboBox *>(QStringLiteral("methodCombo"));
            method->setCurrentIndex(method->findData(QStringLiteral("fe-pso")));
            window.findChild<QDoubleSpinBox *>(QStringLiteral("rMinSpin"))->setValue(0.45);
            window.findChild<QDoubleSpinBox *>(QStringLiteral("c1Spin"))->setValue(1.75);
            QVERIFY(window.isWindowModified());
            QVERIFY(window.saveProjectAs(project));
        }
        MainWindow reopened(*m_settings, languages);
        QVERIFY(reopened.openFile(project));
        const OptimizerSettings &back = reopened.document()->settings();
        QCOMPARE(back.request.seed, std::uint64_t(17));
        QCOMPARE(back.repeats, 4);
        QCOMPARE(back.checkpointPath, checkpoint);
        QCOMPARE(back.request.method, std::string("fe-pso"));
        QCOMPARE(back.request.rMin, std::optional<double>(0.45));
        QCOMPARE(back.request.coefficients.c1, std::optional<double>(1.75));
        QCOMPARE(reopened.findChild<QSpinBox *>(QStringLiteral("repeatsSpin"))->value(), 4);
        QCOMPARE(reopened.findChild<QLineEdit *>(QStringLiteral("checkpointEdit"))->text(), checkpoint);
        QCOMPARE(reopened.findChild<QDoubleSpinBox *>(QStringLiteral("rMinSpin"))->value(), 0.45);
        QVERIFY(reopened.optimizerPanel()->form()->values() == back);
        QVERIFY(!reopened.isWindowModified());
    }

    // The firmware C of the built-in wave steps with the document's dt:
    // what the view plays is what is exported.
    void theExportedWaveCarriesTheDocumentsPhysics()
    {
        LanguageSwitcher languages;
        MainWindow window(*m_settings, languages);
        QVERIFY(window.openFile(robot("snake5.grid")));
        window.findChild<QDoubleSpinBox *>(QStringLiteral("dtSpin"))->setValue(0.005);
        window.findChild<QDoubleSpinBox *>(QStringLiteral("gainSpin"))->setValue(7.5);
        const QString cPath = m_dir.filePath(QStringLiteral("wave-dt.c"));
        QVERIFY(window.exports()->exportFirmware(cPath).isEmpty());
        QVERIFY2(readAll(cPath).contains("#define LOCO_GAIT_DT 0.005 "), readAll(cPath).left(2000).constData());
        const QString gaitPath = m_dir.filePath(QStringLiteral("wave-dt.json"));
        QVERIFY(window.exports()->exportGait(gaitPath).isEmpty());
        const auto gait = loadGaitFile(gaitPath.toStdString());
        QVERIFY(gait);
        QCOMPARE(gait->config.dt, 0.005);
        QCOMPARE(gait->config.gain, 7.5);
        QTRY_VERIFY(window.simView()->scene() && window.simView()->scene()->config == gait->config);
        // The robot models take the same physics.
        const QString mjcfPath = m_dir.filePath(QStringLiteral("dt.xml"));
        QVERIFY(window.exports()->exportMjcf(mjcfPath).isEmpty());
        QCOMPARE(readAll(mjcfPath), QByteArray::fromStdString(organismToMjcf(*window.document()->organism(), window.document()->physics())));
        QVERIFY(readAll(mjcfPath) != QByteArray::fromStdString(organismToMjcf(*window.document()->organism())));
    }

    // Issue 24: a recovered project forgot its file, and Save proposed
    // another project's. The prompt names the project; Ctrl+S saves back to
    // it; if it is gone, Save As proposes its name.
    void aRecoveredProjectKeepsItsFile()
    {
        LanguageSwitcher languages;
        const QString folder = m_dir.filePath(QStringLiteral("recovery-files"));
        const QString t6 = m_dir.filePath(QStringLiteral("T6.locoproj"));
        const QString t6b = m_dir.filePath(QStringLiteral("T6b.locoproj"));
        QString orphanCopy;
        {
            MainWindow other(*m_settings, languages);
            QVERIFY(other.openFile(robot("cross.grid")));
            QVERIFY(other.saveProjectAs(t6));
            QVERIFY(other.saveProjectAs(t6b)); // the same robot, named "cross", in two projects
        }
        const QByteArray t6Before = readAll(t6);
        {
            MainWindow crashed(*m_settings, languages);
            QVERIFY(crashed.useRecoveryFolder(folder));
            QVERIFY(crashed.openFile(t6b));
            crashed.findChild<QDoubleSpinBox *>(QStringLiteral("frictionSpin"))->setValue(0.8);
            crashed.writeRecoveryCopy();
            orphanCopy = folder + QStringLiteral("/instance-crashed-1.locoproj");
            // As a crash leaves it: the copy, its lock naming a process that is gone.
            QVERIFY(leaveOrphan(crashed.recoveryPath(), orphanCopy));
            crashed.files()->discardRecoveryCopy();
        }
        QString asked;
        answerNextQuestion(this, QMessageBox::Yes, &asked);
        MainWindow restarted(*m_settings, languages);
        QVERIFY(restarted.useRecoveryFolder(folder));
        QVERIFY(restarted.offerRecovery());
        QVERIFY2(asked.contains(QStringLiteral("“cross”")) && asked.contains(QDir::toNativeSeparators(t6b)),
                 qPrintable(asked));
        QCOMPARE(restarted.document()->physics().friction, 0.8);
        QVERIFY(restarted.isWindowModified());
        QCOMPARE(restarted.currentFile(), QFileInfo(t6b).absoluteFilePath());
        // Ctrl+S: back into T6b, no dialog; T6 is untouched.
        QVERIFY(restarted.files()->save());
        QVERIFY(!restarted.isWindowModified());
        QCOMPARE(readAll(t6), t6Before);
        StudioDocument saved;
        QVERIFY(!ProjectFile::load(t6b, saved));
        QCOMPARE(saved.physics().friction, 0.8);

        // Its file gone: Save As proposes T6b, not a name made from the robot's.
        QVERIFY(QFile::remove(t6b));
        restarted.findChild<QDoubleSpinBox *>(QStringLiteral("frictionSpin"))->setValue(0.7);
        QString proposed;
        QTimer::singleShot(0, this, [&proposed] {
            if (auto *dialog = qobject_cast<QFileDialog *>(QApplication::activeModalWidget())) {
                proposed = dialog->selectedFiles().value(0);
                dialog->reject();
            }
        });
        QVERIFY(!restarted.files()->save());
        QCOMPARE(QFileInfo(proposed).fileName(), QStringLiteral("T6b.locoproj"));
    }

    // Every dock's form keeps the wheel for scrolling: no spin box or combo
    // box in a scrolled dock takes focus, or turns, by the wheel alone,
    // including the failure table's rows built after a robot opens.
    void everyScrolledDockGuardsItsFieldsFromTheWheel()
    {
        LanguageSwitcher languages;
        MainWindow window(*m_settings, languages);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openFile(robot("snake5.grid")));
        int guarded = 0;
        for (QDockWidget *dock : window.findChildren<QDockWidget *>()) {
            dock->raise();
            QCoreApplication::processEvents();
            for (QScrollArea *area : dock->findChildren<QScrollArea *>()) {
                for (QWidget *field : area->widget()->findChildren<QWidget *>()) {
                    if (!qobject_cast<QAbstractSpinBox *>(field) && !qobject_cast<QComboBox *>(field))
                        continue;
                    if (!field->isVisible())
                        continue;
                    QVERIFY2(field->focusPolicy() != Qt::WheelFocus,
                             qPrintable(dock->objectName() + QLatin1Char(' ') + field->metaObject()->className()));
                    ++guarded;
                }
            }
        }
        QVERIFY(guarded > 20);
        QVERIFY(window.failurePanel()->findChildren<QComboBox *>().size() >= 5); // a state per module
    }

    // A settings edit says in the Undo menu which field it changed, in
    // the language of the moment.
    void settingsEditsAreNamedInEitherLanguage()
    {
        LanguageSwitcher languages;
        MainWindow window(*m_settings, languages);
        QVERIFY(window.openFile(robot("snake4.grid")));
        window.findChild<QDoubleSpinBox *>(QStringLiteral("torqueSpin"))->setValue(12);
        auto *undo = window.findChild<QAction *>(QStringLiteral("undoAction"));
        QCOMPARE(undo->text(), QStringLiteral("&Undo Change “Motor torque limit”"));
        QVERIFY(languages.setLanguage(QStringLiteral("cs")));
        QTRY_COMPARE(menuTitles(window).value(0), QStringLiteral("&Soubor"));
        QCOMPARE(undo->text(), QStringLiteral("&Zpět Změnit „Mez točivého momentu motoru“"));
        QVERIFY(languages.setLanguage(QStringLiteral("en")));
        QTRY_COMPARE(menuTitles(window).value(0), QStringLiteral("&File"));
    }

private:
    QTemporaryDir m_dir;
    std::unique_ptr<QSettings> m_settings;
};

QTEST_MAIN(TestMainWindow)
#include "test_mainwindow.moc"
