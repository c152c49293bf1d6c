// SPDX-License-Identifier: GPL-3.0-or-later
#include "camera.h"

#include "boxgeometry.h"
#include "sim/worldsnapshot.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace loco {

namespace {

using Vec3 = std::array<double, 3>;

Vec3 sub(const Vec3 &a, const Vec3 &b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3 &a, const Vec3 &b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Camera basis: forward (eye -> target), right, up. With no roll, right is
// always horizontal, which keeps the horizon level.
struct Basis
{
    Vec3 forward, right, up;
};

Basis basis(double yaw, double pitch)
{
    const double cp = std::cos(pitch), sp = std::sin(pitch);
    const double cy = std::cos(yaw), sy = std::sin(yaw);
    const Vec3 forward{-cp * cy, -cp * sy, -sp};
    const Vec3 right{-sy, cy, 0.0};
    // up = right x forward
    const Vec3 up{right[1] * forward[2] - right[2] * forward[1],
                  right[2] * forward[0] - right[0] * forward[2],
                  right[0] * forward[1] - right[1] * forward[0]};
    return {forward, right, up};
}

} // namespace

void Camera::orbit(double dyaw, double dpitch)
{
    if (std::isfinite(dyaw)) {
        // Wrapping keeps yaw small after hours of dragging, so cos/sin stay exact.
        yaw = std::remainder(yaw + dyaw, 2.0 * std::numbers::pi);
    }
    if (std::isfinite(dpitch))
        pitch = std::clamp(pitch + dpitch, minPitch, maxPitch);
}

void Camera::zoom(double factor)
{
    if (!(factor > 0.0) || !std::isfinite(factor))
        return;
    distance = std::clamp(distance * factor, minDistance, maxDistance);
}

namespace {

bool finite(const Vec3 &v)
{
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// Centroid of the box centres; boxes with a non-finite position (a diverged
// simulation) are left out so one bad box does not lose the camera.
bool centroid(const WorldSnapshot &snapshot, Vec3 &out)
{
    Vec3 sum{};
    int n = 0;
    for (const BoxSnapshot &box : snapshot.boxes) {
        if (!finite(box.position))
            continue;
        for (int i = 0; i < 3; ++i)
            sum[i] += box.position[i];
        ++n;
    }
    if (n == 0)
        return false;
    out = {sum[0] / n, sum[1] / n, sum[2] / n};
    return finite(out);
}

} // namespace

void Camera::follow(const WorldSnapshot &snapshot)
{
    Vec3 c;
    if (centroid(snapshot, c))
        target = c;
}

void Camera::frame(const WorldSnapshot &snapshot, double aspect)
{
    Vec3 c;
    if (!centroid(snapshot, c))
        return;
    if (!(aspect > 0.0) || !std::isfinite(aspect))
        aspect = 4.0 / 3.0;
    target = c;
    const double fov = std::clamp(fovY, minFov, maxFov);
    // Fit into ~85% of the picture so the robot does not touch the border.
    constexpr double margin = 0.85;
    const double tanY = std::tan(fov / 2.0) * margin;
    const double tanX = std::tan(fov / 2.0) * aspect * margin;
    const Basis b = basis(yaw, pitch);
    // A corner at camera coordinates (x, y, z along forward) from the target
    // is at depth d + z from the eye; it is inside the picture when
    // |x| <= (d + z) tanX and |y| <= (d + z) tanY.
    double needed = minDistance;
    for (const BoxSnapshot &box : snapshot.boxes) {
        for (const Vec3 &p : boxCorners(box)) {
            if (!finite(p))
                continue;
            const Vec3 rel = sub(p, c);
            const double x = dot(rel, b.right), y = dot(rel, b.up), z = dot(rel, b.forward);
            needed = std::max({needed, std::fabs(x) / tanX - z, std::fabs(y) / tanY - z,
                               0.05 - z});
        }
    }
    if (std::isfinite(needed))
        distance = std::clamp(needed, minDistance, maxDistance);
}

Camera Camera::framing(const WorldSnapshot &snapshot, double aspect)
{
    Camera camera;
    camera.frame(snapshot, aspect);
    return camera;
}

Vec3 Camera::eye() const
{
    const Basis b = basis(yaw, pitch);
    return {target[0] - distance * b.forward[0], target[1] - distance * b.forward[1],
            target[2] - distance * b.forward[2]};
}

double Camera::nearPlane() const
{
    return std::max(0.002, distance * 0.02);
}

double Camera::farPlane() const
{
    // Far enough for the renderer's fogged ground square (see
    // offscreenrenderer.cpp), which grows with the distance.
    return distance * 10.0 + 20.0;
}

std::array<double, 16> Camera::viewMatrix() const
{
    const Basis b = basis(yaw, pitch);
    const Vec3 e = eye();
    // Rows: right, up, -forward; translation moves the eye to the origin.
    return {b.right[0], b.up[0], -b.forward[0], 0.0,
            b.right[1], b.up[1], -b.forward[1], 0.0,
            b.right[2], b.up[2], -b.forward[2], 0.0,
            -dot(b.right, e), -dot(b.up, e), dot(b.forward, e), 1.0};
}

std::array<double, 16> Camera::projectionMatrix(double aspect) const
{
    if (!(aspect > 0.0) || !std::isfinite(aspect))
        aspect = 1.0;
    const double n = nearPlane(), f = farPlane();
    const double t = 1.0 / std::tan(std::clamp(fovY, minFov, maxFov) / 2.0);
    return {t / aspect, 0.0, 0.0, 0.0,
            0.0, t, 0.0, 0.0,
            0.0, 0.0, (f + n) / (n - f), -1.0,
            0.0, 0.0, 2.0 * f * n / (n - f), 0.0};
}

std::optional<std::array<double, 2>> Camera::project(const Vec3 &p, int width, int height) const
{
    if (width <= 0 || height <= 0)
        return std::nullopt;
    const auto v = viewMatrix();
    const auto pr = projectionMatrix(static_cast<double>(width) / height);
    std::array<double, 4> eyeP{}, clip{};
    for (int r = 0; r < 4; ++r)
        eyeP[r] = v[r] * p[0] + v[4 + r] * p[1] + v[8 + r] * p[2] + v[12 + r];
    for (int r = 0; r < 4; ++r)
        clip[r] = pr[r] * eyeP[0] + pr[4 + r] * eyeP[1] + pr[8 + r] * eyeP[2] + pr[12 + r] * eyeP[3];
    if (!(clip[3] > 1e-12))
        return std::nullopt;
    const double nx = clip[0] / clip[3], ny = clip[1] / clip[3];
    return std::array<double, 2>{(nx + 1.0) * 0.5 * width, (1.0 - ny) * 0.5 * height};
}

} // namespace loco
