// scene/scene: everything one picture needs, as plain data: the tree's
// source, the camera, the style and its options, the output size and the
// background. A scene file (`canopy render scene.toml`, docs/scenes.md) and
// the command line fill one; so can a program, field by field.
//
// Why a library type and not the CLI's flags: a program that embeds Canopy
// must get exactly `canopy render`'s pixels from the same settings. So the
// framing, the tree loading, the styles' defaults and the background live
// here (scene/render.hpp draws a Scene), and `canopy render` only turns its
// flags into a Scene.
//
// A Scene is a value: copy it, change a field, render again. The defaults
// are `canopy render`'s defaults, field for field.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "npr/blobs/blob_options.hpp"
#include "npr/regions/region_options.hpp"
#include "raster/image.hpp"
#include "raster/shade.hpp"
#include "scene/mesh_source.hpp"
#include "scene/tree_source.hpp"
#include "scene/work_limits.hpp"

namespace canopy::scene {

enum class Style : uint8_t {
    Photo,   // photoreal: textured bark and leaves under Phong lights
    Blobs,   // Dudley & Grimm: leaf groups as outlined colour washes with photoreal detail
    Regions, // Akagi et al.: flat paint regions from shading layer functions
};

// "photo", "blobs", "regions".
const char* style_name(Style style);
std::optional<Style> style_from_name(std::string_view name);

// A key light from up-right-front and a cool fill from the left, over a soft
// ambient: reads as daylight without a sky. The photo style's default.
raster::LightSet photo_lights();

struct PhotoOptions {
    int sides = 0;                            // sides of each branch cylinder, 0..64 (0 = the view file's)
    double leaf_thickness = 0.02;             // fraction of leaf size, 0..0.5 (0 = a single sheet)
    raster::LightSet lights = photo_lights(); // world space
};

struct BlobsSpec {
    npr::blobs::BlobOptions options; // options.background is replaced by Scene::background
    // The branch diameter below which leaves form a group; unset = the
    // tree's own (a preset's, else relative to the tree's size).
    std::optional<double> division_diameter;
};

struct RegionsSpec {
    // The oil preset (npr/regions/palette.hpp), as `canopy render --style regions`.
    npr::regions::RegionOptions options = default_region_options();
    // A mesh's "leaves" are the modeller's parts, often whole sprays of cards:
    // turning them toward the camera tears the crown apart, so a mesh keeps
    // its pose (facing rate 0) unless this is set.
    bool facing_rate_set = false;
    // A painting to lay the tree over (Fig. 1 of Akagi et al.): PNG or JPEG,
    // resized by painting_scale, the tree's centre at (tree_x, tree_y) of it.
    std::string painting;
    // Or the painting itself, already in memory (a program's own, the
    // gallery's painted landscape): used instead of the file when set.
    std::shared_ptr<const raster::ImageRGBA8> painting_image;
    double painting_scale = 1.0, tree_x = 0.5, tree_y = 0.5;

    static npr::regions::RegionOptions default_region_options();
};

struct CameraSpec {
    // Degrees about +y (0 = from +z) and above the horizon; unset = the
    // tree source's own view (a preset's, else from +z).
    std::optional<double> azimuth, elevation;
    double fov = 35.0;    // vertical, degrees, 5..120
    double margin = 1.05; // framing margin around the tree, 0.5..4 (1 = touching the frame)
};

struct Scene {
    // The tree: exactly one of a preset (tree.preset, or the default preset
    // when nothing is set), an L-system file (tree.file) or a mesh (mesh.file).
    TreeSpec tree;
    MeshSpec mesh;
    CameraSpec camera;
    Style style = Style::Photo;
    int width = 1024, height = 1024;
    glm::vec4 background{1.0f, 1.0f, 1.0f, 1.0f}; // RGBA in [0, 1]; alpha 0 = transparent
    // Samples per pixel of the final image (raster/samples.hpp): 1, 4, 8 or
    // 16, every style. 4 by default: antialiased edges and whole thin twigs
    // for about twice a one-sample frame's time (docs/benchmarks.md).
    int samples = 4;
    // Pixel visits a render may make, as a multiple of its pixels (0 = no
    // bound; scene/work_limits.hpp).
    double max_work = kDefaultMaxWork;
    PhotoOptions photo;
    BlobsSpec blobs;
    RegionsSpec regions;
};

} // namespace canopy::scene
