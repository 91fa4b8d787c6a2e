#include "npr/regions/facing.hpp"

#include <algorithm>
#include <cmath>

#include "raster/dmath.hpp"

namespace canopy::npr::regions {
namespace {

glm::dvec3 unit_or(glm::dvec3 v, glm::dvec3 fallback) {
    double len = glm::length(v);
    return len > 1e-12 ? v / len : fallback;
}

// Rodrigues' rotation of v about the unit axis k by (sin a, cos a).
glm::dvec3 rotate(glm::dvec3 v, glm::dvec3 k, double s, double c) {
    return v * c + glm::cross(k, v) * s + k * (glm::dot(k, v) * (1.0 - c));
}

} // namespace

double facing_angle(glm::dvec3 position, glm::dvec3 up, glm::dvec3 eye, double rate) {
    rate = std::clamp(rate, 0.0, 1.0);
    glm::dvec3 n = unit_or(up, glm::dvec3(0.0, 0.0, 1.0));
    glm::dvec3 to_eye = unit_or(eye - position, n);
    double cosine = std::clamp(glm::dot(n, to_eye), -1.0, 1.0);
    return rate * dmath::acos(cosine);
}

LeafTurn leaf_turn(const plant::Leaf& leaf, glm::dvec3 eye, double rate) {
    LeafTurn t;
    if (!(rate > 0.0)) return t;
    glm::dvec3 n = unit_or(leaf.up, glm::dvec3(0.0, 0.0, 1.0));
    glm::dvec3 to_eye = unit_or(eye - leaf.position, n);
    double angle = facing_angle(leaf.position, n, eye, rate);
    if (!(angle > 0.0)) return t;
    glm::dvec3 axis = glm::cross(n, to_eye);
    if (glm::length(axis) < 1e-12) axis = leaf.heading; // facing exactly away
    t.axis = unit_or(axis, glm::dvec3(0.0, 1.0, 0.0));
    dmath::sincos(angle, &t.s, &t.c);
    t.turned = true;
    return t;
}

glm::dvec3 turn(const LeafTurn& t, glm::dvec3 v) {
    return t.turned ? rotate(v, t.axis, t.s, t.c) : v;
}

plant::TreeModel face_leaves(const plant::TreeModel& model, glm::dvec3 eye, double rate) {
    plant::TreeModel out = model;
    if (!(rate > 0.0)) return out;
    for (auto& leaf : out.leaves) {
        const LeafTurn t = leaf_turn(leaf, eye, rate);
        if (!t.turned) continue;
        leaf.heading = turn(t, leaf.heading);
        leaf.left = turn(t, leaf.left);
        leaf.up = turn(t, leaf.up);
        for (uint32_t k = 0; k < leaf.point_count; ++k) {
            size_t p = size_t(leaf.first_point) + k;
            if (p >= out.polygon_points.size()) break;
            out.polygon_points[p] = leaf.position + turn(t, out.polygon_points[p] - leaf.position);
        }
    }
    return out;
}

} // namespace canopy::npr::regions
