// SPDX-License-Identifier: GPL-3.0-or-later
#include "render/camera.h"
#include "render/modulecolors.h"
#include "render/offscreenrenderer.h"
#include "sim/worldsnapshot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <limits>
#include <string>
#include <thread>

using namespace loco;

namespace {

constexpr int W = 320;
constexpr int H = 240;

// n modules in a row along +x, resting on the ground: each module is two
// 5 x 10 x 10 cm halves, the head half in front (+x).
WorldSnapshot snake(int n)
{
    WorldSnapshot s;
    for (int i = 0; i < n; ++i) {
        for (const bool head : {false, true}) {
            BoxSnapshot b;
            b.moduleId = i + 1;
            b.headHalf = head;
            b.position = {0.1 * i + (head ? 0.025 : -0.025), 0.0, 0.05};
            b.rotation = {1, 0, 0, 0, 1, 0, 0, 0, 1};
            b.size = {0.05, 0.1, 0.1};
            s.boxes.push_back(b);
        }
    }
    s.health.assign(static_cast<std::size_t>(n), ModuleHealth::Healthy);
    return s;
}

struct Pixel
{
    int r, g, b;
};

Pixel pixel(const OffscreenRenderer &renderer, int x, int y)
{
    const auto &p = renderer.rgba();
    const std::size_t i = (static_cast<std::size_t>(y) * renderer.width() + x) * 4;
    return {p[i], p[i + 1], p[i + 2]};
}

int colourDistance(Pixel a, Pixel b)
{
    return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
}

// Pixels whose RGB differ by more than `threshold` (sum of channels).
int differing(const std::vector<std::uint8_t> &a, const std::vector<std::uint8_t> &b,
              int threshold = 24)
{
    EXPECT_EQ(a.size(), b.size());
    int count = 0;
    for (std::size_t i = 0; i + 3 < std::min(a.size(), b.size()); i += 4) {
        const int d = std::abs(a[i] - b[i]) + std::abs(a[i + 1] - b[i + 1])
                      + std::abs(a[i + 2] - b[i + 2]);
        count += d > threshold;
    }
    return count;
}

// LOCO_RENDER_DUMP=dir writes the picture as dir/name.ppm for a human to
// look at (convert it with ImageMagick); otherwise nothing is written.
void dump(const OffscreenRenderer &renderer, const char *name)
{
    const char *dir = std::getenv("LOCO_RENDER_DUMP");
    if (!dir || !*dir)
        return;
    const std::string path = std::string(dir) + "/" + name + ".ppm";
    std::FILE *f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr) << path;
    std::fprintf(f, "P6\n%d %d\n255\n", renderer.width(), renderer.height());
    const auto &p = renderer.rgba();
    for (std::size_t i = 0; i < p.size(); i += 4)
        std::fwrite(&p[i], 1, 3, f);
    std::fclose(f);
}

std::array<int, 2> projected(const Camera &camera, const std::array<double, 3> &p, int w = W,
                             int h = H)
{
    const auto q = camera.project(p, w, h);
    EXPECT_TRUE(q.has_value());
    if (!q)
        return {0, 0};
    return {static_cast<int>((*q)[0]), static_cast<int>((*q)[1])};
}

} // namespace

TEST(OffscreenRenderer, RobotIsVisibleAgainstTheEmptyScene)
{
    OffscreenRenderer renderer(W, H);
    ASSERT_TRUE(renderer.isValid()) << renderer.lastError();
    EXPECT_EQ(renderer.width(), W);
    EXPECT_EQ(renderer.height(), H);
    const WorldSnapshot robot = snake(5);
    const Camera camera = Camera::framing(robot, double(W) / H);

    ASSERT_TRUE(renderer.render(WorldSnapshot{}, camera)) << renderer.lastError();
    const std::vector<std::uint8_t> empty = renderer.rgba();
    ASSERT_TRUE(renderer.render(robot, camera)) << renderer.lastError();
    ASSERT_EQ(renderer.rgba().size(), std::size_t(W) * H * 4);
    dump(renderer, "robot");

    // A framed 50 cm snake covers a good part of the picture.
    EXPECT_GT(differing(empty, renderer.rgba()), W * H / 20);

    // Every module is drawn where the camera says it is.
    OffscreenRenderer emptyRenderer(W, H);
    ASSERT_TRUE(emptyRenderer.render(WorldSnapshot{}, camera));
    for (int i = 0; i < 5; ++i) {
        const auto [x, y] = projected(camera, {0.1 * i, -0.05, 0.05});
        ASSERT_TRUE(x >= 0 && x < W && y >= 0 && y < H) << "module " << i + 1;
        EXPECT_GT(colourDistance(pixel(renderer, x, y), pixel(emptyRenderer, x, y)), 30)
            << "module " << i + 1 << " at " << x << "," << y;
    }
}

TEST(OffscreenRenderer, ModulesTakeTheirOwnColours)
{
    OffscreenRenderer renderer(W, H);
    ASSERT_TRUE(renderer.isValid()) << renderer.lastError();
    const WorldSnapshot robot = snake(5);
    const Camera camera = Camera::framing(robot, double(W) / H);
    ASSERT_TRUE(renderer.render(robot, camera));
    // The top face centre of each body half: lit the same for all modules,
    // so hue differences come from moduleRgb alone. The ratio of channels
    // survives the grey light.
    for (int i = 0; i < 5; ++i) {
        const auto [x, y] = projected(camera, {0.1 * i - 0.025, 0.0, 0.1});
        const Pixel p = pixel(renderer, x, y);
        const auto expected = moduleRgb(i + 1);
        const int strongest = expected[0] >= expected[1] && expected[0] >= expected[2] ? 0
                              : expected[1] >= expected[2]                          ? 1
                                                                                    : 2;
        const std::array<int, 3> got{p.r, p.g, p.b};
        for (int c = 0; c < 3; ++c)
            EXPECT_GE(got[strongest], got[c]) << "module " << i + 1 << " channel " << c;
    }
}

TEST(OffscreenRenderer, HeadHalfIsDarkerThanBodyHalf)
{
    OffscreenRenderer renderer(W, H);
    const WorldSnapshot robot = snake(5);
    const Camera camera = Camera::framing(robot, double(W) / H);
    ASSERT_TRUE(renderer.render(robot, camera)) << renderer.lastError();
    for (int i = 0; i < 5; ++i) {
        // Centres of the side faces that look at the default camera (-y).
        const auto [bx, by] = projected(camera, {0.1 * i - 0.025, -0.05, 0.05});
        const auto [hx, hy] = projected(camera, {0.1 * i + 0.025, -0.05, 0.05});
        const Pixel body = pixel(renderer, bx, by);
        const Pixel head = pixel(renderer, hx, hy);
        EXPECT_LT(head.r + head.g + head.b + 15, body.r + body.g + body.b) << "module " << i + 1;
    }
}

TEST(OffscreenRenderer, EmptySceneIsDeterministicSkyOverGround)
{
    OffscreenRenderer renderer(W, H);
    ASSERT_TRUE(renderer.isValid()) << renderer.lastError();
    Camera camera; // default angles look slightly down: sky at the top
    ASSERT_TRUE(renderer.render(WorldSnapshot{}, camera));
    const std::vector<std::uint8_t> first = renderer.rgba();
    ASSERT_TRUE(renderer.render(WorldSnapshot{}, camera));
    EXPECT_EQ(first, renderer.rgba());
    dump(renderer, "empty");

    // Top row first: the sky (blue) is at row 0, the grey ground at the
    // bottom.
    const Pixel sky = pixel(renderer, W / 2, 0);
    const Pixel ground = pixel(renderer, W / 2, H - 1);
    EXPECT_GT(sky.b, sky.r + 20);
    EXPECT_LT(std::abs(ground.b - ground.r), 20);
    EXPECT_GT(colourDistance(sky, ground), 40);

    // The grid: along the bottom row there are darker line pixels.
    int darkest = 255 * 3, brightest = 0;
    for (int x = 0; x < W; ++x) {
        const Pixel p = pixel(renderer, x, H - 1);
        darkest = std::min(darkest, p.r + p.g + p.b);
        brightest = std::max(brightest, p.r + p.g + p.b);
    }
    EXPECT_GT(brightest - darkest, 30);
}

TEST(OffscreenRenderer, FailedModulesAreMarked)
{
    OffscreenRenderer renderer(W, H);
    ASSERT_TRUE(renderer.isValid()) << renderer.lastError();
    WorldSnapshot robot = snake(5);
    const Camera camera = Camera::framing(robot, double(W) / H);
    ASSERT_TRUE(renderer.render(robot, camera));
    const std::vector<std::uint8_t> healthy = renderer.rgba();

    // Module 3's picture area, from its projected corners.
    int minX = W, maxX = 0, minY = H, maxY = 0;
    for (int k = 0; k < 8; ++k) {
        const auto [x, y] = projected(camera, {0.2 + (k & 1 ? 0.05 : -0.05),
                                               k & 2 ? 0.05 : -0.05, k & 4 ? 0.1 : 0.0});
        minX = std::min(minX, x), maxX = std::max(maxX, x);
        minY = std::min(minY, y), maxY = std::max(maxY, y);
    }
    const int area = (maxX - minX + 1) * (maxY - minY + 1);

    std::vector<std::vector<std::uint8_t>> failed;
    for (const ModuleHealth health : {ModuleHealth::Stuck, ModuleHealth::Limp, ModuleHealth::Weak}) {
        robot.health[2] = health;
        ASSERT_TRUE(renderer.render(robot, camera));
        failed.push_back(renderer.rgba());
        if (health == ModuleHealth::Stuck)
            dump(renderer, "stuck");
        // Most of the module changes, and nothing outside it (3 px slack for
        // the thick outline).
        int inside = 0, outside = 0;
        for (int y = 0; y < H; ++y) {
            for (int x = 0; x < W; ++x) {
                const std::size_t i = (std::size_t(y) * W + x) * 4;
                const int d = std::abs(healthy[i] - failed.back()[i])
                              + std::abs(healthy[i + 1] - failed.back()[i + 1])
                              + std::abs(healthy[i + 2] - failed.back()[i + 2]);
                if (d <= 24)
                    continue;
                const bool in = x >= minX - 3 && x <= maxX + 3 && y >= minY - 3 && y <= maxY + 3;
                (in ? inside : outside) += 1;
            }
        }
        EXPECT_GT(inside, area / 3) << "health " << int(health);
        EXPECT_EQ(outside, 0) << "health " << int(health);
    }
    // The three failures look different from each other too.
    EXPECT_GT(differing(failed[0], failed[1]), area / 4);
    EXPECT_GT(differing(failed[0], failed[2]), area / 4);
    EXPECT_GT(differing(failed[1], failed[2]), area / 4);
}

// Module 1 is red; stuck it must not look like itself (nor like any other
// module's colour): its pixels lose their saturation.
TEST(OffscreenRenderer, FailedModuleLosesItsColour)
{
    OffscreenRenderer renderer(W, H);
    ASSERT_TRUE(renderer.isValid()) << renderer.lastError();
    WorldSnapshot robot = snake(5);
    const Camera camera = Camera::framing(robot, double(W) / H);
    // Module 1's tail half, its top face away from edges and the cross.
    const auto [x, y] = projected(camera, {-0.025, 0.03, 0.1});
    const auto saturation = [&](const std::vector<std::uint8_t> &rgba) {
        double sum = 0;
        int n = 0;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const std::size_t i = (std::size_t(y + dy) * W + std::size_t(x + dx)) * 4;
                const int hi = std::max({rgba[i], rgba[i + 1], rgba[i + 2]});
                const int lo = std::min({rgba[i], rgba[i + 1], rgba[i + 2]});
                sum += hi > 0 ? double(hi - lo) / hi : 0.0;
                ++n;
            }
        return sum / n;
    };
    ASSERT_TRUE(renderer.render(robot, camera));
    const double healthy = saturation(renderer.rgba());
    robot.health[0] = ModuleHealth::Stuck;
    ASSERT_TRUE(renderer.render(robot, camera));
    const double stuck = saturation(renderer.rgba());
    EXPECT_GT(healthy, 0.3);
    EXPECT_LT(stuck, 0.12);
}

TEST(OffscreenRenderer, TwoRenderersRenderIndependently)
{
    const WorldSnapshot robot = snake(5);
    const Camera camera = Camera::framing(robot, double(W) / H);
    Camera other = camera;
    other.orbit(1.0, 0.3);

    std::vector<std::uint8_t> robotRef, emptyRef;
    {
        OffscreenRenderer solo(W, H);
        ASSERT_TRUE(solo.render(robot, camera));
        robotRef = solo.rgba();
    }
    {
        OffscreenRenderer solo(160, 120);
        ASSERT_TRUE(solo.render(WorldSnapshot{}, other));
        emptyRef = solo.rgba();
    }

    OffscreenRenderer a(W, H);
    OffscreenRenderer b(160, 120);
    ASSERT_TRUE(a.isValid()) << a.lastError();
    ASSERT_TRUE(b.isValid()) << b.lastError();
    ASSERT_TRUE(a.render(robot, camera));
    ASSERT_TRUE(b.render(WorldSnapshot{}, other));
    ASSERT_TRUE(a.render(robot, camera));
    EXPECT_EQ(a.rgba(), robotRef);
    EXPECT_EQ(b.rgba(), emptyRef);
    ASSERT_TRUE(b.render(WorldSnapshot{}, other));
    EXPECT_EQ(a.rgba(), robotRef); // b's frame did not land in a's buffer
    EXPECT_EQ(b.rgba(), emptyRef);
}

TEST(OffscreenRenderer, RenderersInTwoThreadsDoNotInterfere)
{
    const WorldSnapshot robot = snake(5);
    const Camera camera = Camera::framing(robot, double(W) / H);
    std::vector<std::uint8_t> robotRef, emptyRef;
    {
        OffscreenRenderer solo(W, H);
        ASSERT_TRUE(solo.render(robot, camera));
        robotRef = solo.rgba();
        ASSERT_TRUE(solo.render(WorldSnapshot{}, camera));
        emptyRef = solo.rgba();
    }
    // Each thread owns its renderer; results are checked after joining.
    const auto work = [&](const WorldSnapshot &snapshot, const std::vector<std::uint8_t> &ref,
                          int &mismatches) {
        OffscreenRenderer renderer(W, H);
        for (int i = 0; i < 8; ++i)
            mismatches += !renderer.render(snapshot, camera) || renderer.rgba() != ref;
    };
    int robotMismatches = 0, emptyMismatches = 0;
    const WorldSnapshot empty;
    std::thread a(work, std::cref(robot), std::cref(robotRef), std::ref(robotMismatches));
    std::thread b(work, std::cref(empty), std::cref(emptyRef), std::ref(emptyMismatches));
    a.join();
    b.join();
    EXPECT_EQ(robotMismatches, 0);
    EXPECT_EQ(emptyMismatches, 0);
}

TEST(OffscreenRenderer, BadInputIsRejectedOrSkipped)
{
    OffscreenRenderer renderer(W, H);
    ASSERT_TRUE(renderer.isValid()) << renderer.lastError();
    const WorldSnapshot robot = snake(5);
    const Camera camera = Camera::framing(robot, double(W) / H);

    Camera broken = camera;
    broken.target[0] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(renderer.render(robot, broken));
    EXPECT_FALSE(renderer.lastError().empty());

    // A diverged box is left out; the rest of the picture is unchanged, and
    // the renderer recovers from the earlier failure.
    ASSERT_TRUE(renderer.render(robot, camera)) << renderer.lastError();
    EXPECT_TRUE(renderer.lastError().empty());
    const std::vector<std::uint8_t> clean = renderer.rgba();
    WorldSnapshot withNan = robot;
    BoxSnapshot bad = withNan.boxes.front();
    bad.position[2] = std::numeric_limits<double>::infinity();
    withNan.boxes.push_back(bad);
    withNan.health.resize(1); // fewer entries than modules: the rest count as healthy
    ASSERT_TRUE(renderer.render(withNan, camera));
    EXPECT_EQ(renderer.rgba(), clean);
    // The camera ignores the bad box too.
    const Camera framed = Camera::framing(withNan, double(W) / H);
    EXPECT_EQ(framed.target, camera.target);
    EXPECT_DOUBLE_EQ(framed.distance, camera.distance);
}

TEST(OffscreenRenderer, InvalidSizeIsReportedNotFatal)
{
    for (const auto &[w, h] : {std::pair{0, 10}, std::pair{10, -1}, std::pair{100000, 10}}) {
        OffscreenRenderer renderer(w, h);
        EXPECT_FALSE(renderer.isValid());
        EXPECT_FALSE(renderer.lastError().empty());
        EXPECT_FALSE(renderer.render(snake(1), Camera{}));
        EXPECT_TRUE(renderer.rgba().empty());
    }
}

TEST(OffscreenRenderer, ThirtyFramesAt640x480)
{
    OffscreenRenderer renderer(640, 480);
    ASSERT_TRUE(renderer.isValid()) << renderer.lastError();
    const WorldSnapshot robot = snake(5);
    Camera camera = Camera::framing(robot, 640.0 / 480.0);
    ASSERT_TRUE(renderer.render(robot, camera)); // warm-up: shader compilation
    constexpr int frames = 30;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < frames; ++i) {
        camera.orbit(0.01, 0.0);
        ASSERT_TRUE(renderer.render(robot, camera)) << renderer.lastError();
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // Informational only: timing depends on the machine.
    std::printf("[ render ] %d frames 640x480 in %.3f s: %.1f fps\n", frames, seconds,
                frames / seconds);
    dump(renderer, "robot640");
}

TEST(Camera, OrbitAndZoomAreClamped)
{
    Camera camera;
    camera.orbit(0.0, 10.0);
    EXPECT_DOUBLE_EQ(camera.pitch, Camera::maxPitch);
    camera.orbit(0.0, -10.0);
    EXPECT_DOUBLE_EQ(camera.pitch, Camera::minPitch);
    camera.orbit(100.0, 0.0);
    EXPECT_LE(std::fabs(camera.yaw), std::numbers::pi);
    camera.zoom(1e-9);
    EXPECT_DOUBLE_EQ(camera.distance, Camera::minDistance);
    camera.zoom(1e12);
    EXPECT_DOUBLE_EQ(camera.distance, Camera::maxDistance);
    camera.zoom(-1.0);
    camera.zoom(std::nan(""));
    EXPECT_DOUBLE_EQ(camera.distance, Camera::maxDistance);
    EXPECT_GT(camera.eye()[2], camera.target[2]);
}

TEST(Camera, FramingCentresAndFitsTheBoxes)
{
    const WorldSnapshot robot = snake(5);
    const Camera camera = Camera::framing(robot, double(W) / H);
    EXPECT_NEAR(camera.target[0], 0.2, 1e-12);
    EXPECT_NEAR(camera.target[1], 0.0, 1e-12);
    EXPECT_NEAR(camera.target[2], 0.05, 1e-12);
    int minX = W, maxX = 0;
    for (const BoxSnapshot &box : robot.boxes) {
        for (int k = 0; k < 8; ++k) {
            const std::array<double, 3> p{box.position[0] + (k & 1 ? 0.5 : -0.5) * box.size[0],
                                          box.position[1] + (k & 2 ? 0.5 : -0.5) * box.size[1],
                                          box.position[2] + (k & 4 ? 0.5 : -0.5) * box.size[2]};
            const auto [x, y] = projected(camera, p);
            EXPECT_TRUE(x >= 0 && x < W && y >= 0 && y < H) << x << "," << y;
            minX = std::min(minX, x), maxX = std::max(maxX, x);
        }
    }
    // Fits, but is not lost in the distance either.
    EXPECT_GT(maxX - minX, W / 2);

    // follow() moves the target along and keeps the user's zoom.
    Camera chase = camera;
    chase.zoom(2.0);
    WorldSnapshot moved = robot;
    for (BoxSnapshot &box : moved.boxes)
        box.position[0] += 1.0;
    chase.follow(moved);
    EXPECT_NEAR(chase.target[0], 1.2, 1e-12);
    EXPECT_DOUBLE_EQ(chase.distance, camera.distance * 2.0);

    // Nothing to frame: the camera is left alone.
    Camera untouched = camera;
    untouched.frame(WorldSnapshot{}, 1.0);
    EXPECT_EQ(untouched.target, camera.target);
    EXPECT_EQ(untouched.distance, camera.distance);
}
