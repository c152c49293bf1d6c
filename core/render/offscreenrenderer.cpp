// SPDX-License-Identifier: GPL-3.0-or-later
#include "offscreenrenderer.h"

#include "boxgeometry.h"
#include "camera.h"
#include "modulecolors.h"
#include "sim/worldsnapshot.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <new>

namespace loco {

// Every GL function the renderer calls. They are only ever called through
// these pointers (see the header for why); decltype(&::glX) borrows the
// prototype from GL/gl.h without referencing the symbol.
#define LOCO_GL_FUNCTIONS(X) \
    X(Begin)                 \
    X(BlendFunc)             \
    X(Clear)                 \
    X(ClearColor)            \
    X(ClearDepth)            \
    X(Color3f)               \
    X(Color4f)               \
    X(ColorMask)             \
    X(ColorMaterial)         \
    X(DepthFunc)             \
    X(DepthMask)             \
    X(Disable)               \
    X(Enable)                \
    X(End)                   \
    X(Finish)                \
    X(Fogf)                  \
    X(Fogfv)                 \
    X(Fogi)                  \
    X(GetError)              \
    X(Hint)                  \
    X(LightModelfv)          \
    X(Lightfv)               \
    X(LineStipple)           \
    X(LineWidth)             \
    X(LoadIdentity)          \
    X(LoadMatrixd)           \
    X(MatrixMode)            \
    X(Normal3d)              \
    X(PolygonOffset)         \
    X(ShadeModel)            \
    X(Vertex2d)              \
    X(Vertex3d)              \
    X(Viewport)

struct OffscreenRenderer::Gl
{
#define LOCO_GL_MEMBER(name) decltype(&::gl##name) name = nullptr;
    LOCO_GL_FUNCTIONS(LOCO_GL_MEMBER)
#undef LOCO_GL_MEMBER

    // Needs a current context: OSMesa hands out its dispatch stubs, which
    // act on whichever OSMesa context is current in the calling thread.
    // Returns the first function that could not be resolved, or nullptr.
    const char *load()
    {
#define LOCO_GL_LOAD(name)                                                     \
    name = reinterpret_cast<decltype(name)>(OSMesaGetProcAddress("gl" #name)); \
    if (!name)                                                                 \
        return "gl" #name;
        LOCO_GL_FUNCTIONS(LOCO_GL_LOAD)
#undef LOCO_GL_LOAD
        return nullptr;
    }
};

#undef LOCO_GL_FUNCTIONS

namespace {

using Rgb = std::array<float, 3>;
using Vec3 = std::array<double, 3>;

// Palette. The fog colour equals the horizon so the ground dissolves into
// the sky without a seam.
constexpr Rgb skyZenith{0.45f, 0.63f, 0.86f};
constexpr Rgb skyHorizon{0.84f, 0.88f, 0.93f};
constexpr Rgb groundColour{0.74f, 0.75f, 0.72f};
constexpr Rgb shadowColour{0.55f, 0.56f, 0.55f};
constexpr Rgb fineLineColour{0.52f, 0.53f, 0.51f};
constexpr Rgb metreLineColour{0.36f, 0.37f, 0.36f};

// Direction towards the (directional) light: above, at the camera's default
// side, so visible faces are lit and shadows fall behind the robot.
constexpr Vec3 toLight{-0.25, -0.45, 1.0};

constexpr float ambient = 0.42f;
constexpr float diffuse = 0.62f;
constexpr float headShade = 0.80f; // head halves slightly darker than bodies

constexpr double fineCell = 0.1;   // 10 cm cells, one module edge
constexpr int fineSegments = 16;   // per fine line, for the radial fade

// Corner indices (see boxCorners) of the six faces, counter-clockwise seen
// from outside, with the box-frame axis (0..2) and sign of their normal.
struct Face
{
    std::array<int, 4> corners;
    int axis;
    double sign;
};
constexpr std::array<Face, 6> faces{{
    {{1, 3, 7, 5}, 0, 1.0},
    {{0, 4, 6, 2}, 0, -1.0},
    {{2, 6, 7, 3}, 1, 1.0},
    {{0, 1, 5, 4}, 1, -1.0},
    {{4, 5, 7, 6}, 2, 1.0},
    {{0, 2, 3, 1}, 2, -1.0},
}};

ModuleHealth healthOf(const WorldSnapshot &snapshot, int moduleId)
{
    const auto index = static_cast<std::size_t>(moduleId - 1);
    if (moduleId < 1 || index >= snapshot.health.size())
        return ModuleHealth::Healthy;
    return snapshot.health[index];
}

Rgb mix(const Rgb &a, const Rgb &b, float t)
{
    return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
}

// Failed modules must stand out at a glance and never look like a healthy
// module's colour (module 1 is red): they lose their colour, and the
// outline pass crosses every face. The three failures are told apart:
// stuck light grey, limp dark grey (dashed), weak amber-grey.
Rgb boxColour(const BoxSnapshot &box, ModuleHealth health)
{
    const auto m = moduleRgb(box.moduleId);
    Rgb c{static_cast<float>(m[0]), static_cast<float>(m[1]), static_cast<float>(m[2])};
    switch (health) {
    case ModuleHealth::Healthy: break;
    case ModuleHealth::Stuck: c = {0.66f, 0.66f, 0.68f}; break;
    case ModuleHealth::Limp: c = {0.34f, 0.34f, 0.36f}; break;
    case ModuleHealth::Weak: c = {0.80f, 0.64f, 0.36f}; break;
    }
    if (box.headHalf)
        c = {c[0] * headShade, c[1] * headShade, c[2] * headShade};
    return c;
}

bool finite(const Vec3 &v)
{
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// A box from a diverged simulation (NaN/inf pose) is skipped rather than
// handed to GL.
bool drawable(const BoxSnapshot &box)
{
    for (const double v : box.rotation)
        if (!std::isfinite(v))
            return false;
    return finite(box.position) && finite(box.size);
}

// The grid loops convert camera coordinates to integers; that needs finite
// values.
bool usable(const Camera &camera)
{
    return finite(camera.target) && std::isfinite(camera.distance) && camera.distance > 0
           && std::isfinite(camera.yaw) && std::isfinite(camera.pitch) && std::isfinite(camera.fovY);
}

Vec3 column(const std::array<double, 9> &r, int axis, double sign)
{
    Vec3 n{r[axis] * sign, r[3 + axis] * sign, r[6 + axis] * sign};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len > 0)
        n = {n[0] / len, n[1] / len, n[2] / len};
    return n;
}

// Fog range (eye-plane depth): complete a few robot lengths behind the
// target, so the ground fades into the horizon instead of ending in a seam
// of crowded lines. The "+ 1" keeps small boxes near the eye unfogged.
double fogStart(const Camera &camera) { return camera.distance * 1.5 + 1.0; }
double fogEnd(const Camera &camera) { return camera.distance * 4.0 + 4.0; }
// Half edge of the ground square: past full fog in every visible direction.
double groundHalf(const Camera &camera) { return (fogEnd(camera) + camera.distance) * 1.5; }

// Ground-plane geometry is clipped on the CPU to the half-space in front of
// the eye. Mesa's fixed-function fog uses |z_eye| per vertex and interpolates
// it, so a line or polygon reaching behind the eye comes out fogged all over
// (measured: the ground square and long grid lines turned horizon-white).
class FrontClipper
{
public:
    explicit FrontClipper(const Camera &camera)
        : m_eye(camera.eye()), m_minDepth(camera.nearPlane() * 1.01)
    {
        const Vec3 &t = camera.target;
        const Vec3 d{t[0] - m_eye[0], t[1] - m_eye[1], t[2] - m_eye[2]};
        const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        m_forward = len > 0 ? Vec3{d[0] / len, d[1] / len, d[2] / len} : Vec3{0, 0, -1};
    }

    // Signed distance in front of the clip plane (>= 0: kept).
    double side(const Vec3 &p) const
    {
        return (p[0] - m_eye[0]) * m_forward[0] + (p[1] - m_eye[1]) * m_forward[1]
               + (p[2] - m_eye[2]) * m_forward[2] - m_minDepth;
    }

    // Clips convex polygon `in` (n vertices) into `out`, which must hold
    // n + 1 vertices; returns the new vertex count (0 when all behind).
    int polygon(const Vec3 *in, int n, Vec3 *out) const
    {
        int count = 0;
        for (int i = 0; i < n; ++i) {
            const Vec3 &a = in[i];
            const Vec3 &b = in[(i + 1) % n];
            const double sa = side(a), sb = side(b);
            if (sa >= 0)
                out[count++] = a;
            if ((sa >= 0) != (sb >= 0))
                out[count++] = lerp(a, b, sa / (sa - sb));
        }
        return count;
    }

    // Clips segment a-b (with per-end alpha); false when all behind.
    bool segment(Vec3 &a, Vec3 &b, float &alphaA, float &alphaB) const
    {
        const double sa = side(a), sb = side(b);
        if (sa < 0 && sb < 0)
            return false;
        if (sa < 0 || sb < 0) {
            const double t = sa / (sa - sb);
            const Vec3 p = lerp(a, b, t);
            const float alpha = alphaA + (alphaB - alphaA) * static_cast<float>(t);
            if (sa < 0)
                a = p, alphaA = alpha;
            else
                b = p, alphaB = alpha;
        }
        return true;
    }

private:
    static Vec3 lerp(const Vec3 &a, const Vec3 &b, double t)
    {
        return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
    }

    Vec3 m_eye;
    Vec3 m_forward;
    double m_minDepth;
};

} // namespace

OffscreenRenderer::OffscreenRenderer(int width, int height)
{
    constexpr int maxSize = 16384;
    if (width < 1 || height < 1 || width > maxSize || height > maxSize) {
        m_lastError = "invalid image size " + std::to_string(width) + "x" + std::to_string(height);
        return;
    }
    try {
        m_rgba.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4u, 0);
        m_gl = std::make_unique<Gl>();
    } catch (const std::bad_alloc &) {
        m_lastError = "out of memory for a " + std::to_string(width) + "x" + std::to_string(height)
                      + " image";
        m_rgba.clear();
        return;
    }
    m_width = width;
    m_height = height;

    OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!context) {
        m_lastError = "OSMesaCreateContextExt failed";
        return;
    }
    m_context = context;
    if (!makeCurrent()) {
        OSMesaDestroyContext(context);
        m_context = nullptr;
        return;
    }
    if (const char *missing = m_gl->load()) {
        m_lastError = std::string("OSMesaGetProcAddress found no ") + missing;
        OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
        OSMesaDestroyContext(context);
        m_context = nullptr;
        return;
    }

    // State that never changes is set once; GL state belongs to the context.
    const Gl &gl = *m_gl;
    gl.ClearDepth(1.0);
    gl.ShadeModel(GL_FLAT);
    gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    gl.Hint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    gl.Hint(GL_FOG_HINT, GL_NICEST);
    gl.Fogi(GL_FOG_MODE, GL_LINEAR);
    const std::array<float, 4> fogColour{skyHorizon[0], skyHorizon[1], skyHorizon[2], 1.0f};
    gl.Fogfv(GL_FOG_COLOR, fogColour.data());
    const std::array<float, 4> noAmbient{0.0f, 0.0f, 0.0f, 1.0f};
    gl.LightModelfv(GL_LIGHT_MODEL_AMBIENT, noAmbient.data());
    const std::array<float, 4> lightAmbient{ambient, ambient, ambient, 1.0f};
    const std::array<float, 4> lightDiffuse{diffuse, diffuse, diffuse, 1.0f};
    const std::array<float, 4> lightSpecular{0.0f, 0.0f, 0.0f, 1.0f};
    gl.Lightfv(GL_LIGHT0, GL_AMBIENT, lightAmbient.data());
    gl.Lightfv(GL_LIGHT0, GL_DIFFUSE, lightDiffuse.data());
    gl.Lightfv(GL_LIGHT0, GL_SPECULAR, lightSpecular.data());
    gl.Enable(GL_LIGHT0);
    gl.ColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    gl.Enable(GL_COLOR_MATERIAL);
    gl.LineStipple(3, 0x3333);
    gl.PolygonOffset(1.0f, 1.0f);
    if (const GLenum error = gl.GetError(); error != GL_NO_ERROR) {
        char text[64];
        std::snprintf(text, sizeof text, "OpenGL error 0x%04x during setup", error);
        m_lastError = text;
        OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
        OSMesaDestroyContext(context);
        m_context = nullptr;
    }
}

OffscreenRenderer::~OffscreenRenderer()
{
    if (!m_context)
        return;
    // Unbind first so the thread is not left with a dangling current context.
    if (OSMesaGetCurrentContext() == m_context)
        OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(m_context);
}

bool OffscreenRenderer::makeCurrent()
{
    if (!OSMesaMakeCurrent(m_context, m_rgba.data(), GL_UNSIGNED_BYTE, m_width, m_height)) {
        m_lastError = "OSMesaMakeCurrent failed";
        return false;
    }
    // Row 0 of the buffer is the top row, as image files and Qt expect;
    // OSMesa flips while it copies out, so this costs nothing extra.
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    return true;
}

bool OffscreenRenderer::render(const WorldSnapshot &snapshot, const Camera &camera)
{
    if (!m_context) {
        if (m_lastError.empty())
            m_lastError = "renderer is not valid";
        return false;
    }
    if (!usable(camera)) {
        m_lastError = "camera has non-finite or non-positive values";
        return false;
    }
    if (!makeCurrent())
        return false;
    const Gl &gl = *m_gl;
    while (gl.GetError() != GL_NO_ERROR) {
        // Drop errors left by someone else so ours are reported accurately.
    }

    gl.Viewport(0, 0, m_width, m_height);
    // glClear obeys the write masks: open them all, so depth really resets
    // and alpha becomes opaque; alpha then stays 255 (blended lines would
    // otherwise write their coverage into it).
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.DepthMask(GL_TRUE);
    gl.ClearColor(skyHorizon[0], skyHorizon[1], skyHorizon[2], 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);

    drawSky(camera);

    const auto projection = camera.projectionMatrix(static_cast<double>(m_width) / m_height);
    const auto view = camera.viewMatrix();
    gl.MatrixMode(GL_PROJECTION);
    gl.LoadMatrixd(projection.data());
    gl.MatrixMode(GL_MODELVIEW);
    gl.LoadMatrixd(view.data());
    // A directional light (w = 0) given under the view matrix is fixed in
    // the world, not to the camera.
    const std::array<float, 4> lightPosition{static_cast<float>(toLight[0]),
                                             static_cast<float>(toLight[1]),
                                             static_cast<float>(toLight[2]), 0.0f};
    gl.Lightfv(GL_LIGHT0, GL_POSITION, lightPosition.data());
    gl.Fogf(GL_FOG_START, static_cast<float>(fogStart(camera)));
    gl.Fogf(GL_FOG_END, static_cast<float>(fogEnd(camera)));
    gl.Enable(GL_FOG);

    drawGround(snapshot, camera);
    drawBoxes(snapshot);

    gl.Disable(GL_FOG);
    // OSMesa copies the picture into m_rgba when the frame is finished.
    gl.Finish();
    if (const GLenum error = gl.GetError(); error != GL_NO_ERROR) {
        char text[48];
        std::snprintf(text, sizeof text, "OpenGL error 0x%04x", error);
        m_lastError = text;
        return false;
    }
    m_lastError.clear();
    return true;
}

void OffscreenRenderer::drawSky(const Camera &camera)
{
    const Gl &gl = *m_gl;
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_LIGHTING);
    gl.Disable(GL_FOG);
    gl.Disable(GL_BLEND);
    gl.DepthMask(GL_FALSE);
    gl.MatrixMode(GL_PROJECTION);
    gl.LoadIdentity();
    gl.MatrixMode(GL_MODELVIEW);
    gl.LoadIdentity();

    // The horizon of the infinite ground plane lies `pitch` above the view
    // centre; the clear colour (= horizon) covers everything below it.
    const double halfFov = std::clamp(camera.fovY, Camera::minFov, Camera::maxFov) / 2.0;
    const double horizonY = std::tan(camera.pitch) / std::tan(halfFov);
    if (horizonY >= 1.0)
        return;
    const double topElevation = halfFov - camera.pitch;
    const float t = static_cast<float>(std::clamp(std::sin(topElevation) * 1.6, 0.0, 1.0));
    const Rgb top = mix(skyHorizon, skyZenith, t);
    const double bottom = std::max(horizonY, -1.0);
    gl.Begin(GL_QUADS);
    gl.Color3f(skyHorizon[0], skyHorizon[1], skyHorizon[2]);
    gl.Vertex2d(-1.0, bottom);
    gl.Vertex2d(1.0, bottom);
    gl.Color3f(top[0], top[1], top[2]);
    gl.Vertex2d(1.0, 1.0);
    gl.Vertex2d(-1.0, 1.0);
    gl.End();
}

// The ground's layers, painted in order: the square (with depth), then
// shadows and grid lines in its plane without depth testing: no
// z-fighting, and the boxes drawn later still cover them.
struct OffscreenRenderer::GroundPainter
{
    const Gl &gl;
    const Camera &camera;
    const FrontClipper clip;
    const double cx, cy;
    const double pixelsPerMetre;

    GroundPainter(const Gl &gl, const Camera &camera, int viewHeight)
        : gl(gl), camera(camera), clip(camera), cx(camera.target[0]), cy(camera.target[1]),
          pixelsPerMetre(viewHeight * 0.5
                         / std::tan(std::clamp(camera.fovY, Camera::minFov, Camera::maxFov) / 2.0)
                         / camera.distance)
    {
    }

    // A convex polygon in front of the camera, as a triangle fan.
    void fan(const Vec3 *in, int n) const
    {
        Vec3 polygon[8];
        const int count = clip.polygon(in, n, polygon);
        for (int i = 1; i + 1 < count; ++i) {
            gl.Vertex3d(polygon[0][0], polygon[0][1], polygon[0][2]);
            gl.Vertex3d(polygon[i][0], polygon[i][1], polygon[i][2]);
            gl.Vertex3d(polygon[i + 1][0], polygon[i + 1][1], polygon[i + 1][2]);
        }
    }

    void line(Vec3 a, Vec3 b, const Rgb &c, float alphaA, float alphaB) const
    {
        if ((alphaA <= 0.0f && alphaB <= 0.0f) || !clip.segment(a, b, alphaA, alphaB))
            return;
        gl.Color4f(c[0], c[1], c[2], alphaA);
        gl.Vertex3d(a[0], a[1], a[2]);
        gl.Color4f(c[0], c[1], c[2], alphaB);
        gl.Vertex3d(b[0], b[1], b[2]);
    }

    // Lines closer than a few pixels on screen blur into a grey smudge, so
    // each grid level fades out as the camera zooms away (measured at the
    // target's distance).
    float density(double spacing) const
    {
        return static_cast<float>(std::clamp((spacing * pixelsPerMetre - 4.0) / 8.0, 0.0, 1.0));
    }

    // It writes depth so boxes sinking into the ground are cut off.
    void square(double half) const
    {
        gl.Enable(GL_DEPTH_TEST);
        gl.DepthFunc(GL_LESS);
        gl.DepthMask(GL_TRUE);
        gl.Begin(GL_TRIANGLES);
        gl.Color3f(groundColour[0], groundColour[1], groundColour[2]);
        const Vec3 corners[4]{{cx - half, cy - half, 0.0},
                              {cx + half, cy - half, 0.0},
                              {cx + half, cy + half, 0.0},
                              {cx - half, cy + half, 0.0}};
        fan(corners, 4);
        gl.End();
    }

    // Hard shadows: every box projected along the light onto z = 0. Opaque,
    // so overlapping faces do not darken twice.
    void shadows(const WorldSnapshot &snapshot) const
    {
        gl.Begin(GL_TRIANGLES);
        gl.Color3f(shadowColour[0], shadowColour[1], shadowColour[2]);
        for (const BoxSnapshot &box : snapshot.boxes) {
            if (!drawable(box))
                continue;
            auto corners = boxCorners(box);
            for (Vec3 &p : corners) {
                const double s = p[2] / toLight[2];
                p = {p[0] - toLight[0] * s, p[1] - toLight[1] * s, 0.0};
            }
            for (const Face &face : faces) {
                const Vec3 quad[4]{corners[face.corners[0]], corners[face.corners[1]],
                                   corners[face.corners[2]], corners[face.corners[3]]};
                fan(quad, 4);
            }
        }
        gl.End();
    }

    // Fine 10 cm lines near the target, fading out radially before they
    // crowd into a moire pattern in the distance. Each line is split into
    // segments so the fade follows the circle.
    void fineGrid() const
    {
        const float lod = density(fineCell);
        if (lod <= 0.0f)
            return;
        const double radius = std::clamp(camera.distance * 2.5, 0.5, 4.0);
        const auto fade = [&](const Vec3 &p) {
            const double r2 = ((p[0] - cx) * (p[0] - cx) + (p[1] - cy) * (p[1] - cy)) / (radius * radius);
            return lod * static_cast<float>(0.9 * std::max(0.0, 1.0 - r2));
        };
        gl.LineWidth(1.0f);
        gl.Begin(GL_LINES);
        for (int axis = 0; axis < 2; ++axis) {
            // axis 0: lines x = const running along y; axis 1: y = const.
            const double along = axis == 0 ? cx : cy;  // centre across the lines
            const double across = axis == 0 ? cy : cx; // centre along each line
            const long first = static_cast<long>(std::ceil((along - radius) / fineCell));
            const long last = static_cast<long>(std::floor((along + radius) / fineCell));
            for (long i = first; i <= last; ++i) {
                if (i % 10 == 0)
                    continue; // drawn as a metre line
                const double u = static_cast<double>(i) * fineCell;
                const double extent = std::sqrt(std::max(0.0, radius * radius - (u - along) * (u - along)));
                const auto point = [&](int s) {
                    const double v = across - extent + 2.0 * extent * s / fineSegments;
                    return axis == 0 ? Vec3{u, v, 0.0} : Vec3{v, u, 0.0};
                };
                Vec3 a = point(0);
                for (int s = 1; s <= fineSegments; ++s) {
                    const Vec3 b = point(s);
                    line(a, b, fineLineColour, fade(a), fade(b));
                    a = b;
                }
            }
        }
        gl.End();
    }

    // Metre lines, and 10 m lines for far views; the fog fades them with
    // distance. Where both coincide the line is darker.
    void metreGrid(double half) const
    {
        gl.LineWidth(1.5f);
        gl.Begin(GL_LINES);
        for (const double spacing : {1.0, 10.0}) {
            const float lod = density(spacing);
            if (lod <= 0.0f)
                continue;
            // Beyond ~100 lines per side they are fogged or sub-pixel anyway.
            const double reach = std::min(half, spacing * 100.0);
            for (int axis = 0; axis < 2; ++axis) {
                const double along = axis == 0 ? cx : cy;
                const double across = axis == 0 ? cy : cx;
                const long first = static_cast<long>(std::ceil((along - reach) / spacing));
                const long last = static_cast<long>(std::floor((along + reach) / spacing));
                for (long i = first; i <= last; ++i) {
                    const double u = static_cast<double>(i) * spacing;
                    const Vec3 a = axis == 0 ? Vec3{u, across - reach, 0.0} : Vec3{across - reach, u, 0.0};
                    const Vec3 b = axis == 0 ? Vec3{u, across + reach, 0.0} : Vec3{across + reach, u, 0.0};
                    line(a, b, metreLineColour, 0.9f * lod, 0.9f * lod);
                }
            }
        }
        gl.End();
    }
};

void OffscreenRenderer::drawGround(const WorldSnapshot &snapshot, const Camera &camera)
{
    // The ground is the plane z = 0. Seen from below it would hide nothing
    // useful and painting in its plane would be wrong, so skip it then.
    if (camera.eye()[2] <= 0.0)
        return;
    const Gl &gl = *m_gl;
    const GroundPainter ground(gl, camera, m_height);
    const double half = groundHalf(camera);
    ground.square(half);

    gl.Disable(GL_DEPTH_TEST);
    gl.DepthMask(GL_FALSE);
    ground.shadows(snapshot);
    gl.Enable(GL_BLEND);
    gl.Enable(GL_LINE_SMOOTH);
    ground.fineGrid();
    ground.metreGrid(half);
    gl.Disable(GL_LINE_SMOOTH);
    gl.Disable(GL_BLEND);
}

void OffscreenRenderer::drawBoxes(const WorldSnapshot &snapshot)
{
    if (snapshot.boxes.empty())
        return;
    const Gl &gl = *m_gl;
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);

    // Faces are pushed back a little so their outlines win the depth test.
    gl.Enable(GL_LIGHTING);
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.Begin(GL_QUADS);
    for (const BoxSnapshot &box : snapshot.boxes) {
        if (!drawable(box))
            continue;
        const Rgb c = boxColour(box, healthOf(snapshot, box.moduleId));
        gl.Color3f(c[0], c[1], c[2]);
        const auto r = boxRotation(box);
        const auto corners = boxCorners(box);
        for (const Face &face : faces) {
            const Vec3 n = column(r, face.axis, face.sign);
            gl.Normal3d(n[0], n[1], n[2]);
            for (int k : face.corners)
                gl.Vertex3d(corners[k][0], corners[k][1], corners[k][2]);
        }
    }
    gl.End();
    gl.Disable(GL_POLYGON_OFFSET_FILL);
    gl.Disable(GL_LIGHTING);

    // Outlines: thin and in the box's own darker colour for healthy modules
    // (edges read better than shading alone); thick and dark for failed ones,
    // dashed for a limp module. Line width cannot change inside Begin/End,
    // hence one pass per style.
    gl.DepthFunc(GL_LEQUAL);
    gl.DepthMask(GL_FALSE);
    enum class Style { Thin, Thick, Dashed };
    for (const Style style : {Style::Thin, Style::Thick, Style::Dashed}) {
        gl.LineWidth(style == Style::Thin ? 1.0f : 2.5f);
        if (style == Style::Dashed)
            gl.Enable(GL_LINE_STIPPLE);
        gl.Begin(GL_LINES);
        for (const BoxSnapshot &box : snapshot.boxes) {
            const ModuleHealth health = healthOf(snapshot, box.moduleId);
            const Style wanted = health == ModuleHealth::Healthy ? Style::Thin
                                 : health == ModuleHealth::Limp  ? Style::Dashed
                                                                 : Style::Thick;
            if (wanted != style || !drawable(box))
                continue;
            const Rgb c = boxColour(box, health);
            if (style == Style::Thin)
                gl.Color3f(c[0] * 0.55f, c[1] * 0.55f, c[2] * 0.55f);
            else
                gl.Color3f(0.10f, 0.05f, 0.05f);
            const auto corners = boxCorners(box);
            const auto edge = [&](int from, int to) {
                gl.Vertex3d(corners[from][0], corners[from][1], corners[from][2]);
                gl.Vertex3d(corners[to][0], corners[to][1], corners[to][2]);
            };
            for (int k = 0; k < 8; ++k)
                for (int bit = 1; bit < 8; bit <<= 1)
                    if (!(k & bit))
                        edge(k, k | bit);
            // A failed module is crossed out on every face.
            if (health != ModuleHealth::Healthy)
                for (const Face &face : faces) {
                    edge(face.corners[0], face.corners[2]);
                    edge(face.corners[1], face.corners[3]);
                }
        }
        gl.End();
        if (style == Style::Dashed)
            gl.Disable(GL_LINE_STIPPLE);
    }
    gl.DepthMask(GL_TRUE);
    gl.DepthFunc(GL_LESS);
}

} // namespace loco
