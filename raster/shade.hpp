// raster/shade: G-buffer to colour, as many times as a style needs.
//
// Phong (ambient + diffuse + specular) under any set of directional and point
// lights, textures sampled bilinearly, two-sided materials lit from the side
// the eye sees. Every pixel is computed by the same float operations in the
// same order, in SIMD and in the scalar reference alike, and turned to bytes
// by to_u8 (image.hpp).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "raster/gbuffer.hpp"
#include "raster/image.hpp"
#include "raster/rasterizer.hpp"

namespace canopy::raster {

struct Light {
    enum class Kind : uint8_t { Directional, Point } kind = Kind::Directional;
    glm::vec3 vector{0.5f, 0.5f, 1.0f}; // directional: toward the light; point: its position
    glm::vec3 color{1.0f};
    float diffuse = 0.8f;  // share of the diffuse term
    float specular = 0.3f; // share of the specular term
};

struct LightSet {
    glm::vec3 ambient{0.1f}; // ambient light colour, times the material's diffuse colour
    std::vector<Light> lights;
};

// The default rig: one white light from up-right-front with the benchmark's
// shares (ambient 0.1, diffuse 0.8, specular 0.3).
LightSet default_lights();

struct ShadeOptions {
    glm::vec4 background{0.0f, 0.0f, 0.0f, 0.0f}; // empty pixels
    bool scalar_reference = false;
    // Objects that are not lit: a pixel of object id i < flat_colours.size()
    // takes flat_colours[i] (RGBA bytes in memory order) as it is, and only
    // the other objects are Phong-shaded. (The region style's leaves are
    // flat paint over shaded bark.) Empty: every object is lit.
    std::span<const uint32_t> flat_colours;
};

// Phong shading of every covered pixel.
void shade_phong(const ClipMesh& mesh, const GBuffer& g, const LightSet& lights, const ShadeOptions& opt,
                 ImageRGBA8& out, ThreadPool& pool);

// rasterize followed by shade_phong, in one pass: each tile is shaded while
// its G-buffer is still in cache, and no frame-sized G-buffer is written or
// read back. The same bytes as the two calls; `out` gets the region's size.
// (Draws of more than limits::kBatchTriangles triangles take the two calls.)
Status render_phong(const ClipMesh& mesh, const DrawOptions& draw, const LightSet& lights,
                    const ShadeOptions& opt, ImageRGBA8& out, ThreadPool& pool);

// render_phong without an image: each tile's G-buffer values (as
// rasterize_tiles gives them) and its Phong colours go to `consumer` while
// they are in cache, so a caller that merges a draw into a frame of its own
// (the blob style's structure and branches, by depth) needs neither a
// G-buffer nor an image of the region. `rgba` holds render_phong's bytes
// (rows `rgba_stride` bytes apart; the background where prim == 0); all
// pointers are null for a tile no triangle touched. The triangles must fit
// one batch (limits::kBatchTriangles), else LimitExceeded.
struct ShadedTile {
    TileView g;
    const uint8_t* rgba = nullptr;
    size_t rgba_stride = 0;
};
struct ShadedTileConsumer {
    virtual ~ShadedTileConsumer() = default;
    // Called once per tile of the region, concurrently for different tiles.
    virtual void consume(const ShadedTile& tile) const = 0;
};
Status render_phong_tiles(const ClipMesh& mesh, const DrawOptions& draw, const LightSet& lights,
                          const ShadeOptions& opt, const ShadedTileConsumer& consumer, ThreadPool& pool);

// Every covered pixel in one colour (for masks and silhouettes).
void shade_flat(const GBuffer& g, glm::vec4 color, const ShadeOptions& opt, ImageRGBA8& out);

// Each object id in a colour of its own (a fixed hash), for looking at ids.
void shade_ids(const GBuffer& g, const ShadeOptions& opt, ImageRGBA8& out);

} // namespace canopy::raster
