// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <optional>

namespace loco {

struct WorldSnapshot;

// An orbit camera around `target`. World frame: z up, x forward (robots
// walk +x), metres. Angles are radians so callers never guess the unit.
// The eye sits at
//   target + distance * (cos pitch cos yaw, cos pitch sin yaw, sin pitch),
// so yaw = -pi/2 looks along +y with +x to the right of the picture, and
// pitch is the elevation above the horizontal. There is no roll: the
// horizon is always level.
struct Camera
{
    // Pitch stays strictly between the horizon and the zenith: at the
    // zenith the view's "up" is undefined, and below the horizon the eye
    // would dive under the ground plane.
    static constexpr double minPitch = 0.02;
    static constexpr double maxPitch = 1.55;
    // 2 cm to 200 m covers one module close up to a long run seen whole.
    static constexpr double minDistance = 0.02;
    static constexpr double maxDistance = 200.0;
    static constexpr double minFov = 0.1;
    static constexpr double maxFov = 2.5;

    std::array<double, 3> target{0.0, 0.0, 0.05};
    double distance = 1.0;
    double yaw = -1.92;    // eye at the robot's right, slightly behind it
    double pitch = 0.35;   // 20 degrees above the horizon: a strip of sky shows
    double fovY = 0.785;   // vertical field of view, ~45 degrees

    // Rotates the eye around the target; pitch is clamped, yaw wraps.
    void orbit(double dyaw, double dpitch);
    // Multiplies the distance (factor < 1 moves closer); clamped. A
    // non-positive or non-finite factor is ignored.
    void zoom(double factor);
    // Moves the target to the boxes' centroid, keeping angles and distance:
    // a chase camera that leaves the user's zoom alone. No boxes: no change.
    void follow(const WorldSnapshot &snapshot);
    // Centres on the boxes' centroid and picks the distance at which every
    // box corner fits into a picture of the given width/height `aspect`,
    // keeping yaw, pitch and field of view. No boxes: no change.
    void frame(const WorldSnapshot &snapshot, double aspect);
    // A default-angle camera that frames `snapshot` (see frame()).
    static Camera framing(const WorldSnapshot &snapshot, double aspect = 4.0 / 3.0);

    std::array<double, 3> eye() const;
    // Near/far clip distances used by projectionMatrix(): tied to the
    // distance so depth precision follows the zoom.
    double nearPlane() const;
    double farPlane() const;
    // OpenGL-style column-major 4x4 matrices (glLoadMatrixd order).
    std::array<double, 16> viewMatrix() const;
    std::array<double, 16> projectionMatrix(double aspect) const;
    // Pixel position (x right, y down, origin at the top-left corner of the
    // top-left pixel) of world point `p` in a width x height picture;
    // nullopt when the point is behind the eye.
    std::optional<std::array<double, 2>> project(const std::array<double, 3> &p,
                                                 int width, int height) const;
};

} // namespace loco
