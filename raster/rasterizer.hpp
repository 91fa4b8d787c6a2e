// raster/rasterizer: triangles in, a G-buffer out, bit-exactly.
//
// The pipeline: transform (vertex positions to clip space, once per camera)
// -> clip (near and far planes; x/y only beyond a guard band) -> snap to 24.8
// fixed point -> set up integer edge functions -> bin into 64x64 tiles in
// submission order -> per tile, cover pixels with the top-left rule and a
// strict less-than float depth test.
//
// What it promises: a pixel is covered by a triangle iff its centre is
// inside by exact integer arithmetic; an edge shared by two triangles covers
// each pixel on it exactly once; triangles with NaN or infinite coordinates
// are dropped; the bytes never depend on the thread count or SIMD target.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/status.hpp"
#include "raster/camera.hpp"
#include "raster/gbuffer.hpp"
#include "raster/mesh.hpp"
#include "raster/thread_pool.hpp"
#include "raster/work_budget.hpp"

namespace canopy::raster {

enum class Cull : uint8_t { None, Back, Front };

// A mesh seen through one camera: clip-space positions, computed once and
// reused by every draw (the NPR styles draw each leaf group separately).
struct ClipMesh {
    const Mesh* mesh = nullptr;
    Camera camera;
    std::vector<glm::vec4> clip; // per vertex, clip space
    // Per vertex, ready for setup when the vertex needs no clipping
    // (outcode 0): frame position in 24.8 fixed point, window depth, 1/w.
    struct Screen {
        int32_t x = 0, y = 0;
        float z = 0.0f, inv_w = 0.0f;
        uint32_t outcode = 0;
    };
    std::vector<Screen> screen;
    Status status; // why the mesh cannot be drawn (bad index, wrong sizes), if so
};

// Checks that every index and per-triangle array of `mesh` is in range, so
// drawing it can never read out of bounds.
Status validate_mesh(const Mesh& mesh);

ClipMesh transform(const Mesh& mesh, const Camera& camera, ThreadPool& pool);
// The same into `out`, reusing its buffers (an application drawing frame
// after frame keeps one ClipMesh and pays no allocation).
void transform(const Mesh& mesh, const Camera& camera, ThreadPool& pool, ClipMesh& out);

struct Rect {
    int x = 0, y = 0, width = 0, height = 0;
};

// The memory a draw works in (bins per chunk of triangles, one tile buffer
// per worker). A draw without one allocates its own and frees it; an
// application drawing frame after frame keeps one and, once it has grown
// to the largest draw, pays no allocation. Thread safety: one draw at a
// time per scratch. Movable, not copyable.
class DrawScratch {
  public:
    DrawScratch();
    ~DrawScratch();
    DrawScratch(DrawScratch&&) noexcept;
    DrawScratch& operator=(DrawScratch&&) noexcept;
    // Grows this scratch to hold at least what `other` holds (its bins and
    // tile buffers), so that a draw `other` made without allocating, this one
    // makes without allocating too: for workers that each keep a scratch and
    // take draws in an order that varies from frame to frame.
    void reserve_like(const DrawScratch& other);
    struct Impl;
    std::unique_ptr<Impl> impl;
};

struct DrawOptions {
    Cull cull = Cull::None;
    // Frame pixels the G-buffer covers; width 0 = the whole frame. Drawing a
    // sub-rectangle gives exactly the pixels a whole-frame draw gives there.
    Rect region;
    // Frame pixels that may be written; width 0 = no scissor. Pixels of the
    // region outside it keep what the buffer held (cleared, for rasterize).
    Rect scissor;
    // Draw only these triangles (indices into the mesh), in this order; empty = all.
    std::span<const uint32_t> triangles;
    // Use the scalar reference instead of the SIMD kernels (for tests).
    bool scalar_reference = false;
    // Charged with the draw's pixel work before any pixel is covered; the draw
    // fails with LimitExceeded past its limit (raster/work_budget.hpp). nullptr = unbounded.
    WorkBudget* budget = nullptr;
    // Compute and store the barycentrics (GBuffer::b1, b2). A pass that needs
    // only depth, ids and triangles (the colour-region style) turns them off
    // and skips two divisions and two stores per pixel: depth, id and prim
    // are the same bytes either way; b1 and b2 are then not written at all.
    bool barycentrics = true;
    // Where the draw keeps its bins and tile buffers; nullptr = its own, freed after.
    DrawScratch* scratch = nullptr;
    // Samples per pixel: 1, 4, 8 or 16 (raster/samples.hpp). More than one
    // only for the draws that resolve as they go (render_phong); rasterize
    // into a G-buffer refuses them.
    int samples = 1;
};

// Clears `out` to the region's size and draws into it.
Status rasterize(const ClipMesh& mesh, const DrawOptions& options, GBuffer& out, ThreadPool& pool);

// Draws into `out` as it is (depth test against what is there), e.g. to
// draw several subsets into one buffer. `out` must already have the region's size.
Status rasterize_into(const ClipMesh& mesh, const DrawOptions& options, GBuffer& out, ThreadPool& pool);

// One tile of a draw that keeps no G-buffer (rasterize_tiles), in region
// pixels, rows `stride` elements apart. `prim` is exact everywhere (0 =
// empty); `id`, and `b1`/`b2` with DrawOptions::barycentrics, only where
// prim != 0. All pointers are null for a tile no triangle touched (every
// pixel empty). `worker` is the pool worker (0 .. pool.size() - 1) that
// covered it, for per-worker accumulators.
struct TileView {
    int x = 0, y = 0, width = 0, height = 0;
    size_t stride = 0;
    const float* depth = nullptr;
    const uint32_t* id = nullptr;
    const uint32_t* prim = nullptr;
    const float* b1 = nullptr;
    const float* b2 = nullptr;
    int worker = 0;
};
struct TileConsumer {
    virtual ~TileConsumer() = default;
    // Called once per tile of the region, concurrently for different tiles.
    // In a multisampled draw, only for a tile no triangle touched.
    virtual void consume(const TileView& tile) const = 0;
    // A consumer that resolves samples itself says so; rasterize_tiles
    // refuses a multisampled draw (DrawOptions::samples > 1) to any other.
    virtual bool takes_samples() const { return false; }
    // A multisampled draw's covered tile: one view per sample of the pattern
    // (raster/samples.hpp), in its order, each what consume() would see of a
    // one-sample draw at that sample's points.
    virtual void consume_samples(std::span<const TileView> samples) const { (void)samples; }
};
// A cleared draw whose tiles go to `consumer` while they are in cache,
// instead of into a G-buffer that a second pass then reads back: the same
// values rasterize() would store there. The triangles must fit one batch
// (limits::kBatchTriangles), else LimitExceeded (use rasterize).
Status rasterize_tiles(const ClipMesh& mesh, const DrawOptions& options, const TileConsumer& consumer,
                       ThreadPool& pool);

} // namespace canopy::raster
