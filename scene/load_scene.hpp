// scene/load_scene: a Scene's tree read (or grown) and framed, ready to draw
// any number of times: a still once, an animation once per frame.
//
// The framing rule lives here and nowhere else: the camera looks from the
// source's own direction (or the Scene's azimuth and elevation) and holds
// what is drawn (a mesh's vertices; a grown tree's segment ends, leaves and
// polygons, padded by the largest leaf and branch) within the margin. So a
// program that links the library frames a tree exactly as `canopy render`.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/status.hpp"
#include "raster/camera.hpp"
#include "scene/draw.hpp"
#include "scene/mesh_source.hpp"
#include "scene/scene.hpp"
#include "scene/tree_source.hpp"

namespace canopy::scene {

// A loaded tree and the camera that frames it. Not copyable or movable:
// draw() points into it.
struct LoadedScene {
    std::optional<TreeSource> grown;     // a preset or an L-system file
    std::optional<LoadedMesh> mesh;      // a mesh file
    std::string name;                    // the source, for messages
    glm::dvec3 direction{0.0, 0.0, 1.0}; // toward the camera
    std::vector<glm::vec3> frame_points; // what the framing holds
    float frame_pad = 0.0f;              // each point grown by this
    raster::Camera camera;               // the Scene's size, framed
    // Everything the source warned of (an OBJ's unknown statements, a
    // texture not found, a grammar's unknown global), in order.
    std::vector<Error> warnings;

    const plant::TreeModel& tree() const { return mesh ? mesh->tree.tree : grown->tree.model; }
    // What a style draws from (no pool, budget or warning sink set).
    DrawContext draw() const;

    LoadedScene() = default;
    LoadedScene(const LoadedScene&) = delete;
    LoadedScene& operator=(const LoadedScene&) = delete;
};

// Appends what the framing of a grown tree must hold (its segment ends,
// leaves and polygon points) to `points`; returns the pad every point is
// grown by (the largest branch radius or leaf size). A mesh is framed by its
// vertices instead.
float framing_points(const plant::TreeModel& tree, std::vector<glm::vec3>& points);

// Checks the Scene's own fields (size, camera ranges, max_work, one tree
// source), without reading anything.
Status validate_scene(const Scene& scene);

// Reads the tree (files are read here) and frames it.
Result<std::unique_ptr<LoadedScene>> load_scene(const Scene& scene);

// Direction toward the camera from azimuth (degrees about +y, 0 = +z) and
// elevation, and back.
glm::dvec3 direction_from(double azimuth_deg, double elevation_deg);
void angles_of(glm::dvec3 dir, double& azimuth, double& elevation);

} // namespace canopy::scene
