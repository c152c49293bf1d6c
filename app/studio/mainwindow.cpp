// SPDX-License-Identifier: GPL-3.0-or-later
#include "mainwindow.h"

#include "hardware/calibratedialog.h"
#include "hardware/trialbox.h"

#include "editor/organismeditor.h"
#include "document/describedcommand.h"
#include "editor/shapelibrary.h"
#include "failures/failurepanel.h"
#include "gaits/gaittable.h"
#include "gaits/parametereditor.h"
#include "failures/signalsplot.h"
#include "hardware/hardwarepanel.h"
#include "clip/clipexportdialog.h"
#include "render/clipencoder.h"
#include "documentexports.h"
#include "documentfiles.h"
#include "languageswitcher.h"
#include "userguide.h"
#include "optimizer/optimizerpanel.h"
#include "optimizer/progressplot.h"
#include "recentfiles.h"
#include "document/studiodocument.h"
#include "verticalscrollarea.h"
#include "view3d/playbackbar.h"
#include "view3d/simview.h"
#include "refine/refinedialog.h"
#include "shapes/suggestshapesdialog.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QMap>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>
#include <QWhatsThis>

#include <algorithm>

namespace loco {

QString MainWindow::robotsDirectory()
{
    // Installed: the robot library next to the binary (share/locostudio);
    // run from a build tree: the sources' robots.
    for (const QString &candidate : {QCoreApplication::applicationDirPath() + QStringLiteral("/" LOCO_INSTALLED_DATA "/robots"),
                                     QStringLiteral(LOCO_SOURCE_DIR "/robots")})
        if (QFileInfo(candidate).isDir())
            return QDir::cleanPath(candidate);
    return QStringLiteral("robots");
}

MainWindow::MainWindow(QSettings &settings, LanguageSwitcher &languages, QWidget *parent)
    : QMainWindow(parent), m_settings(settings), m_languages(languages), m_recent(new RecentFiles(settings)),
      m_document(new StudioDocument(this)), m_files(new DocumentFiles(m_document, m_recent, this))
{
    setObjectName(QStringLiteral("MainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/icons/locostudio.svg")));
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);

    auto *central = new QWidget(this);
    auto *layout = new QVBoxLayout(central);
    layout->setContentsMargins(0, 0, 0, 0);
    m_view = new SimView(m_document, central);
    layout->addWidget(m_view, 1);
    layout->addWidget(new PlaybackBar(m_view, central));
    setCentralWidget(central);

    createDocks();
    createActions();
    createMenusAndToolbar();
    connectPanels();

    m_speedLabel = new QLabel(this);
    m_fpsLabel = new QLabel(this);
    m_robotLabel = new QLabel(this);
    statusBar()->addWidget(m_robotLabel, 1);
    statusBar()->addPermanentWidget(m_speedLabel);
    statusBar()->addPermanentWidget(m_fpsLabel);

    m_recoveryTimer = new QTimer(this);
    m_recoveryTimer->setInterval(60 * 1000);
    connect(m_recoveryTimer, &QTimer::timeout, m_files, &DocumentFiles::writeRecoveryCopy);
    m_recoveryTimer->start();

    retranslateUi();
    updateRecentMenu();
    // A first start fills most of the screen; later starts restore the layout.
    if (const QScreen *screen = QGuiApplication::primaryScreen())
        resize(screen->availableGeometry().size() * 0.92);
    resizeDocks({m_organismDock, m_optimizerDock}, {340, 400}, Qt::Horizontal);
    // The plots get about a quarter of the height: 260 px on a desktop, less on a laptop.
    resizeDocks({m_progressDock}, {std::clamp(height() * 28 / 100, 180, 260)}, Qt::Vertical);
    restoreLayout();
}

MainWindow::~MainWindow()
{
    // The document (a child) goes later with QWidget's children; its undo
    // stack's last signals must not reach this half-destroyed window.
    disconnect(m_document->undoStack(), nullptr, this, nullptr);
    delete m_recent;
}

QDockWidget *MainWindow::addDock(QWidget *content, const QString &objectName, Qt::DockWidgetArea area,
                                 bool ownScrolling)
{
    auto *dock = new QDockWidget(this);
    dock->setObjectName(objectName); // saveState() keys the layout by it
    if (area == Qt::BottomDockWidgetArea || ownScrolling) {
        dock->setWidget(content); // plots shrink to fit themselves
    } else {
        dock->setWidget(new VerticalScrollArea(content, dock));
    }
    addDockWidget(area, dock);
    return dock;
}

void MainWindow::createDocks()
{
    auto *organism = new QWidget(this);
    auto *organismLayout = new QVBoxLayout(organism);
    m_editor = new OrganismEditor(m_document, organism);
    // The library and Suggest shapes… share the lower pane: the button takes
    // its height from the list, never from the grid.
    auto *shapes = new QWidget(organism);
    auto *shapesLayout = new QVBoxLayout(shapes);
    shapesLayout->setContentsMargins(0, 0, 0, 0);
    m_library = new ShapeLibrary(robotsDirectory(), shapes);
    m_suggestShapes = new QPushButton(shapes);
    m_suggestShapes->setObjectName(QStringLiteral("SuggestShapesButton"));
    connect(m_suggestShapes, &QPushButton::clicked, this, &MainWindow::suggestShapes);
    // Above the list: in view whenever any of the library is, on a laptop too.
    shapesLayout->addWidget(m_suggestShapes);
    shapesLayout->addWidget(m_library, 1);
    auto *split = new QSplitter(Qt::Vertical, organism);
    split->addWidget(m_editor);
    split->addWidget(shapes);
    split->setStretchFactor(0, 3);
    split->setChildrenCollapsible(false); // a short screen scrolls the dock, never hides the grid
    organismLayout->addWidget(split, 1);
    m_organismDock = addDock(organism, QStringLiteral("OrganismDock"), Qt::LeftDockWidgetArea);

    m_optimizer = new OptimizerPanel(this);
    m_optimizer->setDocument(m_document);
    m_optimizerDock = addDock(m_optimizer, QStringLiteral("OptimizerDock"), Qt::RightDockWidgetArea, true);
    m_failures = new FailurePanel(m_document, this);
    m_failuresDock = addDock(m_failures, QStringLiteral("FailuresDock"), Qt::RightDockWidgetArea);
    tabifyDockWidget(m_optimizerDock, m_failuresDock);

    auto *gaits = new QWidget(this);
    auto *gaitsLayout = new QVBoxLayout(gaits);
    m_gaits = new GaitTable(m_document, gaits);
    m_parameters = new ParameterEditor(m_document, gaits);
    gaitsLayout->addWidget(m_gaits, 1); // the table compares gaits: as much room as the parameters
    gaitsLayout->addWidget(m_parameters, 1);
    m_gaitsDock = addDock(gaits, QStringLiteral("GaitsDock"), Qt::RightDockWidgetArea);
    tabifyDockWidget(m_failuresDock, m_gaitsDock);
    m_hardware = new HardwarePanel(m_document, m_settings, this);
    m_hardwareDock = addDock(m_hardware, QStringLiteral("HardwareDock"), Qt::RightDockWidgetArea);
    tabifyDockWidget(m_gaitsDock, m_hardwareDock);
    m_optimizerDock->raise(); // the first tab a new user needs

    m_progress = new ProgressPlot(this);
    m_progress->setDocument(m_document);
    m_optimizer->setProgressPlot(m_progress);
    m_progressDock = addDock(m_progress, QStringLiteral("ProgressDock"), Qt::BottomDockWidgetArea);
    m_signals = new SignalsPlot(m_document, this);
    m_signalsDock = addDock(m_signals, QStringLiteral("SignalsDock"), Qt::BottomDockWidgetArea);
    tabifyDockWidget(m_progressDock, m_signalsDock);
    m_progressDock->raise();
    // Lists can shrink (they scroll): the window must fit a laptop screen.
    for (QWidget *w : {static_cast<QWidget *>(m_library), static_cast<QWidget *>(m_gaits)}) {
        w->setMinimumSize(160, 80);
        w->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Ignored);
    }
    // Plots shrink to the least that still shows their axes and legends
    // (their own minimum), never below: a shorter dock would cut the x axis off.
    for (QWidget *w : {static_cast<QWidget *>(m_progress), static_cast<QWidget *>(m_signals)})
        w->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
}

void MainWindow::createActions()
{
    auto action = [this](const char *icon, QKeySequence shortcut, auto slot) {
        auto *a = new QAction(QIcon::fromTheme(QLatin1String(icon)), QString(), this);
        if (!shortcut.isEmpty())
            a->setShortcut(shortcut);
        connect(a, &QAction::triggered, this, slot);
        return a;
    };
    m_newAction = action("document-new", QKeySequence::New, [this] { m_files->newProject(); });
    m_openAction = action("document-open", QKeySequence::Open, [this] { m_files->chooseAndOpen(robotsDirectory()); });
    m_saveAction = action("document-save", QKeySequence::Save, [this] { m_files->save(); });
    m_saveAsAction = action("document-save-as", QKeySequence::SaveAs, [this] { m_files->saveAs(); });
    m_clearRecentAction = action("edit-clear", QKeySequence(), [this] {
        m_recent->clear();
        updateRecentMenu();
    });
    m_quitAction = action("application-exit", QKeySequence::Quit, [this] { close(); });
    m_quitAction->setMenuRole(QAction::QuitRole);

    // Not QUndoStack's own actions: they keep the prefix of the language they
    // were made in; these say "Undo …" in the current one.
    QUndoStack *stack = m_document->undoStack();
    m_undoAction = action("edit-undo", QKeySequence::Undo, [stack] { stack->undo(); });
    m_redoAction = action("edit-redo", QKeySequence::Redo, [stack] { stack->redo(); });
    m_undoAction->setObjectName(QStringLiteral("undoAction"));
    m_redoAction->setObjectName(QStringLiteral("redoAction"));
    connect(stack, &QUndoStack::canUndoChanged, m_undoAction, &QAction::setEnabled);
    connect(stack, &QUndoStack::canRedoChanged, m_redoAction, &QAction::setEnabled);
    connect(stack, &QUndoStack::undoTextChanged, this, &MainWindow::updateUndoTexts);
    connect(stack, &QUndoStack::redoTextChanged, this, &MainWindow::updateUndoTexts);
    m_undoAction->setEnabled(stack->canUndo());
    m_redoAction->setEnabled(stack->canRedo());

    m_playAction = action("media-playback-start", QKeySequence(Qt::CTRL | Qt::Key_Space), [this] { m_view->togglePlaying(); });
    m_playAction->setObjectName(QStringLiteral("playAction"));
    m_playAction->setCheckable(true);
    m_restartAction = action("media-skip-backward", QKeySequence(Qt::CTRL | Qt::Key_Home), [this] { m_view->restart(); });
    m_resetCameraAction = action("zoom-original", QKeySequence(Qt::CTRL | Qt::Key_0), [this] { m_view->resetCamera(); });
    m_exportClipAction = action("video-x-generic", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E), [this] { exportClip(); });
    m_calibrateAction = action("", QKeySequence(), [this] { calibrate(); });
    m_calibrateAction->setObjectName(QStringLiteral("calibrateAction"));
    m_calibrateAction->setEnabled(false);
    m_exports = new DocumentExports(m_document, this);
    m_exportUrdfAction = action("document-export", QKeySequence(), [this] { m_exports->chooseAndExportUrdf(); });
    m_exportMjcfAction = action("document-export", QKeySequence(), [this] { m_exports->chooseAndExportMjcf(); });
    m_exportFirmwareAction = action("text-x-csrc", QKeySequence(), [this] { m_exports->chooseAndExportFirmware(); });
    m_exportGaitAction = action("document-save-as", QKeySequence(), [this] { m_exports->chooseAndExportGait(); });
    m_exportUrdfAction->setObjectName(QStringLiteral("exportUrdfAction"));
    m_exportMjcfAction->setObjectName(QStringLiteral("exportMjcfAction"));
    m_exportFirmwareAction->setObjectName(QStringLiteral("exportFirmwareAction"));
    m_exportGaitAction->setObjectName(QStringLiteral("exportGaitAction"));

    m_guideAction = action("help-contents", QKeySequence::HelpContents, [this] { showUserGuide(); });
    m_guideAction->setObjectName(QStringLiteral("userGuideAction"));
    m_whatsThisAction = QWhatsThis::createAction(this);
    m_whatsThisAction->setObjectName(QStringLiteral("whatsThisAction"));
    m_aboutAction = action("help-about", QKeySequence(), [this] { showAbout(); });
    m_aboutAction->setMenuRole(QAction::AboutRole);
    m_aboutQtAction = new QAction(this);
    m_aboutQtAction->setMenuRole(QAction::AboutQtRole);
    connect(m_aboutQtAction, &QAction::triggered, qApp, &QApplication::aboutQt);

    m_languageGroup = new QActionGroup(this);
    m_englishAction = new QAction(m_languageGroup);
    m_englishAction->setData(QStringLiteral("en"));
    m_czechAction = new QAction(m_languageGroup);
    m_czechAction->setData(QStringLiteral("cs"));
    for (QAction *a : m_languageGroup->actions()) {
        a->setCheckable(true);
        a->setChecked(a->data().toString() == m_languages.language());
        connect(a, &QAction::triggered, this, [this, a] { selectLanguage(a->data().toString()); });
    }
}

void MainWindow::createMenusAndToolbar()
{
    m_fileMenu = menuBar()->addMenu(QString());
    m_fileMenu->addActions({m_newAction, m_openAction});
    m_recentMenu = m_fileMenu->addMenu(QString());
    m_fileMenu->addSeparator();
    m_fileMenu->addActions({m_saveAction, m_saveAsAction});
    m_exportMenu = m_fileMenu->addMenu(QString());
    m_exportMenu->addActions({m_exportUrdfAction, m_exportMjcfAction, m_exportFirmwareAction, m_exportGaitAction});
    m_exportMenu->addSeparator();
    m_exportMenu->addAction(m_gaits->exportCsvAction()); // the Gaits dock's, as sorted there
    m_fileMenu->addSeparator();
    m_fileMenu->addAction(m_quitAction);

    m_editMenu = menuBar()->addMenu(QString());
    m_editMenu->addActions({m_undoAction, m_redoAction});

    m_viewMenu = menuBar()->addMenu(QString());
    m_viewMenu->addActions({m_playAction, m_restartAction, m_resetCameraAction, m_view->measureAction(),
                            m_view->numbersAction()});
    // A view preference like the window layout: kept in the settings, never in the project.
    const QString numbersKey = QStringLiteral("view/moduleNumbers");
    m_view->setShowModuleNumbers(m_settings.value(numbersKey, true).toBool());
    connect(m_view->numbersAction(), &QAction::toggled, this,
            [this, numbersKey](bool on) { m_settings.setValue(numbersKey, on); });
    m_viewMenu->addSeparator();
    m_viewMenu->addAction(m_exportClipAction);
    m_viewMenu->addSeparator();
    for (QDockWidget *dock : {m_organismDock, m_optimizerDock, m_failuresDock, m_gaitsDock, m_hardwareDock, m_progressDock,
                              m_signalsDock})
        m_viewMenu->addAction(dock->toggleViewAction());

    m_hardwareMenu = menuBar()->addMenu(QString());
    m_hardwareMenu->addAction(m_calibrateAction);
    m_refineAction = m_hardwareMenu->addAction(QString(), this, &MainWindow::refineOnRobot);
    m_refineAction->setObjectName(QStringLiteral("RefineOnRobotAction"));

    m_settingsMenu = menuBar()->addMenu(QString());
    m_languageMenu = m_settingsMenu->addMenu(QString());
    m_languageMenu->addActions(m_languageGroup->actions());

    m_helpMenu = menuBar()->addMenu(QString());
    m_helpMenu->addActions({m_guideAction, m_whatsThisAction});
    m_helpMenu->addSeparator();
    m_helpMenu->addActions({m_aboutAction, m_aboutQtAction});

    m_toolbar = addToolBar(QString());
    m_toolbar->setObjectName(QStringLiteral("MainToolbar"));
    m_toolbar->addActions({m_newAction, m_openAction, m_saveAction});
    m_toolbar->addSeparator();
    m_toolbar->addActions({m_undoAction, m_redoAction});
    m_toolbar->addSeparator();
    m_toolbar->addActions({m_playAction, m_restartAction, m_resetCameraAction});
    m_toolbar->addSeparator();
    // Esc works anywhere in the window while a robot is connected.
    addAction(m_hardware->emergencyStopAction());
    m_toolbar->addAction(m_hardware->emergencyStopAction());
}

void MainWindow::connectPanels()
{
    connect(m_library, &ShapeLibrary::shapeChosen, this, [this](const QString &path) { openFile(path); });
    connect(m_editor, &OrganismEditor::moduleFailureToggleRequested, m_failures, &FailurePanel::cycleFailure);
    connect(m_editor, &OrganismEditor::statusMessage, this, [this](const QString &m) { statusBar()->showMessage(m, 4000); });
    connect(m_view, &SimView::moduleFailureToggleRequested, m_failures, &FailurePanel::cycleFailure);
    connect(m_view, &SimView::moduleFailureChosen, m_failures, &FailurePanel::setModuleFailure);
    connect(m_hardware, &HardwarePanel::robotFaultsChanged, m_failures, &FailurePanel::setRobotFaults);
    connect(m_hardware, &HardwarePanel::diagnosisReceived, m_failures, &FailurePanel::setRobotDiagnosis);
    connect(m_hardware, &HardwarePanel::diagnosisCleared, m_failures, &FailurePanel::clearRobotDiagnosis);
    connect(m_hardware, &HardwarePanel::statusChanged, this, [this](const QString &m) { statusBar()->showMessage(m, 6000); });
    connect(m_hardware, &HardwarePanel::connectionChanged, m_calibrateAction, &QAction::setEnabled);
    connect(m_view, &SimView::statsChanged, this, [this](double realtime, double fps) {
        m_speedLabel->setText(tr("Simulation %1× real time").arg(realtime, 0, 'f', realtime < 10 ? 1 : 0));
        m_fpsLabel->setText(tr("%1 frames/s").arg(fps, 0, 'f', 0));
    });
    connect(m_view, &SimView::playingChanged, m_playAction, &QAction::setChecked);
    m_playAction->setChecked(m_view->isPlaying());
    connect(m_optimizer, &OptimizerPanel::bestGaitChanged, this, [this](const Gait &gait) { m_view->setOverrideGait(gait); });
    // The run's gait and record reach the document as an undo step (the panel's).
    connect(m_optimizer, &OptimizerPanel::runFinished, this, [this] { m_view->setOverrideGait(std::nullopt); });
    connect(m_optimizer, &OptimizerPanel::errorOccurred, this,
            [this](const QString &message) { QMessageBox::warning(this, tr("Optimization"), message); });
    connect(m_failures, &FailurePanel::trainForScenariosRequested, this, [this](const std::vector<FailureScenario> &s) {
        m_optimizer->setTrainingScenarios(s);
        m_optimizerDock->raise();
        statusBar()->showMessage(tr("The optimizer will train on %n scenario(s).", nullptr, static_cast<int>(s.size())), 5000);
    });
    connect(m_files, &DocumentFiles::recentFilesChanged, this, &MainWindow::updateRecentMenu);
    connect(m_files, &DocumentFiles::titleChanged, this, &MainWindow::updateTitle);
    connect(m_files, &DocumentFiles::statusMessage, statusBar(), &QStatusBar::showMessage);
    connect(m_document->undoStack(), &QUndoStack::cleanChanged, this, [this](bool clean) { setWindowModified(!clean); });
    connect(m_document, &StudioDocument::organismChanged, this, &MainWindow::updateTitle);
    for (auto changed : {&StudioDocument::organismChanged, &StudioDocument::gaitsChanged})
        connect(m_document, changed, this, &MainWindow::updateExportActions);
    connect(m_document, &StudioDocument::currentGaitChanged, this, &MainWindow::updateExportActions);
    connect(m_exports, &DocumentExports::statusMessage, statusBar(), &QStatusBar::showMessage);
    // Failure edits go through the undo stack, which keeps the dirty flag.
    connect(m_document, &StudioDocument::gaitsChanged, this, &MainWindow::updateTitle);
}

// Enabled when there is something to export; the tooltip says why not.
void MainWindow::updateExportActions()
{
    const QString noUrdf = m_exports->whyNoUrdf(), noGait = m_exports->whyNoGait();
    m_exportUrdfAction->setEnabled(noUrdf.isEmpty());
    m_exportMjcfAction->setEnabled(noUrdf.isEmpty());
    m_exportMjcfAction->setToolTip(noUrdf.isEmpty() ? tr("A ready MuJoCo model (free root, ground, actuators), as loco "
                                                         "export mjcf writes it")
                                                    : noUrdf);
    m_exportUrdfAction->setToolTip(noUrdf.isEmpty() ? tr("The robot for ROS and MuJoCo, as loco export urdf writes it") : noUrdf);
    for (QAction *a : {m_exportFirmwareAction, m_exportGaitAction})
        a->setEnabled(noGait.isEmpty());
    m_exportFirmwareAction->setToolTip(noGait.isEmpty() ? tr("The gait's CPG as one C99 file for module firmware, as loco export c writes it") : noGait);
    m_exportGaitAction->setToolTip(noGait.isEmpty() ? tr("The gait as a JSON file for loco and other projects") : noGait);
}

// The Edit menu names the step ("Undo Change “Seed”"); the toolbar keeps
// its fixed "Undo" and "Redo" (the actions' icon texts) and names the step
// in the tooltip, so its buttons never move as the texts change.
void MainWindow::updateUndoTexts()
{
    const QUndoStack *stack = m_document->undoStack();
    m_undoAction->setText(stack->canUndo() ? tr("&Undo %1").arg(stack->undoText()) : tr("&Undo"));
    m_redoAction->setText(stack->canRedo() ? tr("&Redo %1").arg(stack->redoText()) : tr("&Redo"));
    m_undoAction->setToolTip(stack->canUndo() ? tr("Undo %1 (Ctrl+Z)").arg(stack->undoText())
                                              : tr("Undo the last edit (Ctrl+Z)"));
    m_redoAction->setToolTip(stack->canRedo() ? tr("Redo %1 (Ctrl+Shift+Z)").arg(stack->redoText())
                                              : tr("Redo (Ctrl+Shift+Z)"));
}

void MainWindow::retranslateUi()
{
    // Edits already on the stack are named again in the new language.
    QUndoStack *stack = m_document->undoStack();
    for (int i = 0; i < stack->count(); ++i)
        if (auto *command = dynamic_cast<DescribedCommand *>(const_cast<QUndoCommand *>(stack->command(i))))
            command->retranslate();
    updateUndoTexts();
    m_fileMenu->setTitle(tr("&File"));
    m_newAction->setText(tr("&New Project"));
    m_newAction->setToolTip(tr("Start a new, empty project (Ctrl+N)"));
    m_openAction->setText(tr("&Open…"));
    m_openAction->setToolTip(tr("Open a robot (.grid) or a project (.locoproj) (Ctrl+O)"));
    m_recentMenu->setTitle(tr("Open &Recent"));
    m_clearRecentAction->setText(tr("&Clear List"));
    m_saveAction->setText(tr("&Save"));
    m_saveAction->setToolTip(tr("Save the project, or the robot file it came from (Ctrl+S)"));
    m_saveAsAction->setText(tr("Save &As…"));
    m_saveAsAction->setToolTip(tr("Save as a project (.locoproj) or as a robot file (.grid) (Ctrl+Shift+S)"));
    m_quitAction->setText(tr("&Quit"));
    m_editMenu->setTitle(tr("&Edit"));
    m_undoAction->setIconText(tr("Undo"));
    m_redoAction->setIconText(tr("Redo"));
    m_viewMenu->setTitle(tr("&View"));
    m_playAction->setText(tr("&Play"));
    m_playAction->setToolTip(tr("Play or pause the simulation (Ctrl+Space)"));
    m_restartAction->setText(tr("&Restart"));
    m_restartAction->setToolTip(tr("Restart the gait from the start pose (Ctrl+Home)"));
    m_resetCameraAction->setText(tr("Reset &Camera"));
    m_resetCameraAction->setToolTip(tr("Frame the robot again (Ctrl+0)"));
    m_exportClipAction->setText(tr("Export &Clip…"));
    m_hardwareMenu->setTitle(tr("&Hardware"));
    m_calibrateAction->setText(tr("&Calibrate…"));
    m_calibrateAction->setToolTip(tr("Fit the simulator's physics to the connected robot (test motions, a minute)"));
    m_exportMenu->setTitle(tr("&Export"));
    m_exportUrdfAction->setText(tr("Robot as &URDF…"));
    m_exportMjcfAction->setText(tr("Robot as &MuJoCo Model…"));
    m_exportFirmwareAction->setText(tr("Current Gait as &Firmware C…"));
    m_exportGaitAction->setText(tr("Current &Gait File…"));
    updateExportActions();
    m_exportClipAction->setToolTip(ClipEncoder::isAvailable()
                                       ? tr("Save the gait in the view as an animated GIF or MP4 (Ctrl+Shift+E)")
                                       : tr("Exporting clips needs ffmpeg: install Debian's ffmpeg package"));
    m_refineAction->setText(tr("&Refine on robot…"));
    m_suggestShapes->setText(tr("Suggest shapes…"));
    m_suggestShapes->setToolTip(tr("Search robot shapes and their gaits together, with failures in the score if you "
                                   "like; double-click a suggestion to open it in a new window"));
    m_settingsMenu->setTitle(tr("&Settings"));
    m_languageMenu->setTitle(tr("&Language"));
    m_englishAction->setText(tr("English"));
    m_czechAction->setText(tr("Čeština"));
    m_helpMenu->setTitle(tr("&Help"));
    m_guideAction->setText(tr("LocoStudio &User Guide"));
    m_guideAction->setToolTip(tr("A short guide to the studio (F1)"));
    // Qt names its own action once, when it is made: name it again in this
    // language from Qt's own catalogue (qtbase_LANG.qm, LanguageSwitcher),
    // not ours (a context in a variable keeps lupdate from copying it here).
    static const char *const qtContext = "QWhatsThisAction";
    m_whatsThisAction->setText(QCoreApplication::translate(qtContext, "What's This?"));
    if (m_guide)
        m_guide->showLanguage(m_languages.language());
    // Shift+F1, then a click on a dock: what it is for.
    const std::pair<QDockWidget *, QString> whatsThis[] = {
        {m_organismDock, tr("<b>Organism</b>: draw the robot on the grid (left click places, right click "
                            "erases, R rotates) or pick a shape from the library below; Suggest shapes… searches "
                            "shapes and their gaits together and lists the best.")},
        {m_optimizerDock, tr("<b>Optimizer</b>: tune the CPG's parameters with PSO, GA, their fitness-estimation "
                             "variants, CMA-ES or the hybrid. The best gait lands in the Gaits dock.")},
        {m_failuresDock, tr("<b>Failures</b>: mark modules stuck, limp or weak; evaluate every combination of at "
                            "most K stuck modules into the failure map; train for the current failures.")},
        {m_gaitsDock, tr("<b>Gaits</b>: the project's gaits and their parameters; the selected one plays "
                         "in the 3D view and is the one pushed to a robot.")},
        {m_hardwareDock, tr("<b>Hardware</b>: connect to a robot, push the selected gait, start, stop, "
                            "emergency-stop (Esc) and compare its telemetry with the simulation.")},
        {m_progressDock, tr("<b>Progress</b>: best and mean fitness of every run by true evaluations.")},
        {m_signalsDock, tr("<b>Signals</b>: each module's target and actual hinge angle over time, with "
                           "their spectra and the highest frequency the hinge can follow.")},
    };
    for (const auto &[dock, text] : whatsThis)
        dock->widget()->setWhatsThis(text);
    m_view->setWhatsThis(tr("<b>3D view</b>: the robot in the physics simulation. Drag to orbit, wheel to zoom, "
                            "Space to play; M shows its trail and the distance, heading and fitness read-outs; "
                            "Ctrl+click or right-click a module to fail it."));
    m_aboutAction->setText(tr("&About LocoStudio"));
    m_aboutQtAction->setText(tr("About &Qt"));
    m_toolbar->setWindowTitle(tr("Main Toolbar"));
    m_organismDock->setWindowTitle(tr("Organism"));
    m_optimizerDock->setWindowTitle(tr("Optimizer"));
    m_failuresDock->setWindowTitle(tr("Failures"));
    m_gaitsDock->setWindowTitle(tr("Gaits"));
    m_hardwareDock->setWindowTitle(tr("Hardware"));
    m_progressDock->setWindowTitle(tr("Progress"));
    m_signalsDock->setWindowTitle(tr("Signals"));
    updateRecentMenu();
    updateTitle();
}

void MainWindow::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QMainWindow::changeEvent(event);
}

void MainWindow::updateTitle()
{
    const QString name = m_document->name().isEmpty() ? tr("Untitled") : m_document->name();
    setWindowTitle(tr("%1[*] — LocoStudio").arg(name));
    setWindowModified(!m_document->undoStack()->isClean());
    const auto &organism = m_document->organism();
    m_robotLabel->setText(organism ? tr("Modules: %1 · hash %2")
                                         .arg(organism->moduleCount())
                                         .arg(QString::fromStdString(organism->contentHash().substr(0, 12)))
                                   : tr("The robot is not valid yet"));
}

void MainWindow::updateRecentMenu()
{
    if (!m_recentMenu)
        return;
    m_recentMenu->clear();
    const QStringList files = m_recent->files();
    QMap<QString, int> sameName;
    for (const QString &path : files)
        ++sameName[QFileInfo(path).fileName()];
    for (int i = 0; i < files.size(); ++i) {
        const QString path = files.at(i);
        const QFileInfo info(path);
        // Files of the same name are told apart by their folder.
        const QString shown = sameName.value(info.fileName()) > 1
                                  ? tr("%1 (in %2)").arg(info.fileName(), QDir::toNativeSeparators(info.absolutePath()))
                                  : info.fileName();
        QAction *a = m_recentMenu->addAction(tr("&%1 %2").arg(i + 1).arg(shown));
        a->setToolTip(path);
        a->setStatusTip(path);
        connect(a, &QAction::triggered, this, [this, path] { openFile(path); });
    }
    if (files.isEmpty())
        m_recentMenu->addAction(tr("No recent files"))->setEnabled(false);
    m_recentMenu->addSeparator();
    m_recentMenu->addAction(m_clearRecentAction);
    m_clearRecentAction->setEnabled(!files.isEmpty());
}

bool MainWindow::openFile(const QString &path)
{
    return m_files->open(path);
}

bool MainWindow::openGaitFile(const QString &path)
{
    return m_files->openGait(path);
}

bool MainWindow::saveProjectAs(const QString &path)
{
    return m_files->saveProject(path);
}

QString MainWindow::currentFile() const
{
    return m_files->currentFile();
}

void MainWindow::setRecoveryPath(const QString &path)
{
    m_files->setRecoveryPath(path);
}

QString MainWindow::defaultRecoveryFolder()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/recovery");
}

bool MainWindow::useRecoveryFolder(const QString &folder)
{
    m_files->setRecoveryStore(nullptr);
    m_recovery = std::make_unique<RecoveryStore>(folder);
    if (!m_recovery->claim()) {
        m_recovery.reset();
        return false;
    }
    m_files->setRecoveryStore(m_recovery.get());
    return true;
}

QString MainWindow::recoveryPath() const
{
    return m_files->recoveryPath();
}

void MainWindow::writeRecoveryCopy()
{
    m_files->writeRecoveryCopy();
}

bool MainWindow::offerRecovery()
{
    return m_files->offerRecovery();
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (!m_files->maybeSave()) {
        event->ignore();
        return;
    }
    saveLayout();
    m_files->discardRecoveryCopy();
    event->accept();
}

void MainWindow::restoreLayout()
{
    restoreGeometry(m_settings.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(m_settings.value(QStringLiteral("window/state")).toByteArray());
    // A layout saved on a larger screen must still fit this one.
    if (const QScreen *current = screen()) {
        const QRect available = current->availableGeometry();
        const QSize frame = frameGeometry().size() - size();
        resize(size().boundedTo(available.size() - frame));
        if (!available.contains(frameGeometry()))
            move(available.topLeft());
    }
}

void MainWindow::saveLayout()
{
    m_settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    m_settings.setValue(QStringLiteral("window/state"), saveState());
}

void MainWindow::calibrate()
{
    auto *dialog = new CalibrateDialog(m_document, m_hardware->client(), m_hardware->trialBox()->poseUrl(), this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->open();
}

void MainWindow::exportClip()
{
    const auto scene = m_document->playedScene();
    if (!scene) {
        statusBar()->showMessage(tr("Nothing is playing: the robot is not valid yet."), 5000);
        return;
    }
    Gait gait = scene->gait.gait;
    gait.duration = scene->duration;
    ClipExportDialog dialog(scene->organism, gait, scene->failures, scene->config, m_view->camera(), m_view->size(), this);
    connect(&dialog, &ClipExportDialog::exported, this,
            [this](const QString &file) { statusBar()->showMessage(tr("Saved the clip %1").arg(file), 6000); });
    dialog.exec();
}

void MainWindow::showUserGuide()
{
    if (!m_guide)
        m_guide = new UserGuide(this);
    m_guide->showLanguage(m_languages.language());
    m_guide->show();
    m_guide->raise();
}

QString MainWindow::aboutText() const
{
    return tr("<h3>LocoStudio %1</h3>"
              "<p>A studio for modular-robot locomotion: design robots of cube modules, "
              "simulate them, optimize the central pattern generators that drive them, "
              "and push the gaits to real robots.</p>"
              "<p>The method follows the diploma thesis <i>Locomotion Generation for "
              "Modular Robots</i> (CTU Prague, 2015).</p>")
               .arg(QStringLiteral(LOCO_VERSION))
           + tr("<p>LocoStudio is free software: you may redistribute and modify it under the GNU General Public "
                "License, version 3 or (at your option) any later version (GPL-3.0-or-later; it links QCustomPlot, "
                "which is under that licence). It comes with no warranty. The licence text is in the file LICENSE; "
                "see <a href=\"https://www.gnu.org/licenses/\">gnu.org/licenses</a>.</p>");
}

void MainWindow::showAbout()
{
    QMessageBox::about(this, tr("About LocoStudio"), aboutText());
}

void MainWindow::selectLanguage(const QString &code)
{
    if (m_languages.setLanguage(code))
        m_settings.setValue(QStringLiteral("language"), code);
    for (QAction *a : m_languageGroup->actions())
        a->setChecked(a->data().toString() == m_languages.language());
}

void MainWindow::refineOnRobot()
{
    const int gait = m_document->currentGait();
    if (gait < 0 || !m_document->gaitFits(gait)) {
        statusBar()->showMessage(tr("Select a gait of this robot to refine it on the robot."), 6000);
        return;
    }
    auto *dialog = new RefineDialog(m_document, gait, m_hardware->urlBox()->currentText(), this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->show();
}

SuggestShapesDialog *MainWindow::shapesDialog()
{
    if (!m_shapesDialog) {
        m_shapesDialog = new SuggestShapesDialog(m_document, this);
        connect(m_shapesDialog, &SuggestShapesDialog::openShapeRequested, this,
                [this](const StudioDocument::Content &content) { openInNewWindow(content); });
    }
    return m_shapesDialog;
}

void MainWindow::suggestShapes()
{
    shapesDialog()->show();
    m_shapesDialog->raise();
}

// A window in this process, not a second studio: the shape and its gait
// pass as values (no file written for the hand-over, nothing to clean up),
// it opens at once, and it shares the language and settings of this one.
MainWindow *MainWindow::openInNewWindow(const StudioDocument::Content &content)
{
    auto *window = new MainWindow(m_settings, m_languages);
    window->setAttribute(Qt::WA_DeleteOnClose);
    window->document()->replace(content);
    // Saved nowhere yet: the title shows it and closing asks, as for any unsaved work.
    window->document()->markModified();
    window->updateTitle();
    if (m_recovery)
        window->useRecoveryFolder(m_recovery->folder());
    // Offset from this one, so the new window is seen to open rather than
    // covering this one exactly (both restore the same saved layout).
    window->move(pos() + QPoint(40, 40));
    window->show();
    window->raise();
    statusBar()->showMessage(tr("Opened %1 in a new window").arg(content.name), 6000);
    return window;
}

} // namespace loco
