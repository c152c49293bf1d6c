// SPDX-License-Identifier: GPL-3.0-or-later
#include "document/studiodocument.h"
#include "view3d/playbackbar.h"
#include "view3d/simview.h"

#include "cpg/travellingwave.h"
#include "gait/gait.h"
#include "organism/gridfile.h"
#include "render/offscreenrenderer.h"

#include <QAction>
#include <QComboBox>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QPointer>
#include <QMenu>
#include <QSignalSpy>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <QtTest>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <numbers>

using namespace loco;

namespace {

Organism robot(const char *name)
{
    const GridParseResult r = loadGridFile(std::string(LOCO_SOURCE_DIR) + "/robots/" + name + ".grid");
    if (!r.ok())
        qFatal("cannot load robot %s", name);
    return r.organism;
}

// Pixels whose RGB differ by more than `threshold` (sum of channels).
int differingPixels(const QImage &a, const QImage &b, int threshold = 30)
{
    const QImage x = a.convertToFormat(QImage::Format_RGB32);
    const QImage y = b.convertToFormat(QImage::Format_RGB32);
    if (x.size() != y.size())
        return -1;
    int count = 0;
    for (int row = 0; row < x.height(); ++row) {
        const auto *p = reinterpret_cast<const QRgb *>(x.constScanLine(row));
        const auto *q = reinterpret_cast<const QRgb *>(y.constScanLine(row));
        for (int col = 0; col < x.width(); ++col) {
            const int d = std::abs(qRed(p[col]) - qRed(q[col])) + std::abs(qGreen(p[col]) - qGreen(q[col]))
                          + std::abs(qBlue(p[col]) - qBlue(q[col]));
            count += d > threshold;
        }
    }
    return count;
}

// The same camera over an empty world: what the view would show without a robot.
QImage emptyScene(const Camera &camera, QSize size)
{
    OffscreenRenderer renderer(size.width(), size.height());
    if (!renderer.render(WorldSnapshot{}, camera))
        return {};
    QImage image(size, QImage::Format_RGBA8888);
    const auto rowBytes = static_cast<std::size_t>(size.width()) * 4;
    for (int y = 0; y < size.height(); ++y)
        std::memcpy(image.scanLine(y), renderer.rgba().data() + rowBytes * static_cast<std::size_t>(y), rowBytes);
    return image;
}

double largestMove(const WorldSnapshot &a, const WorldSnapshot &b)
{
    double most = 0;
    for (std::size_t i = 0; i < std::min(a.boxes.size(), b.boxes.size()); ++i)
        for (int k = 0; k < 3; ++k)
            most = std::max(most, std::fabs(a.boxes[i].position[k] - b.boxes[i].position[k]));
    return most;
}

// A document with snake5 and a shown view on it.
struct Studio
{
    StudioDocument document;
    std::unique_ptr<SimView> view;

    explicit Studio(const char *robotName = "snake5", QSize size = {640, 480})
    {
        document.setOrganism(robot(robotName));
        view = std::make_unique<SimView>(&document);
        view->resize(size);
        view->show();
    }
    bool waitForFrames(std::uint64_t more = 1, int timeoutMs = 10000)
    {
        const std::uint64_t target = view->framesShown() + more;
        QElapsedTimer timer;
        timer.start();
        while (view->framesShown() < target && timer.elapsed() < timeoutMs)
            QTest::qWait(20);
        return view->framesShown() >= target;
    }
};

void sendMouse(QWidget *w, QEvent::Type type, QPointF pos, Qt::MouseButton button, Qt::MouseButtons buttons,
               Qt::KeyboardModifiers modifiers = Qt::NoModifier)
{
    QMouseEvent event(type, pos, w->mapToGlobal(pos), button, buttons, modifiers);
    QCoreApplication::sendEvent(w, &event);
}

} // namespace

class TestSimView final : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void producesImageOfTheRobot();
    void robotMovesWhilePlaying();
    void pauseHoldsAndStepAdvances();
    void failuresRestartAndShowHealth();
    void invalidOrganismShowsMessage();
    void clickPicksModuleDragOrbits();
    void keyboardShortcuts();
    void measuresTheGaitAsItPlays();
    void drawsTheTrailsOfChosenModules();
    void playsDocumentGaitAndOverride();
    void settingsRestartOnlyWhatTheyChange();
    void taskArrowIsDrawn();
    void moduleNumbersAreDrawnOnTheCubes();
    void playbackBarDrivesTheView();
    void guiThreadStaysResponsive();
    void framesPerSecondAt800x600();
    void destroyWhilePlayingJoinsThread();
    void screenshot();
};

void TestSimView::producesImageOfTheRobot()
{
    Studio s;
    QTRY_VERIFY_WITH_TIMEOUT(s.view->framesShown() > 0, 10000);
    const QImage image = s.view->image();
    QCOMPARE(image.size(), QSize(640, 480));
    const QImage background = emptyScene(s.view->frameCamera(), image.size());
    QVERIFY(!background.isNull());
    const int differing = differingPixels(image, background);
    qInfo("robot pixels: %d of %d", differing, image.width() * image.height());
    QVERIFY(differing > 2000);
    QVERIFY(s.view->message().isEmpty());
    QCOMPARE(s.view->playingName(), QStringLiteral("Travelling wave (built in)"));
    QCOMPARE(s.view->snapshot().boxes.size(), std::size_t(10)); // 5 modules x 2 halves
}

void TestSimView::robotMovesWhilePlaying()
{
    Studio s;
    QVERIFY(s.waitForFrames());
    QVERIFY(s.view->isPlaying());
    const WorldSnapshot first = s.view->snapshot();
    const QImage firstImage = s.view->image();
    QTest::qWait(600);
    QVERIFY(s.waitForFrames());
    const WorldSnapshot second = s.view->snapshot();
    QVERIFY2(second.time > first.time + 0.3, qPrintable(QString::number(second.time - first.time)));
    QVERIFY(largestMove(first, second) > 0.002);
    QVERIFY(differingPixels(firstImage, s.view->image()) > 100);
}

void TestSimView::pauseHoldsAndStepAdvances()
{
    Studio s;
    QVERIFY(s.waitForFrames(3));
    s.view->setPlaying(false);
    QVERIFY(!s.view->isPlaying());
    QTest::qWait(300); // the frame of the held step arrives
    const WorldSnapshot held = s.view->snapshot();
    const QImage heldImage = s.view->image();
    QTest::qWait(600);
    QCOMPARE(s.view->snapshot().time, held.time);
    QCOMPARE(largestMove(held, s.view->snapshot()), 0.0);
    QVERIFY(s.view->image() == heldImage);

    s.view->stepFrame();
    QTRY_VERIFY_WITH_TIMEOUT(s.view->snapshot().time > held.time, 5000);
    const double advanced = s.view->snapshot().time - held.time;
    qInfo("one step advanced %.3f s", advanced);
    QVERIFY(std::fabs(advanced - 0.03) < 1e-6); // 1/30 s in whole 10 ms physics steps
    QVERIFY(!s.view->isPlaying());
    QTest::qWait(300);
    QVERIFY(std::fabs(s.view->snapshot().time - held.time - 0.03) < 1e-6);

    s.view->setPlaying(true);
    QTRY_VERIFY_WITH_TIMEOUT(s.view->snapshot().time > held.time + 0.3, 5000);
}

void TestSimView::failuresRestartAndShowHealth()
{
    Studio s;
    QTRY_VERIFY_WITH_TIMEOUT(s.view->snapshot().time > 1.0, 10000);
    FailureScenario failures;
    failures.set(3, {ModuleHealth::Stuck, 0.0});
    failures.set(5, {ModuleHealth::Limp, 0.0});
    s.document.setFailures(failures);
    // The first frame of the new scene carries the health and starts again.
    QTRY_VERIFY_WITH_TIMEOUT(s.view->snapshot().health.size() == 5
                                 && s.view->snapshot().health[2] == ModuleHealth::Stuck,
                             5000);
    QVERIFY(s.view->snapshot().time < 1.0);
    QCOMPARE(s.view->snapshot().health[4], ModuleHealth::Limp);
    QCOMPARE(s.view->snapshot().health[0], ModuleHealth::Healthy);
    // ... and it plays on.
    QTRY_VERIFY_WITH_TIMEOUT(s.view->snapshot().time > 0.5, 5000);
}

void TestSimView::invalidOrganismShowsMessage()
{
    Studio s;
    QVERIFY(s.waitForFrames());
    GridCells cells = s.document.cells();
    cells.erase(GridCell{0, 2}); // the middle module: two separate pieces
    s.document.setGrid(cells, QStringLiteral("broken"), QString());
    QVERIFY(!s.document.organism());
    QVERIFY(!s.view->isShowingSimulation());
    QVERIFY2(s.view->message().startsWith(QStringLiteral("The robot is not valid: ")), qPrintable(s.view->message()));
    QVERIFY(s.view->image().isNull());
    const std::uint64_t frames = s.view->framesShown();
    QTest::qWait(400);
    QCOMPARE(s.view->framesShown(), frames);
    QVERIFY(!s.view->grab().isNull()); // paints the message without a frame
    QVERIFY(s.view->moduleAt(QPointF(320, 240)) == std::nullopt);

    s.document.setOrganism(robot("snake4"));
    QVERIFY(s.view->isShowingSimulation());
    QVERIFY(s.view->message().isEmpty());
    QTRY_VERIFY_WITH_TIMEOUT(s.view->snapshot().boxes.size() == 8, 10000);
}

void TestSimView::clickPicksModuleDragOrbits()
{
    Studio s;
    QVERIFY(s.waitForFrames());
    s.view->setPlaying(false);
    QTest::qWait(300);
    const auto centre = s.view->moduleScreenPosition(3);
    QVERIFY(centre);
    QCOMPARE(s.view->moduleAt(*centre), std::optional<int>(3));
    QSignalSpy clicked(s.view.get(), &SimView::moduleFailureToggleRequested);
    // A plain click fails nothing.
    QTest::mouseClick(s.view.get(), Qt::LeftButton, {}, centre->toPoint());
    QCOMPARE(clicked.count(), 0);
    QVERIFY(s.document.failures().isHealthy());
    // Ctrl+click asks to toggle the module's failure, as in the editor.
    QTest::mouseClick(s.view.get(), Qt::LeftButton, Qt::ControlModifier, centre->toPoint());
    QCOMPARE(clicked.count(), 1);
    QCOMPARE(clicked.at(0).at(0).toInt(), 3);

    // The sky holds no module.
    QTest::mouseClick(s.view.get(), Qt::LeftButton, Qt::ControlModifier, QPoint(5, 5));
    QCOMPARE(clicked.count(), 1);

    // The context menu offers the failure states, the current one checked.
    QSignalSpy chosen(s.view.get(), &SimView::moduleFailureChosen);
    std::unique_ptr<QMenu> menu(s.view->createModuleMenu(3, nullptr));
    QList<QAction *> states;
    for (QAction *a : menu->actions())
        if (a->isCheckable() && a->objectName() != QLatin1String("moduleTrailAction"))
            states << a;
    QCOMPARE(states.size(), 4);
    QVERIFY(states[0]->isChecked()); // healthy
    states[2]->trigger();            // limp
    QCOMPARE(chosen.count(), 1);
    QCOMPARE(chosen.at(0).at(0).toInt(), 3);
    QCOMPARE(chosen.at(0).at(1).value<ModuleFailure>().health, ModuleHealth::Limp);

    // A drag orbits and is not a click.
    const double yaw = s.view->camera().yaw;
    sendMouse(s.view.get(), QEvent::MouseButtonPress, *centre, Qt::LeftButton, Qt::LeftButton);
    sendMouse(s.view.get(), QEvent::MouseMove, *centre + QPointF(40, 0), Qt::NoButton, Qt::LeftButton);
    sendMouse(s.view.get(), QEvent::MouseMove, *centre + QPointF(80, 0), Qt::NoButton, Qt::LeftButton);
    sendMouse(s.view.get(), QEvent::MouseButtonRelease, *centre + QPointF(80, 0), Qt::LeftButton, Qt::NoButton);
    QCOMPARE(clicked.count(), 1);
    QVERIFY(s.view->camera().yaw != yaw);
    // The frame drawn with the new camera arrives although paused.
    QTRY_VERIFY_WITH_TIMEOUT(std::fabs(s.view->frameCamera().yaw - s.view->camera().yaw) < 1e-12, 5000);

    // Shift+drag pans and leaves follow mode.
    QVERIFY(s.view->isFollowing());
    const auto target = s.view->camera().target;
    sendMouse(s.view.get(), QEvent::MouseButtonPress, QPointF(100, 100), Qt::LeftButton, Qt::LeftButton,
              Qt::ShiftModifier);
    sendMouse(s.view.get(), QEvent::MouseMove, QPointF(160, 130), Qt::NoButton, Qt::LeftButton, Qt::ShiftModifier);
    sendMouse(s.view.get(), QEvent::MouseButtonRelease, QPointF(160, 130), Qt::LeftButton, Qt::NoButton,
              Qt::ShiftModifier);
    QVERIFY(!s.view->isFollowing());
    QVERIFY(s.view->camera().target != target);

    // The wheel zooms.
    const double distance = s.view->camera().distance;
    QWheelEvent wheel(QPointF(320, 240), s.view->mapToGlobal(QPointF(320, 240)), QPoint(), QPoint(0, 120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(s.view.get(), &wheel);
    QVERIFY(s.view->camera().distance < distance);

    s.view->resetCamera();
    QCOMPARE(s.view->camera().yaw, Camera().yaw);
}

// The read-outs follow the robot: the wave moves snake5 forward, the trail
// grows, a restart begins a new measurement, and M hides it all.
void TestSimView::measuresTheGaitAsItPlays()
{
    Studio s;
    QVERIFY(s.waitForFrames());
    QVERIFY(s.view->showsMeasurements());
    QTRY_VERIFY_WITH_TIMEOUT(s.view->measurement().seconds() > 3.0, 20000);
    const LiveMeasurement &m = s.view->measurement();
    QVERIFY2(m.motion().dx > 0.02, qPrintable(QString::number(m.motion().dx)));
    QVERIFY(std::abs(m.motion().dheading) < 0.5);
    QVERIFY(m.trail().size() >= 2);
    // The trail starts where the robot's centre started and ends near it now.
    const std::vector<Eigen::Vector3d> now = moduleCentres(s.view->snapshot());
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d &c : now)
        mean += c;
    mean /= double(now.size());
    QVERIFY((m.trail().back() - mean).head<2>().norm() < 0.05);
    // Drawn over the frame: the picture differs with and without it.
    const QImage with = s.view->grab().toImage();
    s.view->measureAction()->trigger();
    QVERIFY(!s.view->showsMeasurements());
    const QImage without = s.view->grab().toImage();
    QVERIFY(with != without);
    s.view->measureAction()->trigger();
    // A restart measures from the start pose again.
    s.view->restart();
    QTRY_VERIFY_WITH_TIMEOUT(s.view->measurement().seconds() < 1.0, 10000);
}

// Right-click a module, "Draw its trail": its own path is kept and drawn
// beside the centre's; a restart keeps the choice, a new shape drops it.
void TestSimView::drawsTheTrailsOfChosenModules()
{
    Studio s;
    QVERIFY(s.waitForFrames());
    for (const int module : {1, 5}) {
        std::unique_ptr<QMenu> menu(s.view->createModuleMenu(module, nullptr));
        auto *trail = menu->findChild<QAction *>(QStringLiteral("moduleTrailAction"));
        QVERIFY(trail);
        QVERIFY(!trail->isChecked());
        trail->trigger();
        QVERIFY(s.view->hasModuleTrail(module));
    }
    QVERIFY(!s.view->hasModuleTrail(3));
    const LiveMeasurement &m = s.view->measurement();
    QTRY_VERIFY_WITH_TIMEOUT(m.moduleTrail(1).size() >= 3 && m.moduleTrail(5).size() >= 3, 30000);
    QVERIFY(m.moduleTrail(3).empty());
    const std::vector<Eigen::Vector3d> now = moduleCentres(s.view->snapshot());
    QVERIFY((m.moduleTrail(1).back() - now[0]).head<2>().norm() < 0.05);
    QVERIFY((m.moduleTrail(5).back() - now[4]).head<2>().norm() < 0.05);
    QVERIFY((m.moduleTrail(1).back() - m.moduleTrail(5).back()).head<2>().norm() > 0.3); // snake5 is 0.5 m long
    // Drawn: switching one off changes the picture.
    s.view->setPlaying(false);
    QTest::qWait(200);
    const QImage with = s.view->grab().toImage();
    s.view->setModuleTrail(5, false);
    QVERIFY(!s.view->hasModuleTrail(5));
    QVERIFY(s.view->grab().toImage() != with);
    // A restart measures again and keeps the choice.
    s.view->setPlaying(true);
    s.view->restart();
    QTRY_VERIFY_WITH_TIMEOUT(s.view->measurement().seconds() < 1.0, 10000);
    QVERIFY(s.view->hasModuleTrail(1));
    // Another shape: module 1 may be another module now.
    s.document.setOrganism(robot("snake3"));
    QTRY_VERIFY_WITH_TIMEOUT(!s.view->hasModuleTrail(1), 5000);
}

void TestSimView::keyboardShortcuts()
{
    Studio s;
    QVERIFY(s.waitForFrames());
    s.view->activateWindow();
    s.view->setFocus();
    QVERIFY(QTest::qWaitForWindowActive(s.view.get()));
    QTest::keyClick(s.view.get(), Qt::Key_Space);
    QVERIFY(!s.view->isPlaying());
    QTest::qWait(300);
    const double held = s.view->snapshot().time;
    QTest::keyClick(s.view.get(), Qt::Key_Right);
    QTRY_VERIFY_WITH_TIMEOUT(s.view->snapshot().time > held, 5000);
    const double stepped = s.view->snapshot().time;
    QTest::keyClick(s.view.get(), Qt::Key_S);
    QTRY_VERIFY_WITH_TIMEOUT(s.view->snapshot().time > stepped, 5000);
    QTest::keyClick(s.view.get(), Qt::Key_F);
    QVERIFY(!s.view->isFollowing());
    QTest::keyClick(s.view.get(), Qt::Key_F);
    QVERIFY(s.view->isFollowing());
    QTest::keyClick(s.view.get(), Qt::Key_Space);
    QVERIFY(s.view->isPlaying());
    QTRY_VERIFY_WITH_TIMEOUT(s.view->snapshot().time > 0.5, 5000);
    QTest::keyClick(s.view.get(), Qt::Key_Home);
    QTRY_VERIFY_WITH_TIMEOUT(s.view->snapshot().time < 0.3, 5000);
}

void TestSimView::playsDocumentGaitAndOverride()
{
    Studio s;
    const Organism snake = *s.document.organism();
    Gait mine = gaitFor(snake, CpgKind::Sine, travellingWave(5, 3.0, std::numbers::pi / 5, 0.2));
    s.document.addGait({QStringLiteral("Backward wave"), mine});
    s.document.setCurrentGait(0);
    QCOMPARE(s.view->playingName(), QStringLiteral("Backward wave"));
    QVERIFY(s.waitForFrames());

    Gait best = gaitFor(snake, CpgKind::Sine, travellingWave(5, -2.0, std::numbers::pi / 6, 0.15));
    s.view->setOverrideGait(best);
    QCOMPARE(s.view->playingName(), QStringLiteral("Best gait so far"));
    s.view->setOverrideGait(std::nullopt);
    QCOMPARE(s.view->playingName(), QStringLiteral("Backward wave"));

    // A gait of another robot does not fit: the wave plays.
    const Gait other = gaitFor(robot("snake3"), CpgKind::Sine, travellingWave(3, -3.0, 0.5, 0.2));
    s.document.addGait({QStringLiteral("Snake3 gait"), other});
    s.document.setCurrentGait(1);
    QCOMPARE(s.view->playingName(), QStringLiteral("Travelling wave (built in)"));
    s.view->setOverrideGait(other);
    QCOMPARE(s.view->playingName(), QStringLiteral("Travelling wave (built in)"));
    QVERIFY(s.waitForFrames());
    QVERIFY(s.view->message().isEmpty());
}

// The built-in wave plays with the document's physics; a settings change
// that does not change what plays (the seed, or the physics while a stored
// gait plays with its own) does not restart the loop.
void TestSimView::settingsRestartOnlyWhatTheyChange()
{
    Studio s;
    QVERIFY(s.waitForFrames());
    QCOMPARE(s.view->playingName(), QStringLiteral("Travelling wave (built in)"));
    const std::uint64_t first = s.view->sceneGeneration();
    OptimizerSettings settings = s.document.settings();
    settings.request.seed = 99;
    settings.request.iterations = 5;
    s.document.setSettings(settings);
    QCOMPARE(s.view->sceneGeneration(), first);

    settings.request.sim.friction = 0.6;
    s.document.setSettings(settings);
    QCOMPARE(s.view->sceneGeneration(), first + 1);
    QCOMPARE(s.view->scene()->config.friction, 0.6);

    Gait own = gaitFor(*s.document.organism(), CpgKind::Sine, travellingWave(5, 3.0, std::numbers::pi / 5, 0.2));
    s.document.setCurrentGait(s.document.addGait({QStringLiteral("own"), own}));
    const std::uint64_t stored = s.view->sceneGeneration();
    QCOMPARE(s.view->scene()->config.friction, 1.0); // its own physics
    settings.request.sim.friction = 0.4;
    s.document.setSettings(settings);
    QCOMPARE(s.view->sceneGeneration(), stored);
    QVERIFY(s.waitForFrames());

    // Another document, even of the same robot: the old module trails go.
    s.view->setModuleTrail(2, true);
    StudioDocument::Content same;
    same.cells = s.document.cells();
    same.name = s.document.name();
    s.document.replace(same);
    QVERIFY(!s.view->hasModuleTrail(2));
    QCOMPARE(s.view->playingName(), QStringLiteral("Travelling wave (built in)"));
    QVERIFY(s.waitForFrames());
}

void TestSimView::taskArrowIsDrawn()
{
    Studio s;
    QVERIFY(s.waitForFrames());
    s.view->setPlaying(false);
    QTest::qWait(300);
    QImage pictures[4];
    const Task tasks[4] = {Task::Forward, Task::Backward, Task::RotateLeft, Task::RotateRight};
    for (int i = 0; i < 4; ++i) {
        s.view->setTask(tasks[i]);
        QCOMPARE(s.view->task(), tasks[i]);
        pictures[i] = s.view->grab().toImage();
    }
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
            QVERIFY2(differingPixels(pictures[i], pictures[j]) > 200, qPrintable(QStringLiteral("%1 %2").arg(i).arg(j)));
}

// Issue 10: each module's number on its cube, on by default, toggled by
// the view's action (N): the pixels around every module's projected centre
// change, the rest of the picture does not.
void TestSimView::moduleNumbersAreDrawnOnTheCubes()
{
    Studio s;
    QVERIFY(s.waitForFrames());
    s.view->setPlaying(false);
    QTest::qWait(300);
    QVERIFY(s.view->showsModuleNumbers());
    QVERIFY(s.view->numbersAction()->isChecked());
    QCOMPARE(s.view->numbersAction()->shortcut(), QKeySequence(Qt::Key_N));
    const QImage with = s.view->grab().toImage();
    s.view->numbersAction()->trigger();
    QVERIFY(!s.view->showsModuleNumbers());
    const QImage without = s.view->grab().toImage();
    const double dpr = with.devicePixelRatio();
    const auto near = [&](QPointF p, double radius) {
        QImage a = with.copy(QRectF((p - QPointF(radius, radius)) * dpr, QSizeF(2 * radius, 2 * radius) * dpr).toRect());
        QImage b = without.copy(QRectF((p - QPointF(radius, radius)) * dpr, QSizeF(2 * radius, 2 * radius) * dpr).toRect());
        return differingPixels(a, b);
    };
    QRegion numbered;
    for (int module = 1; module <= 5; ++module) {
        const auto centre = s.view->moduleScreenPosition(module);
        QVERIFY(centre);
        QVERIFY2(near(*centre, 8) > 40, qPrintable(QStringLiteral("module %1").arg(module)));
        numbered += QRect((*centre - QPointF(30, 30)).toPoint(), QSize(60, 60));
    }
    // Away from the modules nothing changed.
    int elsewhere = 0;
    for (int y = 0; y < with.height(); ++y)
        for (int x = 0; x < with.width(); ++x)
            if (!numbered.contains(QPoint(qRound(x / dpr), qRound(y / dpr))) && with.pixel(x, y) != without.pixel(x, y))
                ++elsewhere;
    QCOMPARE(elsewhere, 0);
    s.view->activateWindow();
    s.view->setFocus();
    QVERIFY(QTest::qWaitForWindowActive(s.view.get()));
    QTest::keyClick(s.view.get(), Qt::Key_N);
    QVERIFY(s.view->showsModuleNumbers());
    QCOMPARE(s.view->grab().toImage(), with);
}

void TestSimView::playbackBarDrivesTheView()
{
    StudioDocument document;
    document.setOrganism(robot("snake5"));
    QWidget window;
    auto *layout = new QVBoxLayout(&window);
    auto *view = new SimView(&document);
    auto *bar = new PlaybackBar(view);
    layout->addWidget(view);
    layout->addWidget(bar);
    window.resize(640, 520);
    window.show();
    QCOMPARE(bar->speedBox()->count(), 8);
    QCOMPARE(bar->speedBox()->currentData().toDouble(), 1.0);
    view->setSpeed(5.0);
    QCOMPARE(bar->speedBox()->currentData().toDouble(), 5.0);
    bar->speedBox()->setCurrentIndex(bar->speedBox()->count() - 1);
    Q_EMIT bar->speedBox()->activated(bar->speedBox()->count() - 1);
    QCOMPARE(view->speed(), SimView::kAsFastAsPossible);
    QCOMPARE(bar->speedBox()->currentText(), QStringLiteral("As fast as possible"));
    // In "as fast as possible" simulated time runs well ahead of the clock.
    QSignalSpy stats(view, &SimView::statsChanged);
    QTRY_VERIFY_WITH_TIMEOUT(stats.count() >= 2, 10000);
    qInfo("as fast as possible: %.1f x real time at %.0f fps (worker's stats)", view->realtimeFactor(),
          view->framesPerSecond());

    const auto buttons = bar->findChildren<QToolButton *>();
    QCOMPARE(buttons.size(), 6); // play, step, restart, follow, measure, module numbers (reset camera: the main toolbar)
    for (QToolButton *b : buttons)
        QVERIFY(!b->toolTip().isEmpty());
    view->playAction()->trigger();
    QVERIFY(!view->isPlaying());
    QVERIFY(!view->playAction()->isChecked());
    view->followAction()->trigger();
    QVERIFY(!view->isFollowing());
}

void TestSimView::guiThreadStaysResponsive()
{
    Studio s("snake5", {800, 600});
    QVERIFY(s.waitForFrames());
    QElapsedTimer clock;
    qint64 last = 0, worst = 0;
    int ticks = 0;
    QTimer timer;
    timer.setInterval(10);
    timer.setTimerType(Qt::PreciseTimer);
    connect(&timer, &QTimer::timeout, &timer, [&] {
        const qint64 now = clock.elapsed();
        worst = std::max(worst, now - last);
        last = now;
        ++ticks;
    });
    clock.start();
    timer.start();
    const std::uint64_t frames = s.view->framesShown();
    QTest::qWait(3000);
    timer.stop();
    qInfo("GUI timer: %d ticks in 3 s, worst gap %lld ms; %llu frames shown", ticks, worst,
          static_cast<unsigned long long>(s.view->framesShown() - frames));
    QVERIFY(worst < 200);
    QVERIFY(s.view->framesShown() > frames);
}

void TestSimView::framesPerSecondAt800x600()
{
    Studio s("snake5", {800, 600});
    QTRY_COMPARE_WITH_TIMEOUT(s.view->image().size(), QSize(800, 600), 10000);
    QSignalSpy stats(s.view.get(), &SimView::statsChanged);
    const std::uint64_t frames = s.view->framesShown();
    const double simStart = s.view->snapshot().time;
    QElapsedTimer clock;
    clock.start();
    QTest::qWait(4000);
    const double seconds = clock.elapsed() / 1000.0;
    const double shown = static_cast<double>(s.view->framesShown() - frames) / seconds;
    qInfo("800x600 at 1x: %.1f frames/s shown by the GUI, %.2f x real time; worker stats %.1f fps, %.2f x",
          shown, (s.view->snapshot().time - simStart) / seconds, s.view->framesPerSecond(), s.view->realtimeFactor());
    QVERIFY(stats.count() >= 2); // about once a second
    QVERIFY(shown > 0);
}

void TestSimView::destroyWhilePlayingJoinsThread()
{
    StudioDocument document;
    document.setOrganism(robot("quadruped"));
    for (const bool shown : {true, false}) {
        auto view = std::make_unique<SimView>(&document);
        std::atomic<bool> finished = false;
        connect(view->workerThread(), &QThread::finished, view->workerThread(), [&] { finished = true; },
                Qt::DirectConnection);
        if (shown) {
            view->resize(400, 300);
            view->show();
            QTRY_VERIFY_WITH_TIMEOUT(view->framesShown() > 2, 10000);
            view->setSpeed(SimView::kAsFastAsPossible);
            QTest::qWait(100);
        }
        QVERIFY(view->workerThread()->isRunning());
        view.reset(); // frames may be queued right now
        QVERIFY(finished);
    }
}

void TestSimView::screenshot()
{
    // LOCO_SIMVIEW_SCREENSHOT=file.png saves the view with its control bar
    // for a human to look at (LOCO_SIMVIEW_ROBOT=name and
    // LOCO_SIMVIEW_TASK=rotate-left, ... pick what it shows).
    StudioDocument document;
    document.setOrganism(robot(qEnvironmentVariableIsSet("LOCO_SIMVIEW_ROBOT")
                                   ? qPrintable(qEnvironmentVariable("LOCO_SIMVIEW_ROBOT"))
                                   : "snake5"));
    FailureScenario failures;
    failures.set(2, {ModuleHealth::Stuck, 0.0});
    failures.set(4, {ModuleHealth::Weak, 0.3});
    document.setFailures(failures);
    QWidget window;
    auto *layout = new QVBoxLayout(&window);
    layout->setContentsMargins(0, 0, 0, 0);
    auto *view = new SimView(&document);
    layout->addWidget(view, 1);
    layout->addWidget(new PlaybackBar(view));
    if (const auto task = taskFromName(qEnvironmentVariable("LOCO_SIMVIEW_TASK").toStdString()))
        view->setTask(*task);
    window.resize(800, 640);
    window.show();
    QTRY_VERIFY_WITH_TIMEOUT(view->snapshot().time > 3.0 && view->framesPerSecond() > 0, 15000);
    const QImage picture = window.grab().toImage();
    QVERIFY(!picture.isNull());
    const QString file = qEnvironmentVariable("LOCO_SIMVIEW_SCREENSHOT");
    if (!file.isEmpty())
        QVERIFY(picture.save(file));
}

QTEST_MAIN(TestSimView)
#include "test_simview.moc"
