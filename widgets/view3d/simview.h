// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "document/playedscene.h"
#include "fitness/task.h"
#include "gait/gait.h"
#include "render/camera.h"
#include "sim/failurescenario.h"
#include "livemeasurement.h"
#include "simscene.h"

#include <QImage>
#include <QPointF>
#include <QPointer>
#include <QString>
#include <QThread>
#include <QWidget>

#include <cstdint>
#include <memory>
#include <optional>
#include <span>

class QAction;
class QMenu;

namespace loco {

class SimulationWorker;
class StudioDocument;

// The live 3D view: the document's robot walking in ODE, drawn by OSMesa.
//
// Threading: a SimulationWorker lives in this view's own QThread and owns
// the Simulator, the CPG, the OffscreenRenderer and the playback clock (see
// simulationworker.h). The GUI thread only sends it controls (thread-safe
// setters that hold a mutex for a few assignments) and receives finished
// frames and stats as queued signals, so neither simulation nor rendering
// ever blocks it. The destructor stops and joins the thread.
//
// It plays the document's played scene (StudioDocument::playedScene): the
// current gait when it fits the organism, with the physics it records, else
// the thesis's travelling wave (c = -3, A = pi/5, f = 0.2 Hz, sine CPG) with
// the document's physics, under the document's failure scenario, looped;
// setOverrideGait() takes precedence (the optimizer shows its best gait so
// far). Any change of what is played restarts the loop; a settings change
// that does not change it (the seed, the physics while a stored gait plays)
// leaves the loop alone. A hidden view pauses simulation and drawing.
class SimView final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(SimView)

public:
    // Playback speeds offered by PlaybackBar; kAsFastAsPossible is "no clock".
    static constexpr double kAsFastAsPossible = 0.0;
    static std::span<const double> speeds();

    explicit SimView(StudioDocument *document, QWidget *parent = nullptr);
    ~SimView() override;

    // --- state ------------------------------------------------------------
    bool isPlaying() const { return m_playing; }
    double speed() const { return m_speed; }
    bool isFollowing() const { return m_follow; }
    Task task() const { return m_task; }
    const Camera &camera() const { return m_camera; }
    const std::optional<Gait> &overrideGait() const { return m_override; }
    // What is played (robot, failures, config, CPG); nullopt while nothing is.
    const std::optional<SimScene> &scene() const { return m_scene; }
    // What is played: the gait's name, "Travelling wave", ...; empty if nothing.
    QString playingName() const { return m_playingName; }
    // The text shown instead of (or over) the simulation; empty when none.
    QString message() const;
    bool isShowingSimulation() const { return !m_invalid; }

    // The last frame shown: its image (device pixels), what it shows and the
    // camera it was drawn with. Empty before the first frame.
    const QImage &image() const { return m_frame.image; }
    const WorldSnapshot &snapshot() const { return m_frame.snapshot; }
    const Camera &frameCamera() const { return m_frame.camera; }
    std::uint64_t framesShown() const { return m_framesShown; }
    double simulatedTime() const { return m_frame.snapshot.time; }
    double realtimeFactor() const { return m_realtimeFactor; }
    double framesPerSecond() const { return m_framesPerSecond; }

    // Where module `moduleId`'s centre is in the last frame, in widget
    // coordinates; nullopt if it is not in the frame or behind the eye.
    std::optional<QPointF> moduleScreenPosition(int moduleId) const;
    // The module under widget point `pos` in the last frame.
    std::optional<int> moduleAt(QPointF pos) const;

    // The worker's thread, for tests that check it is joined.
    QThread *workerThread() { return &m_thread; }

    QAction *playAction() const { return m_playAction; }
    QAction *stepAction() const { return m_stepAction; }
    QAction *restartAction() const { return m_restartAction; }
    QAction *followAction() const { return m_followAction; }
    // The centre's trail and the read-outs of distance, heading and Eq. 4.1
    // as the gait plays (M toggles them).
    QAction *measureAction() const { return m_measureAction; }
    const LiveMeasurement &measurement() const { return m_measurement; }
    bool showsMeasurements() const { return m_showMeasurements; }
    QAction *resetCameraAction() const { return m_resetCameraAction; }
    // Each module's number drawn on its cube, as the editor numbers it (N
    // toggles them; on unless switched off). A view preference: the main
    // window keeps it in its settings, never in the project.
    QAction *numbersAction() const { return m_numbersAction; }
    bool showsModuleNumbers() const { return m_showNumbers; }
    void setShowModuleNumbers(bool show);

    // Best-so-far gait of a running optimization; nullopt returns to the
    // document's gait. Restarts only when the gait differs from the one played.
    void setOverrideGait(std::optional<Gait> gait);
    // Counts the scenes handed to the simulation: a new value is a restart.
    std::uint64_t sceneGeneration() const { return m_generation; }
    void setTask(Task task);
    void setCamera(const Camera &camera);

    // The context menu of a module: its failure states, the current one
    // checked, and its trail (the caller owns the menu).
    QMenu *createModuleMenu(int moduleId, QWidget *parent);
    // Draw a module's own trail in its colour with the centre's (until the
    // robot's shape changes: numbers may then mean other modules).
    void setModuleTrail(int moduleId, bool on);
    bool hasModuleTrail(int moduleId) const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

public Q_SLOTS:
    void setPlaying(bool playing);
    void togglePlaying();
    // While paused: advance one frame (1/30 s of simulated time).
    void stepFrame();
    void restart();
    // Simulated seconds per wall second; kAsFastAsPossible for no clock.
    void setSpeed(double speed);
    void setFollow(bool follow);
    void resetCamera();

Q_SIGNALS:
    // Ctrl+click on a module: cycle its failure (as in the grid editor). A
    // plain click fails nothing, so orbiting the camera is always safe.
    void moduleFailureToggleRequested(int moduleId);
    // A failure chosen from a module's context menu.
    void moduleFailureChosen(int moduleId, loco::ModuleFailure failure);
    // About once a second while the view is shown.
    void statsChanged(double realtimeFactor, double framesPerSecond);
    void playingChanged(bool playing);
    void speedChanged(double speed);
    void followChanged(bool follow);
    void frameChanged();

protected:
    void paintEvent(QPaintEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void showEvent(QShowEvent *event) override;
    void hideEvent(QHideEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void contextMenuEvent(QContextMenuEvent *event) override;
    void changeEvent(QEvent *event) override;

private:
    void createActions();
    void retranslateUi();
    void rebuild(bool organismChanged);
    SimScene sceneFor(const PlayedScene &played, QString &name, bool &wave) const;
    double aspect() const;
    void showFrame(const SimFrame &frame);
    void showStats(double simulatedTime, double realtimeFactor, double framesPerSecond);
    void pushCamera();
    void frameRobot(const WorldSnapshot &pose);
    void pan(QPointF delta);
    void paintHud(QPainter &painter) const;
    void paintTrail(QPainter &painter) const;
    void paintModuleNumbers(QPainter &painter) const;
    void paintMessage(QPainter &painter, const QString &text, bool cover) const;

    QPointer<StudioDocument> m_document;

    // Worker thread; declared before the worker so it outlives it.
    QThread m_thread;
    std::unique_ptr<SimulationWorker> m_worker;
    std::uint64_t m_generation = 0;     // of the scene frames must carry
    std::optional<SimScene> m_scene;    // what plays now
    std::optional<Gait> m_override;
    QString m_playingName;
    bool m_playingWave = false;         // the built-in wave plays, with the document's physics
    bool m_invalid = false;             // the organism is not valid
    QString m_invalidReason;
    QString m_problem;                  // from the worker: unstable, ...

    SimFrame m_frame;
    std::uint64_t m_framesShown = 0;
    double m_realtimeFactor = 0;
    double m_framesPerSecond = 0;

    bool m_playing = true;
    double m_speed = 1.0;
    bool m_follow = true;
    Task m_task = Task::Forward;
    Camera m_camera;
    bool m_needsFraming = false;        // a new robot, no frame of it yet

    // Mouse: a press becomes a drag once it moves past the drag distance;
    // a release without drag is a click (module picking).
    QPointF m_pressPos;
    QPointF m_lastPos;
    bool m_dragging = false;

    QAction *m_playAction = nullptr;
    QAction *m_stepAction = nullptr;
    QAction *m_restartAction = nullptr;
    QAction *m_followAction = nullptr;
    QAction *m_resetCameraAction = nullptr;
    QAction *m_measureAction = nullptr;
    QAction *m_numbersAction = nullptr;
    bool m_showNumbers = true;
    LiveMeasurement m_measurement;
    bool m_showMeasurements = true;
};

} // namespace loco
