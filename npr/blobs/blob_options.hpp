// npr/blobs/blob_options: every knob of the blob style (Dudley & Grimm), in
// one plain struct with the paper's settings as defaults.
//
// A user tuning a blob picture should find every option the paper names
// here, documented with its unit, so the CLI flags and the scene-file keys
// are a one-to-one copy of this struct and nothing hides in the code.
#pragma once

#include "npr/blobs/bspline.hpp"
#include "npr/blobs/outline_fit.hpp"

#include <cstdint>

#include <glm/glm.hpp>

#include "raster/shade.hpp"

namespace canopy::npr::blobs {

// Where the leaf and bark textures go (paper §3.2: "leaf only, branch only,
// and recursively"; "applied to every face or stretched out over a leaf").
enum class TextureTarget : uint8_t { Both, LeavesOnly, BranchesOnly, None };
enum class TextureMapping : uint8_t { PerLeaf, PerFace };

// The blend light (paper §4.1-4.2.2): lights the grey blob mesh to make the
// alpha mask. Light parts of the mask show the colour wash, dark parts the
// photoreal detail.
struct BlendLight {
    // Direction toward the light in VIEW space (x right, y up, z toward the
    // viewer): the paper places it "relative to the view point", "to the
    // right and up" (§5, Fig. 9a). Mostly to the side, so the blob's slopes
    // toward it take the wash and the slopes away the leaves; a light in
    // front of the viewer (0.7, 0.7, 1) lit every blob about the same, and
    // moving it below and left changed a frame by only 5/255 on average.
    glm::vec3 direction{1.0f, 1.0f, 0.35f};
    // Scales both shares below; the paper lets the user choose it. At 2 the
    // slopes facing the light reach a mask of 1 (all wash) with the paper's
    // 70 % diffuse, where 1 capped every pixel at 70 % wash.
    float strength = 2.0f;
    float diffuse = 0.7f; // paper: 70 % diffuse
    float ambient = 0.0f; // paper: 0 % ambient
};

// The scene lights the style defaults to: a warm key from up-right-front
// over a soft sky ambient, so the colour wash reads light on one side and
// dark on the other (as a painter's wash does).
inline raster::LightSet blob_scene_lights() {
    raster::LightSet s;
    s.ambient = glm::vec3(0.30f, 0.32f, 0.34f);
    raster::Light key;
    key.vector = glm::vec3(0.6f, 0.8f, 0.6f);
    key.color = glm::vec3(1.0f, 0.97f, 0.9f);
    key.diffuse = 0.9f;
    key.specular = 0.1f;
    s.lights = {key};
    return s;
}

struct BlobOptions {
    // Grouping (paper §3.1). Branches at least this thick are structure, in
    // the tree's own units; 0 = relative to the tree's size
    // (plant::default_division_diameter: 0.35 of its thickest branch, about
    // 20 leafy groups on the default tree). Presets bring their own.
    double division_diameter = 0.0;
    // Structure branches drawn: generation 1 (trunk) up to this level; 0 = none.
    int structure_level = 4;
    // Each group's own branches drawn from where they leave the structure up
    // to where they enter its blob's outline (npr/blobs/attach.hpp), so no
    // blob floats and no limb ends in a stump. The paper draws none of a
    // group's branches ("omitting smaller ones in the leaf groups"): false.
    bool attach_branches = true;

    // Shrink-wrap (§4.2.1).
    int control_points = 20;  // 3..limits::kMaxControlPoints
    float shrink_step = 0.2f; // share of the distance to the centre moved per step, (0, 1)
    int spline_samples = 8;   // polygon points per B-spline span, 1..limits::kMaxSplineSamples

    // Blob geometry: sigma of each Gaussian peak as a share of the blob's
    // radius (mean distance of the control points from the centre), and the
    // height of the 10x10 height field in grid units. The paper's 1 (of 10)
    // tilts the normals by at most ~15 degrees, too little for the wash and
    // the mask to show the blob's shape at our light settings; 3 reads well.
    float gaussian_width = 0.55f;
    float blob_height = 3.0f;

    // Lights. Scene lights are in world space (raster::Light), and light the
    // detail, the colour wash and the structure alike.
    raster::LightSet scene_lights = blob_scene_lights();
    BlendLight blend_light;

    // Outline (§4.2.2): colour = mix(blob colour, outline_color, outline_mix);
    // width in pixels, outline_width where the edge faces away from
    // outline_direction, growing to outline_wide_width where the edge's
    // outward normal points along it. Direction in screen space with y UP;
    // the paper thickens edges "to the left" of the blob: (-1, 0).
    glm::vec3 outline_color{0.0f, 0.0f, 0.0f};
    float outline_mix = 1.0f; // black: "The edges are black" (§6, both the tree and the bush)
    float outline_width = 1.0f;
    float outline_wide_width = 3.5f;
    glm::vec2 outline_direction{-1.0f, 0.0f};
    // The outline's curve through the shrink-wrapped points: the paper's
    // B-spline (inside the points: leaf tips fall outside the blob), or one
    // through them (more of the group's leaves inside; bspline.hpp).
    OutlineCurve outline_curve = OutlineCurve::BSpline;
    // How the outline meets the leaves (outline_fit.hpp). The paper's
    // shrink-wrap (the default: the paper's look) keeps 65 % of a group's
    // leaf pixels inside its blob on the default tree (the rest poke out, and
    // leave holes in the crown); Leaves moves the points out to the outermost
    // leaf along each ray and pushes the curve out wherever a leaf pixel is
    // still outside: every one inside, fuller and heavier blobs.
    OutlineFit outline_fit = OutlineFit::Paper;
    // The frame size the widths are for (its shorter side, pixels): a frame
    // of s pixels draws them s / outline_reference times as wide (at most
    // limits::kMaxOutlineWidth), so an outline is the same share of the
    // picture at any size; 0 = the widths are fixed pixels.
    float outline_reference = 256.0f;

    // Per-leaf silhouette edges on the detail (§4.2.2, Raskar & Cohen), one
    // pixel wide. Tone -1 = black, 0 = the average leaf colour, +1 = white.
    bool silhouettes = false;
    float silhouette_tone = -1.0f;

    // Detail amount: 1 = the paper's formula, 0 = colour wash only; the
    // mask's alpha a becomes 1 - amount * (1 - a).
    float detail = 1.0f;

    TextureTarget texture_target = TextureTarget::Both;
    TextureMapping texture_mapping = TextureMapping::PerLeaf;
    int texture_size = 128;
    uint64_t texture_seed = 1;

    glm::vec4 background{1.0f, 1.0f, 1.0f, 1.0f}; // RGBA in [0, 1]

    // Use the scalar references instead of the SIMD kernels (for tests).
    bool scalar_reference = false;
};

} // namespace canopy::npr::blobs
