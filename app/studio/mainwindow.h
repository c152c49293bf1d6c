// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "document/studiodocument.h"
#include "recoverystore.h"

#include <QMainWindow>

class QAction;
class QActionGroup;
class QDockWidget;
class QLabel;
class QMenu;
class QPushButton;
class QSettings;
class QTimer;
class QToolBar;

namespace loco {

class FailurePanel;
class GaitTable;
class HardwarePanel;
class LanguageSwitcher;
class OptimizerPanel;
class OrganismEditor;
class ParameterEditor;
class DocumentExports;
class UserGuide;
class DocumentFiles;
class ProgressPlot;
class RecentFiles;
class ShapeLibrary;
class SignalsPlot;
class SimView;
class SuggestShapesDialog;

// The studio's main window: a central 3D view and dockable panels, menus,
// a toolbar and a status bar. It builds them and connects signals; the logic
// lives in widgets/ and core/.
class MainWindow final : public QMainWindow
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(MainWindow)

public:
    MainWindow(QSettings &settings, LanguageSwitcher &languages, QWidget *parent = nullptr);
    ~MainWindow() override;

    // The About box's text: what the studio is, its method and its licence.
    QString aboutText() const;

    // Opens a robot (.grid), a project (.locoproj) or a gait (.json). A .grid with problems
    // can be opened as a draft in the editor (the dialog asks); refusing
    // keeps the current robot. Returns true when something was opened.
    bool openFile(const QString &path);
    bool saveProjectAs(const QString &path);
    // Adds a gait file (written by `loco optimize --out` or `loco gait`) to
    // the project and selects it.
    bool openGaitFile(const QString &path);

    StudioDocument *document() const { return m_document; }
    SimView *simView() const { return m_view; }
    OrganismEditor *editor() const { return m_editor; }
    OptimizerPanel *optimizerPanel() const { return m_optimizer; }
    ProgressPlot *progressPlot() const { return m_progress; }
    FailurePanel *failurePanel() const { return m_failures; }
    SignalsPlot *signalsPlot() const { return m_signals; }
    HardwarePanel *hardwarePanel() const { return m_hardware; }
    DocumentFiles *files() const { return m_files; }
    DocumentExports *exports() const { return m_exports; }
    QString currentFile() const;
    // Organism dock ▸ Suggest shapes… and its dialog (made on first use).
    QPushButton *suggestShapesButton() const { return m_suggestShapes; }
    SuggestShapesDialog *shapesDialog();
    // A new studio window in this process holding `content` as unsaved
    // work (a suggested shape with its gait); it deletes itself on close.
    MainWindow *openInNewWindow(const StudioDocument::Content &content);

    // Where this window's crash-recovery copy goes, with no store (tests).
    void setRecoveryPath(const QString &path);
    QString recoveryPath() const;
    // Keeps this window's copy in `folder` under its own lock (RecoveryStore);
    // false if the folder cannot be written (then no copy is kept).
    bool useRecoveryFolder(const QString &folder);
    static QString defaultRecoveryFolder();
    // The shipped robots: installed (share/locostudio/robots), else the sources'.
    static QString robotsDirectory();
    void writeRecoveryCopy();
    // Offers the copies of windows that ended without saving (never those
    // of a studio still running); true when one was restored.
    bool offerRecovery();

protected:
    void changeEvent(QEvent *event) override;
    void closeEvent(QCloseEvent *event) override;

private:
    void createDocks();
    void createActions();
    void createMenusAndToolbar();
    void connectPanels();
    void retranslateUi();
    void updateRecentMenu();
    void updateTitle();
    void updateUndoTexts();
    void updateExportActions();
    void showUserGuide();
    void exportClip();
    void calibrate(); // Hardware ▸ Calibrate…
    void showAbout();
    void selectLanguage(const QString &code);
    void refineOnRobot(); // Hardware ▸ Refine on robot… (docs/refinement.md)
    void suggestShapes();  // Organism dock ▸ Suggest shapes… (docs/shapes-studio.md)
    void restoreLayout();
    void saveLayout();
    // Side docks scroll their form unless `ownScrolling` (the dock keeps its
    // controls in view itself).
    QDockWidget *addDock(QWidget *content, const QString &objectName, Qt::DockWidgetArea area,
                         bool ownScrolling = false);

    QSettings &m_settings;
    LanguageSwitcher &m_languages;
    RecentFiles *m_recent = nullptr;
    StudioDocument *m_document = nullptr;
    DocumentFiles *m_files = nullptr;

    SimView *m_view = nullptr;
    OrganismEditor *m_editor = nullptr;
    ShapeLibrary *m_library = nullptr;
    QPushButton *m_suggestShapes = nullptr;
    SuggestShapesDialog *m_shapesDialog = nullptr;
    OptimizerPanel *m_optimizer = nullptr;
    ProgressPlot *m_progress = nullptr;
    SignalsPlot *m_signals = nullptr;
    FailurePanel *m_failures = nullptr;
    GaitTable *m_gaits = nullptr;
    ParameterEditor *m_parameters = nullptr;
    HardwarePanel *m_hardware = nullptr;
    QDockWidget *m_organismDock = nullptr;
    QDockWidget *m_optimizerDock = nullptr;
    QDockWidget *m_progressDock = nullptr;
    QDockWidget *m_signalsDock = nullptr;
    QDockWidget *m_failuresDock = nullptr;
    QDockWidget *m_gaitsDock = nullptr;
    QDockWidget *m_hardwareDock = nullptr;

    QLabel *m_speedLabel = nullptr;
    QLabel *m_fpsLabel = nullptr;
    QLabel *m_robotLabel = nullptr;
    QTimer *m_recoveryTimer = nullptr;
    std::unique_ptr<RecoveryStore> m_recovery;

    QMenu *m_fileMenu = nullptr;
    QMenu *m_recentMenu = nullptr;
    QMenu *m_editMenu = nullptr;
    QMenu *m_viewMenu = nullptr;
    QMenu *m_hardwareMenu = nullptr;
    QMenu *m_settingsMenu = nullptr;
    QMenu *m_languageMenu = nullptr;
    QAction *m_refineAction = nullptr;
    QMenu *m_helpMenu = nullptr;
    QToolBar *m_toolbar = nullptr;
    QAction *m_newAction = nullptr;
    QAction *m_openAction = nullptr;
    QAction *m_saveAction = nullptr;
    QAction *m_saveAsAction = nullptr;
    QAction *m_clearRecentAction = nullptr;
    QAction *m_quitAction = nullptr;
    QAction *m_undoAction = nullptr;
    QAction *m_redoAction = nullptr;
    QAction *m_playAction = nullptr;
    QAction *m_restartAction = nullptr;
    QAction *m_resetCameraAction = nullptr;
    QAction *m_exportClipAction = nullptr;
    QAction *m_calibrateAction = nullptr;
    QMenu *m_exportMenu = nullptr;
    QAction *m_exportUrdfAction = nullptr;
    QAction *m_exportMjcfAction = nullptr;
    QAction *m_exportFirmwareAction = nullptr;
    QAction *m_exportGaitAction = nullptr;
    DocumentExports *m_exports = nullptr;
    QAction *m_guideAction = nullptr;
    QAction *m_whatsThisAction = nullptr;
    UserGuide *m_guide = nullptr;
    QAction *m_aboutAction = nullptr;
    QAction *m_aboutQtAction = nullptr;
    QAction *m_englishAction = nullptr;
    QAction *m_czechAction = nullptr;
    QActionGroup *m_languageGroup = nullptr;
};

} // namespace loco
