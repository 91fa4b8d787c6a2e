// npr/blobs/composite: the billboards and the structure branches into one
// frame (Dudley & Grimm §4.2.2: the painter's algorithm; "the depth of the
// blob is determined from the minimum depth value of any leaf in the blob").
//
// Billboards are screen-aligned, so they are drawn back to front (larger
// depth first; equal depths by smaller id first), each pixel "over" what is
// there, but only where the billboard's depth is less than the z-buffered
// structure's at that pixel: a branch in front of a blob hides it, a blob in
// front of a branch covers it. Rows are split among threads; every pixel
// sees the billboards in the same order, so the bytes never depend on the
// thread count.
#pragma once

#include <span>
#include <vector>

#include "core/status.hpp"
#include "npr/blobs/billboard.hpp"
#include "raster/gbuffer.hpp"
#include "raster/rasterizer.hpp"
#include "raster/shade.hpp"
#include "raster/thread_pool.hpp"

namespace canopy::npr::blobs {

std::vector<size_t> painter_order(std::span<const Billboard> billboards);
// The same into `order`, its storage reused.
void painter_order(std::span<const Billboard> billboards, std::vector<size_t>& order);

// What draw_structure works in besides `g` and the frame, kept by a caller
// drawing frame after frame so that it allocates nothing.
struct StructureScratch {
    std::vector<uint8_t> row; // one background row
    raster::ImageRGBA8 part;  // past one batch of triangles: the structure's box, shaded
    raster::DrawScratch draw;
};

// A multisampled frame's structure and attached branches as a layer of its
// own: `image` (straight alpha, the samples' coverage; transparent where
// nothing is drawn) covers `rect` of the frame. Its depth (the nearest of
// each pixel's covered samples) is the structure G-buffer's.
struct StructureLayer {
    raster::ImageRGBA8 image;
    raster::Rect rect{};
};

// The frame before the billboards: `background` everywhere, the structure
// triangles z-buffered (only their screen box `region`; width 0 = none) and
// Phong-shaded under `lights` over it. With samples > 1 the structure goes
// to `layer` instead (multisampled, over nothing) and `g` gets the nearest
// covered sample's depth per pixel; the frame is the background alone. `g` keeps the structure's depth over
// the region and nothing else (id, prim and barycentrics left empty): all
// the billboards' depth test needs, at a fifth of a G-buffer's memory.
// The frame's storage is reused.
Status draw_structure(const raster::ClipMesh& tree, std::span<const uint32_t> triangles, raster::Rect region,
                      const raster::LightSet& lights, glm::vec4 background, bool scalar_reference,
                      raster::GBuffer& g, raster::ImageRGBA8& frame, raster::ThreadPool& pool,
                      raster::WorkBudget* budget = nullptr, StructureScratch* scratch = nullptr,
                      int samples = 1, StructureLayer* layer = nullptr);

// A multisampled Phong draw of `d`'s region over nothing (its coverage in
// alpha) into `out`, sized in its own storage; more than one batch of
// triangles is refused, naming `what`.
Status render_over_nothing(const raster::ClipMesh& cm, const raster::DrawOptions& d,
                           const raster::LightSet& lights, const raster::ShadeOptions& so, const char* what,
                           raster::ImageRGBA8& out, raster::ThreadPool& pool);

// A multisampled draw's depth per pixel into `g` (its region's size, every
// pixel written): the nearest of the pixel's covered samples, +inf where
// none is.
Status nearest_sample_depth(const raster::ClipMesh& cm, const raster::DrawOptions& d, raster::GBuffer& g,
                            raster::ThreadPool& pool);

// frame: the structure already shaded over the background; structure: its
// G-buffer, anywhere in the frame (origin_x/y); pixels outside it have no
// structure (nullptr = none at all).
//
// With a `layer` (a multisampled frame), `frame` holds the background alone
// and the structure is laid per pixel in its place in the painter's order:
// the billboards it hides there first (as far as its coverage lets them
// show), then the layer over them, then the billboards in front of it. For a
// pixel the layer covers fully this is the frame without a layer.
void composite(std::span<const Billboard> billboards, std::span<const size_t> order,
               const raster::GBuffer* structure, raster::ImageRGBA8& frame, raster::ThreadPool& pool,
               const StructureLayer* layer = nullptr);

// Who owns each pixel of a composited frame, for flicker metrics: the two
// largest contributions (owner id and share of the pixel's colour, in
// painter's order each layer taking alpha and scaling what is under it by
// 1 - alpha) and the depth of the largest. Owner 0 = nothing (background),
// kStructureOwner = the structure branches.
inline constexpr uint32_t kStructureOwner = 0xffffffffu;
struct CompositeTrace {
    int width = 0, height = 0;
    std::vector<uint32_t> owner[2];
    std::vector<float> share[2];
    std::vector<float>
        depth; // window depth of owner[0] (a blob's centre, the structure's pixel); +inf for none
};

void trace_composite(std::span<const Billboard> billboards, std::span<const size_t> order,
                     const raster::GBuffer* structure, int width, int height, CompositeTrace& trace,
                     raster::ThreadPool& pool);

} // namespace canopy::npr::blobs
