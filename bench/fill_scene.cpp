#include "bench/fill_scene.hpp"

#include <algorithm>
#include <cmath>

#include "core/rng.hpp"

namespace canopy::bench {

FillScene make_fill_scene(uint32_t count, int width, int height, uint64_t seed, double min_area,
                          double max_area) {
    FillScene s;
    Rng rng(seed);
    s.mesh.positions.reserve(size_t(count) * 3);
    s.mesh.indices.reserve(size_t(count) * 3);
    for (uint32_t t = 0; t < count; ++t) {
        // A random shape in the unit square, rejected while it is a sliver.
        glm::dvec2 p[3];
        double area2 = 0.0;
        for (;;) {
            for (auto& v : p) v = {rng.uniform(), rng.uniform()};
            area2 = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y);
            double longest = 0.0;
            for (int e = 0; e < 3; ++e) {
                glm::dvec2 d = p[(e + 1) % 3] - p[e];
                longest = std::max(longest, d.x * d.x + d.y * d.y);
            }
            if (std::fabs(area2) * 0.5 >= longest / 8.0) break;
        }
        // Scale it to the wanted area about its centroid, then place it.
        double area = rng.uniform(min_area, max_area);
        double k = std::sqrt(area / (std::fabs(area2) * 0.5));
        glm::dvec2 c = (p[0] + p[1] + p[2]) / 3.0;
        glm::dvec2 lo(1e30), hi(-1e30);
        for (auto& v : p) {
            v = (v - c) * k;
            lo = glm::min(lo, v);
            hi = glm::max(hi, v);
        }
        // One draw per statement: the order of a call's arguments is unspecified
        // (gcc and clang differ), and the scene must not depend on the compiler.
        // y first keeps the scenes gcc has always made.
        const double at_y = rng.uniform(-lo.y, double(height) - hi.y);
        const double at_x = rng.uniform(-lo.x, double(width) - hi.x);
        glm::dvec2 at(at_x, at_y);
        float z = -float(rng.uniform(0.01, 0.99));
        for (auto& v : p) {
            s.mesh.indices.push_back(uint32_t(s.mesh.positions.size()));
            s.mesh.positions.push_back({float(v.x + at.x), float(v.y + at.y), z});
        }
        s.total_area += area;
    }
    // Orthographic: x in [0, w] and y in [0, h] to [-1, 1], eye z in [-1, 0] to clip z [1, -1].
    raster::Camera& cam = s.camera;
    cam.width = width;
    cam.height = height;
    cam.orthographic = true;
    cam.eye = {0.5f * float(width), 0.5f * float(height), 1.0f};
    cam.view = glm::mat4(1.0f);
    cam.proj = glm::mat4(1.0f);
    cam.proj[0][0] = 2.0f / float(width);
    cam.proj[1][1] = 2.0f / float(height);
    cam.proj[2][2] = -2.0f;
    cam.proj[3][0] = -1.0f;
    cam.proj[3][1] = -1.0f;
    cam.proj[3][2] = -1.0f;
    return s;
}

} // namespace canopy::bench
