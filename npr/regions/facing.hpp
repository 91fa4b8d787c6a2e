// npr/regions/facing: leaves turned toward the camera (Akagi et al. §3.5).
//
// A painter's leaves are flat dabs facing the viewer; a grown tree's blades
// point every way. Each leaf's frame turns about its base (the attachment
// point stays put, so clusters and path lengths do not change) by
// rate * theta, theta = the angle between its blade normal (front, Leaf::up)
// and the direction from the leaf to the eye, about the axis normal x
// to-eye. theta is at most 180 degrees, so no leaf ever turns more than that;
// a leaf facing exactly away turns about its own heading. rate 0 leaves the
// tree as grown, 1 makes every blade face the eye (paper: 0.36, 0.87, 1.0).
// Polygon leaves' outline points turn with them.
#pragma once

#include <glm/glm.hpp>

#include "plant/tree_model.hpp"

namespace canopy::npr::regions {

// The angle (radians, in [0, pi]) a leaf at `position` with normal `up`
// turns for `rate` in [0, 1] (clamped).
double facing_angle(glm::dvec3 position, glm::dvec3 up, glm::dvec3 eye, double rate);

// How one leaf turns: about `axis` through its base by the angle whose sine
// and cosine are s and c (none when `turned` is false).
struct LeafTurn {
    bool turned = false;
    glm::dvec3 axis{0.0, 1.0, 0.0};
    double s = 0.0, c = 1.0;
};
LeafTurn leaf_turn(const plant::Leaf& leaf, glm::dvec3 eye, double rate);

// A vector (relative to the leaf's base, or a normal) turned by `t`.
glm::dvec3 turn(const LeafTurn& t, glm::dvec3 v);

// A copy of `model` with every leaf turned toward `eye` by `rate`.
plant::TreeModel face_leaves(const plant::TreeModel& model, glm::dvec3 eye, double rate);

} // namespace canopy::npr::regions
