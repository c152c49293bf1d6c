// SPDX-License-Identifier: GPL-3.0-or-later
#include "simview.h"

#include "document/studiodocument.h"
#include "modulepicker.h"
#include "simulationworker.h"

#include "sim/robotmodel.h"

#include <QAction>
#include <QActionGroup>
#include <QContextMenuEvent>
#include <QMenu>
#include <QApplication>
#include <QEvent>
#include <QMouseEvent>
#include <QStyle>
#include <QWheelEvent>

#include <algorithm>
#include <array>
#include <cmath>

namespace loco {

namespace {

constexpr std::array<double, 8> kSpeeds{0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, SimView::kAsFastAsPossible};
constexpr double kOrbitPerPixel = 0.008;   // rad
constexpr double kZoomPerWheelStep = 0.85; // one notch 15 % closer
constexpr double kDefaultDuration = 10.0;
constexpr double kFramingRoom = 1.3;       // distance factor over a tight fit

// The organism at its start pose, before any physics: enough to aim the
// camera before the first frame arrives.
WorldSnapshot startPose(const Organism &organism, double moduleSize)
{
    WorldSnapshot s;
    const RobotModel model = buildRobotModel(organism, moduleSize);
    for (const HalfBox &h : model.halves) {
        BoxSnapshot b;
        b.moduleId = h.moduleId;
        b.headHalf = h.head;
        b.position = {h.centre.x(), h.centre.y(), h.centre.z()};
        b.rotation = {1, 0, 0, 0, 1, 0, 0, 0, 1};
        b.size = {h.size.x(), h.size.y(), h.size.z()};
        s.boxes.push_back(b);
    }
    s.health.assign(static_cast<std::size_t>(model.moduleCount()), ModuleHealth::Healthy);
    return s;
}

bool sameScene(const SimScene &a, const SimScene &b)
{
    return a.organism.contentHash() == b.organism.contentHash() && a.failures == b.failures && a.kind == b.kind
           && a.parameters == b.parameters && a.duration == b.duration && a.config == b.config;
}

} // namespace

std::span<const double> SimView::speeds()
{
    return kSpeeds;
}

SimView::SimView(StudioDocument *document, QWidget *parent)
    : QWidget(parent), m_document(document), m_worker(std::make_unique<SimulationWorker>())
{
    setFocusPolicy(Qt::StrongFocus);
    setAttribute(Qt::WA_OpaquePaintEvent); // every pixel is painted
    createActions();
    retranslateUi();

    m_thread.setObjectName(QStringLiteral("loco-simview"));
    m_worker->moveToThread(&m_thread);
    connect(&m_thread, &QThread::started, m_worker.get(), &SimulationWorker::run);
    // Worker -> GUI: queued, the worker lives in m_thread.
    connect(m_worker.get(), &SimulationWorker::frameReady, this, &SimView::showFrame);
    connect(m_worker.get(), &SimulationWorker::statsReady, this, &SimView::showStats);
    connect(m_worker.get(), &SimulationWorker::problem, this, [this](const QString &message) {
        m_problem = message;
        update();
    });
    m_worker->setSuspended(true); // until shown
    m_worker->setPlaying(m_playing);
    m_worker->setSpeed(m_speed);

    if (m_document) {
        connect(m_document, &StudioDocument::organismChanged, this, [this] { rebuild(true); });
        connect(m_document, &StudioDocument::failuresChanged, this, [this] { rebuild(false); });
        connect(m_document, &StudioDocument::currentGaitChanged, this, [this] { rebuild(false); });
        connect(m_document, &StudioDocument::gaitsChanged, this, [this] { rebuild(false); });
        // Only the built-in wave plays with the document's physics; other
        // settings (seed, budget, ...) never restart the loop.
        connect(m_document, &StudioDocument::settingsChanged, this, [this] {
            if (m_playingWave && m_scene && m_scene->config != m_document->physics())
                rebuild(false);
        });
        // Another document: its gait starts from the start pose, without
        // the old one's module trails (module numbers may mean others now).
        connect(m_document, &StudioDocument::documentReplaced, this, [this] {
            m_measurement.setTrackedModules({});
            m_measurement.reset();
            restart();
        });
    }
    rebuild(true);
    m_thread.start();
}

SimView::~SimView()
{
    m_worker->stop();
    m_thread.quit();
    m_thread.wait();
}

// --- what is played -------------------------------------------------------

void SimView::rebuild(bool organismChanged)
{
    const Organism *organism = m_document && m_document->organism() ? &*m_document->organism() : nullptr;
    m_invalid = !organism || organism->isEmpty();
    if (m_invalid) {
        QStringList reasons;
        if (m_document)
            for (const Error &e : m_document->validationErrors())
                reasons << QString::fromStdString(e.message);
        m_invalidReason = reasons.join(QStringLiteral("; "));
        if (m_scene) {
            m_scene.reset();
            m_generation = m_worker->setScene(std::nullopt);
        }
        m_frame = SimFrame{};
        m_problem.clear();
        m_playingName.clear();
        m_playingWave = false;
        update();
        return;
    }
    QString name;
    SimScene scene = sceneFor(*m_document->playedScene(), name, m_playingWave);
    m_playingName = name;
    if (m_scene && sameScene(*m_scene, scene)) {
        update();
        return;
    }
    const bool newShape = !m_scene || m_scene->organism.contentHash() != organism->contentHash();
    if (newShape)
        m_measurement.setTrackedModules({});
    m_scene = scene;
    m_problem.clear();
    m_generation = m_worker->setScene(std::move(scene));
    if (organismChanged && newShape) {
        m_needsFraming = true;
        frameRobot(startPose(*organism, m_scene->config.moduleSize));
    }
    update();
}

SimScene SimView::sceneFor(const PlayedScene &played, QString &name, bool &wave) const
{
    SimScene scene;
    scene.organism = played.organism;
    scene.failures = played.failures;
    const Gait *gait = &played.gait.gait;
    name = played.gait.name;
    wave = played.builtInWave;
    scene.duration = played.duration;
    if (m_override && gaitFitsOrganism(*m_override, played.organism)) {
        gait = &*m_override;
        name = tr("Best gait so far");
        wave = false;
        scene.duration = std::isfinite(gait->duration) ? std::clamp(gait->duration, 0.5, 3600.0) : kDefaultDuration;
    }
    scene.kind = gait->kind;
    scene.parameters = gait->parameters;
    scene.config = gait->config;
    return scene;
}

void SimView::setOverrideGait(std::optional<Gait> gait)
{
    m_override = std::move(gait);
    rebuild(false);
}

QString SimView::message() const
{
    if (m_invalid) {
        if (m_invalidReason.isEmpty())
            return tr("There is no robot to simulate.");
        return tr("The robot is not valid: %1").arg(m_invalidReason);
    }
    return m_problem;
}

// --- frames from the worker ------------------------------------------------

void SimView::showFrame(const SimFrame &frame)
{
    m_worker->frameShown();
    if (frame.scene != m_generation || m_invalid)
        return; // drawn before the last change
    m_frame = frame;
    m_measurement.add(frame.snapshot);
    m_needsFraming = false;
    if (m_follow)
        m_camera.target = frame.camera.target; // so turning follow off keeps the view
    ++m_framesShown;
    update();
    Q_EMIT frameChanged();
}

void SimView::showStats(double, double realtimeFactor, double framesPerSecond)
{
    m_realtimeFactor = realtimeFactor;
    m_framesPerSecond = framesPerSecond;
    Q_EMIT statsChanged(realtimeFactor, framesPerSecond);
}

// --- controls ----------------------------------------------------------------

void SimView::setPlaying(bool playing)
{
    if (playing == m_playing)
        return;
    m_playing = playing;
    m_playAction->setChecked(playing);
    retranslateUi();
    m_worker->setPlaying(playing);
    update();
    Q_EMIT playingChanged(playing);
}

void SimView::togglePlaying()
{
    setPlaying(!m_playing);
}

void SimView::stepFrame()
{
    setPlaying(false);
    m_worker->stepFrame();
}

void SimView::restart()
{
    m_problem.clear();
    m_worker->restart();
    update();
}

void SimView::setSpeed(double speed)
{
    if (!std::isfinite(speed) || speed <= 0)
        speed = kAsFastAsPossible;
    if (speed == m_speed)
        return;
    m_speed = speed;
    m_worker->setSpeed(speed);
    update();
    Q_EMIT speedChanged(speed);
}

void SimView::setFollow(bool follow)
{
    if (follow == m_follow)
        return;
    m_follow = follow;
    m_followAction->setChecked(follow);
    pushCamera();
    Q_EMIT followChanged(follow);
}

void SimView::setTask(Task task)
{
    m_task = task;
    update();
}

void SimView::setCamera(const Camera &camera)
{
    m_camera = camera;
    pushCamera();
}

void SimView::resetCamera()
{
    WorldSnapshot pose = m_frame.snapshot;
    if (pose.boxes.empty() && m_scene)
        pose = startPose(m_scene->organism, m_scene->config.moduleSize);
    m_camera = Camera();
    frameRobot(pose);
}

void SimView::frameRobot(const WorldSnapshot &pose)
{
    // Keeps the user's angles. Camera::frame() fits the boxes only; the task
    // arrow beside the robot and the HUD need room too.
    m_camera.frame(pose, aspect());
    m_camera.zoom(kFramingRoom);
    pushCamera();
}

void SimView::pushCamera()
{
    m_worker->setCamera(m_camera, m_follow);
}

double SimView::aspect() const
{
    return height() > 0 ? static_cast<double>(width()) / height() : 4.0 / 3.0;
}

void SimView::createActions()
{
    const auto make = [this](const QList<QKeySequence> &keys) {
        auto *action = new QAction(this);
        action->setShortcuts(keys);
        // Only while the view (or its control bar) has focus: Space and the
        // arrows belong to whatever else the user types in.
        action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        addAction(action);
        return action;
    };
    m_playAction = make({QKeySequence(Qt::Key_Space)});
    m_playAction->setCheckable(true);
    m_playAction->setChecked(m_playing);
    connect(m_playAction, &QAction::toggled, this, &SimView::setPlaying);
    m_stepAction = make({QKeySequence(Qt::Key_S), QKeySequence(Qt::Key_Right)});
    m_stepAction->setIcon(style()->standardIcon(QStyle::SP_MediaSeekForward));
    connect(m_stepAction, &QAction::triggered, this, &SimView::stepFrame);
    m_restartAction = make({QKeySequence(Qt::Key_Home)});
    m_restartAction->setIcon(style()->standardIcon(QStyle::SP_MediaSkipBackward));
    connect(m_restartAction, &QAction::triggered, this, &SimView::restart);
    m_followAction = make({QKeySequence(Qt::Key_F)});
    m_followAction->setCheckable(true);
    m_followAction->setChecked(m_follow);
    connect(m_followAction, &QAction::toggled, this, &SimView::setFollow);
    m_resetCameraAction = make({QKeySequence(Qt::Key_R)});
    connect(m_resetCameraAction, &QAction::triggered, this, &SimView::resetCamera);
    m_measureAction = make({QKeySequence(Qt::Key_M)});
    m_measureAction->setCheckable(true);
    m_measureAction->setChecked(m_showMeasurements);
    connect(m_measureAction, &QAction::toggled, this, [this](bool on) {
        m_showMeasurements = on;
        update();
    });
    m_numbersAction = make({QKeySequence(Qt::Key_N)});
    m_numbersAction->setObjectName(QStringLiteral("moduleNumbersAction"));
    m_numbersAction->setCheckable(true);
    m_numbersAction->setChecked(m_showNumbers);
    connect(m_numbersAction, &QAction::toggled, this, &SimView::setShowModuleNumbers);
}

void SimView::setShowModuleNumbers(bool show)
{
    if (show == m_showNumbers)
        return;
    m_showNumbers = show;
    m_numbersAction->setChecked(show);
    update();
}

void SimView::retranslateUi()
{
    setAccessibleName(tr("Live 3D view"));
    m_playAction->setIcon(style()->standardIcon(m_playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    m_playAction->setText(m_playing ? tr("Pause") : tr("Play"));
    m_playAction->setToolTip(m_playing ? tr("Pause the simulation (Space)") : tr("Play the simulation (Space)"));
    m_stepAction->setText(tr("Step"));
    m_stepAction->setToolTip(tr("Advance one frame while paused (S or Right)"));
    m_restartAction->setText(tr("Restart"));
    m_restartAction->setToolTip(tr("Start the gait again from the start pose (Home)"));
    m_followAction->setText(tr("Follow"));
    m_followAction->setToolTip(tr("Keep the camera on the robot (F)"));
    m_resetCameraAction->setText(tr("Reset camera"));
    m_resetCameraAction->setToolTip(tr("Look at the whole robot from the default angle (R)"));
    m_measureAction->setText(tr("Measure"));
    m_measureAction->setToolTip(tr("Show the centre's trail, the chosen modules' trails (right-click a module) and "
                                   "the distance, heading and Eq. 4.1 read-outs (M)"));
    m_numbersAction->setText(tr("Module &Numbers"));
    m_numbersAction->setToolTip(tr("Show each module's number on its cube, as the editor numbers them (N in the 3D view)"));
}

// --- picking -------------------------------------------------------------------

std::optional<QPointF> SimView::moduleScreenPosition(int moduleId) const
{
    if (m_invalid)
        return std::nullopt;
    return ModulePicker(m_frame, size()).centre(moduleId);
}

std::optional<int> SimView::moduleAt(QPointF pos) const
{
    if (m_invalid)
        return std::nullopt;
    return ModulePicker(m_frame, size()).moduleAt(pos);
}

// --- events --------------------------------------------------------------------

void SimView::mousePressEvent(QMouseEvent *event)
{
    m_pressPos = m_lastPos = event->position();
    m_dragging = false;
    event->accept();
}

void SimView::mouseMoveEvent(QMouseEvent *event)
{
    if (!(event->buttons() & (Qt::LeftButton | Qt::MiddleButton)))
        return;
    const QPointF pos = event->position();
    if (!m_dragging && (pos - m_pressPos).manhattanLength() >= QApplication::startDragDistance())
        m_dragging = true;
    if (!m_dragging)
        return;
    const QPointF delta = pos - m_lastPos;
    m_lastPos = pos;
    if ((event->buttons() & Qt::MiddleButton) || (event->modifiers() & Qt::ShiftModifier)) {
        pan(delta);
    } else {
        // Grab-and-turn: dragging right turns the robot right, down tilts it towards the user.
        m_camera.orbit(-delta.x() * kOrbitPerPixel, delta.y() * kOrbitPerPixel);
    }
    pushCamera();
}

void SimView::pan(QPointF delta)
{
    // Panning picks a spot to look at: the chase camera would undo it.
    setFollow(false);
    const double metresPerPixel = 2.0 * m_camera.distance * std::tan(m_camera.fovY / 2) / std::max(1, height());
    const double sy = std::sin(m_camera.yaw), cy = std::cos(m_camera.yaw);
    // Vertical drags move along the ground, foreshortened by the pitch.
    const double along = delta.y() * metresPerPixel / std::max(std::sin(m_camera.pitch), 0.3);
    const double across = -delta.x() * metresPerPixel;
    m_camera.target[0] += across * -sy + along * -cy;
    m_camera.target[1] += across * cy + along * -sy;
}

void SimView::mouseReleaseEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton && !m_dragging && (event->modifiers() & Qt::ControlModifier)) {
        if (const auto id = moduleAt(event->position()))
            Q_EMIT moduleFailureToggleRequested(*id);
    }
    m_dragging = false;
}

void SimView::contextMenuEvent(QContextMenuEvent *event)
{
    const auto id = moduleAt(event->pos());
    if (!id) {
        event->ignore();
        return;
    }
    QMenu *menu = createModuleMenu(*id, this);
    menu->setAttribute(Qt::WA_DeleteOnClose);
    menu->popup(event->globalPos());
}

QMenu *SimView::createModuleMenu(int moduleId, QWidget *parent)
{
    auto *menu = new QMenu(parent);
    menu->addSection(tr("Module %1").arg(moduleId));
    const ModuleHealth current =
        m_document ? m_document->failures().failure(moduleId).health : ModuleHealth::Healthy;
    const struct
    {
        QString text;
        ModuleFailure failure;
    } choices[] = {
        {tr("Healthy"), {ModuleHealth::Healthy, 0}},
        {tr("Stuck at 0 rad"), {ModuleHealth::Stuck, 0}},
        {tr("Limp (no torque)"), {ModuleHealth::Limp, 0}},
        {tr("Weak (half torque)"), {ModuleHealth::Weak, 0.5}},
    };
    auto *group = new QActionGroup(menu);
    for (const auto &choice : choices) {
        QAction *action = menu->addAction(choice.text);
        action->setCheckable(true);
        action->setChecked(choice.failure.health == current);
        group->addAction(action);
        const ModuleFailure failure = choice.failure;
        connect(action, &QAction::triggered, this,
                [this, moduleId, failure] { Q_EMIT moduleFailureChosen(moduleId, failure); });
    }
    menu->addSeparator();
    QAction *trail = menu->addAction(tr("Draw its trail"));
    trail->setObjectName(QStringLiteral("moduleTrailAction"));
    trail->setCheckable(true);
    trail->setChecked(hasModuleTrail(moduleId));
    trail->setToolTip(tr("Draw module %1's path on the ground in its colour, beside the centre's").arg(moduleId));
    connect(trail, &QAction::toggled, this, [this, moduleId](bool on) { setModuleTrail(moduleId, on); });
    return menu;
}

void SimView::setModuleTrail(int moduleId, bool on)
{
    std::vector<int> tracked = m_measurement.trackedModules();
    if (on)
        tracked.push_back(moduleId);
    else
        std::erase(tracked, moduleId);
    m_measurement.setTrackedModules(std::move(tracked));
    if (on && !m_showMeasurements)
        m_measureAction->setChecked(true); // a trail asked for is a trail shown
    update();
}

bool SimView::hasModuleTrail(int moduleId) const
{
    const std::vector<int> &tracked = m_measurement.trackedModules();
    return std::find(tracked.begin(), tracked.end(), moduleId) != tracked.end();
}

void SimView::wheelEvent(QWheelEvent *event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0)
        return;
    m_camera.zoom(std::pow(kZoomPerWheelStep, steps));
    pushCamera();
    event->accept();
}

void SimView::resizeEvent(QResizeEvent *event)
{
    const qreal dpr = devicePixelRatioF();
    m_worker->setViewport(qRound(width() * dpr), qRound(height() * dpr));
    // A new robot was framed for the size the widget had before it was laid out.
    if (m_needsFraming && m_scene)
        frameRobot(startPose(m_scene->organism, m_scene->config.moduleSize));
    QWidget::resizeEvent(event);
}

void SimView::showEvent(QShowEvent *event)
{
    const qreal dpr = devicePixelRatioF();
    m_worker->setViewport(qRound(width() * dpr), qRound(height() * dpr));
    m_worker->setSuspended(false);
    QWidget::showEvent(event);
}

void SimView::hideEvent(QHideEvent *event)
{
    // Nobody watches: leave the CPU to the optimizer.
    m_worker->setSuspended(true);
    QWidget::hideEvent(event);
}

void SimView::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
        update();
    }
    QWidget::changeEvent(event);
}

QSize SimView::sizeHint() const
{
    return {640, 480};
}

QSize SimView::minimumSizeHint() const
{
    return {200, 150};
}

} // namespace loco
