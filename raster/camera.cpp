#include "raster/camera.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "raster/dmath.hpp"
#include "raster/limits.hpp"

namespace canopy::raster {
namespace {

// glm::lookAt, written out so the whole camera uses only + - * / sqrt.
glm::mat4 view_matrix(glm::vec3 eye, glm::vec3 target, glm::vec3 up) {
    glm::vec3 f = glm::normalize(target - eye);
    glm::vec3 s = glm::cross(f, up);
    if (glm::dot(s, s) < 1e-12f)
        s = glm::cross(f, std::fabs(f.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0));
    s = glm::normalize(s);
    glm::vec3 u = glm::cross(s, f);
    glm::mat4 m(1.0f);
    m[0][0] = s.x;
    m[1][0] = s.y;
    m[2][0] = s.z;
    m[0][1] = u.x;
    m[1][1] = u.y;
    m[2][1] = u.z;
    m[0][2] = -f.x;
    m[1][2] = -f.y;
    m[2][2] = -f.z;
    m[3][0] = -glm::dot(s, eye);
    m[3][1] = -glm::dot(u, eye);
    m[3][2] = glm::dot(f, eye);
    return m;
}

} // namespace

Camera look_at(glm::vec3 eye, glm::vec3 target, glm::vec3 up, float fovy_deg, int width, int height,
               float near_plane, float far_plane) {
    Camera c;
    c.width = width;
    c.height = height;
    c.eye = eye;
    c.view = view_matrix(eye, target, up);
    double t = dmath::tan(dmath::radians(double(fovy_deg)) * 0.5);
    double aspect = double(width) / double(height);
    glm::mat4 p(0.0f);
    p[0][0] = float(1.0 / (aspect * t));
    p[1][1] = float(1.0 / t);
    p[2][2] = -(far_plane + near_plane) / (far_plane - near_plane);
    p[2][3] = -1.0f;
    p[3][2] = -(2.0f * far_plane * near_plane) / (far_plane - near_plane);
    c.proj = p;
    return c;
}

Camera look_at_ortho(glm::vec3 eye, glm::vec3 target, glm::vec3 up, float half_height, int width, int height,
                     float near_plane, float far_plane) {
    Camera c;
    c.width = width;
    c.height = height;
    c.eye = eye;
    c.orthographic = true;
    c.view = view_matrix(eye, target, up);
    float half_width = half_height * float(width) / float(height);
    glm::mat4 p(1.0f);
    p[0][0] = 1.0f / half_width;
    p[1][1] = 1.0f / half_height;
    p[2][2] = -2.0f / (far_plane - near_plane);
    p[3][2] = -(far_plane + near_plane) / (far_plane - near_plane);
    c.proj = p;
    return c;
}

Camera frame_bounds(glm::vec3 lo, glm::vec3 hi, glm::vec3 dir, glm::vec3 up, float fovy_deg, int width,
                    int height, float margin) {
    glm::vec3 centre = (lo + hi) * 0.5f;
    float radius = glm::length(hi - lo) * 0.5f;
    if (!(radius > 0.0f)) radius = 1.0f;
    double half = dmath::radians(double(fovy_deg)) * 0.5;
    double aspect = double(width) / double(height);
    // The sphere must fit the narrower of the two fields of view.
    double s = dmath::sin(half);
    if (aspect < 1.0) s = s * aspect; // approximation of the horizontal half-angle's sine, conservative
    double dist = double(radius) * double(margin) / s;
    glm::vec3 d = glm::normalize(dir);
    glm::vec3 eye = centre - d * float(dist);
    float near_plane = std::max(float(dist) - radius * 1.5f, float(dist) * 0.01f);
    float far_plane = float(dist) + radius * 1.5f;
    return look_at(eye, centre, up, fovy_deg, width, height, near_plane, far_plane);
}

Status check_frameable(std::span<const glm::vec3> points, float pad) {
    if (points.empty()) return {};
    float largest = 0.0f;
    glm::vec3 lo = points[0], hi = points[0];
    for (const glm::vec3& p : points) {
        for (int k = 0; k < 3; ++k) {
            if (!(p[k] - p[k] == 0.0f))
                return make_error(ErrorKind::InvalidInput, "a coordinate is not a finite number");
            largest = std::max(largest, std::fabs(p[k]));
        }
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    if (largest > limits::kMaxFrameCoordinate) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "coordinates up to %.3g are too large to frame (the limit is %.0e)",
                      double(largest), double(limits::kMaxFrameCoordinate));
        return make_error(ErrorKind::InvalidInput, buf);
    }
    const glm::dvec3 size = glm::dvec3(hi) - glm::dvec3(lo) + 2.0 * double(pad);
    const double extent = 0.5 * std::sqrt(glm::dot(size, size));
    if (extent == 0.0)
        return make_error(ErrorKind::InvalidInput,
                          "every point is at one place (zero extent): nothing to frame");
    if (extent < double(limits::kMinFrameExtentRatio) * double(largest) || extent < 1e-15) {
        char buf[128];
        std::snprintf(buf, sizeof buf, "its extent (%.3g) is too small to frame at coordinates up to %.3g",
                      extent, double(largest));
        return make_error(ErrorKind::InvalidInput, buf);
    }
    return {};
}

Camera frame_points(std::span<const glm::vec3> points, float pad, glm::vec3 dir, glm::vec3 up, float fovy_deg,
                    int width, int height, float margin) {
    if (points.empty())
        return frame_bounds(glm::vec3(-1.0f), glm::vec3(1.0f), dir, up, fovy_deg, width, height, margin);
    glm::vec3 lo = points[0], hi = points[0];
    for (const glm::vec3& p : points) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    lo -= glm::vec3(pad);
    hi += glm::vec3(pad);
    const glm::vec3 centre = (lo + hi) * 0.5f;
    const float radius = glm::length(hi - lo) * 0.5f;
    // The camera's axes, as view_matrix builds them.
    const glm::vec3 fwd = glm::normalize(dir);
    const glm::mat4 v = view_matrix(glm::vec3(0.0f), fwd, up);
    const glm::vec3 right(v[0][0], v[1][0], v[2][0]), upv(v[0][1], v[1][1], v[2][1]);
    const double ty = dmath::tan(dmath::radians(double(fovy_deg)) * 0.5) / double(margin);
    const double tx = ty * double(width) / double(height);
    // Distance from the centre so that every point (x, y at depth d - z) fits.
    double dist = double(radius) * 0.01;
    for (const glm::vec3& p : points) {
        const glm::vec3 r = p - centre;
        const double x = std::fabs(double(glm::dot(r, right))) + pad,
                     y = std::fabs(double(glm::dot(r, upv))) + pad;
        const double z = -double(glm::dot(r, fwd)) + pad; // toward the camera
        dist = std::max({dist, z + x / tx, z + y / ty});
    }
    const glm::vec3 eye = centre - fwd * float(dist);
    const float near_plane = std::max(float(dist) - radius * 1.5f, float(dist) * 0.01f);
    const float far_plane = float(dist) + radius * 1.5f;
    return look_at(eye, centre, up, fovy_deg, width, height, near_plane, far_plane);
}

Camera frame_box(glm::vec3 lo, glm::vec3 hi, glm::vec3 dir, glm::vec3 up, float fovy_deg, int width,
                 int height, float margin) {
    glm::vec3 corners[8];
    for (int i = 0; i < 8; ++i)
        corners[i] = glm::vec3((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
    return frame_points(corners, 0.0f, dir, up, fovy_deg, width, height, margin);
}

} // namespace canopy::raster
