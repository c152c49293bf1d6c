// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

// OSMesa's context type (OSMesaContext is a pointer to it), declared here so
// this header does not pull in GL.
struct osmesa_context;

namespace loco {

struct Camera;
struct WorldSnapshot;

// Draws a WorldSnapshot into an RGBA8 image with OSMesa (software OpenGL,
// llvmpipe), for headless runs, video export and the 3D view alike.
//
// Every GL entry point is resolved through OSMesaGetProcAddress: in a
// process that also loads QtGui, GLVND's libOpenGL wins the symbol lookup
// for plain gl* calls and, having no context, silently draws nothing.
//
// Each render() makes this renderer's context current, so several renderers
// can be used from one thread. A renderer must be used by one thread at a
// time (the current OSMesa context is per thread); different renderers may
// run in different threads concurrently. The context stays current after
// render(); code that uses OSMesa itself must make its own context current.
//
// Cost: to measure fps, time a loop of render() calls; nothing is allocated
// per frame.
class OffscreenRenderer final
{
public:
    // Never throws for GL reasons: on failure isValid() is false and
    // lastError() says why. Sizes must be 1..16384.
    OffscreenRenderer(int width, int height);
    ~OffscreenRenderer();

    OffscreenRenderer(const OffscreenRenderer &) = delete;
    OffscreenRenderer &operator=(const OffscreenRenderer &) = delete;
    OffscreenRenderer(OffscreenRenderer &&) = delete;
    OffscreenRenderer &operator=(OffscreenRenderer &&) = delete;

    bool isValid() const { return m_context != nullptr; }
    int width() const { return m_width; }
    int height() const { return m_height; }

    // Draws sky, the ground plane z = 0 with its grid, box shadows and the
    // boxes (module colours, head halves darker; failed modules lose their
    // colour and are outlined and crossed out in black: stuck light grey,
    // limp dark grey dashed, weak amber-grey). Boxes with non-finite poses are skipped. Returns false (and
    // sets lastError()) when the renderer is invalid, the camera has
    // non-finite values or GL failed; the image is then unspecified. On
    // success lastError() is empty.
    bool render(const WorldSnapshot &snapshot, const Camera &camera);

    // width * height * 4 bytes, RGBA, top row first, valid after render().
    const std::vector<std::uint8_t> &rgba() const { return m_rgba; }
    std::string lastError() const { return m_lastError; }

private:
    struct Gl;
    struct GroundPainter;

    bool makeCurrent();
    void drawSky(const Camera &camera);
    void drawGround(const WorldSnapshot &snapshot, const Camera &camera);
    void drawBoxes(const WorldSnapshot &snapshot);

    int m_width = 0;
    int m_height = 0;
    ::osmesa_context *m_context = nullptr; // an OSMesaContext
    std::unique_ptr<Gl> m_gl;              // entry points, loaded once
    std::vector<std::uint8_t> m_rgba;
    std::string m_lastError;
};

} // namespace loco
