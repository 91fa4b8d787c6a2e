// raster/pipeline: the rasterizer's internal stages and the records between
// them. Not part of the public API; rasterizer.hpp is.
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "raster/limits.hpp"
#include "raster/rasterizer.hpp"
#include "raster/samples.hpp"

namespace canopy::raster::detail {

// Outcode bits of a clip-space vertex.
enum : uint32_t {
    kOutNear = 1u << 0,      // z < -w
    kOutFar = 1u << 1,       // z > w
    kOutGuard = 1u << 2,     // beyond the guard band in x or y
    kOutNonFinite = 1u << 3, // NaN or Inf anywhere
    kOutLeft = 1u << 4,      // outside the view in x/y (only for trivial rejection)
    kOutRight = 1u << 5,
    kOutBottom = 1u << 6,
    kOutTop = 1u << 7,
    kNeedsClip = kOutNear | kOutFar | kOutGuard,
};

// One triangle ready to cover pixels: integer edge functions over region
// pixel centres in sub-pixel units, and affine planes (in the edge values)
// of depth, 1/w and the barycentrics divided by w.
struct TriSetup {
    // Edge k (opposite vertex k): E_k = a[k]*X + b[k]*Y + c[k], inside where E_k >= t[k].
    int32_t a[3], b[3];
    int64_t c[3];
    uint8_t t[3];           // 0 on top or left edges, 1 elsewhere: the top-left rule
    uint8_t cutout;         // material has an alpha cutout: needs the texture to decide coverage
    uint8_t simd;           // worth the SIMD kernel: exact in int32 lanes over its box, and not tiny
    int32_t x0, y0, x1, y1; // pixel bounding box, inclusive, clamped to the region
    float inv_area;         // 1 / (2 * area) in sub-pixel^2
    // value = p0 + l1*p1 + l2*p2 with l_k = E_k * inv_area
    float z[3], w[3], u[3], v[3]; // depth, 1/w, b1/w, b2/w
    uint32_t prim;                // triangle + 1 | kBackFaceBit
    uint32_t object;
    uint16_t material;
};

// A tile's working copy of the G-buffer, padded so a SIMD row may run past
// the tile's right edge without leaving the buffer.
inline constexpr int kTileStride = limits::kTileSize + 16;
struct TileBuffer {
    alignas(64) float depth[limits::kTileSize * kTileStride];
    alignas(64) uint32_t id[limits::kTileSize * kTileStride];
    alignas(64) uint32_t prim[limits::kTileSize * kTileStride];
    alignas(64) float b1[limits::kTileSize * kTileStride];
    alignas(64) float b2[limits::kTileSize * kTileStride];
};

// What covering a triangle needs besides its setup (for alpha cutouts).
struct CoverContext {
    const Mesh* mesh;
    int tile_x, tile_y; // tile origin in region pixels
    int width, height;  // pixels of this tile inside the region
    bool bary = true;   // DrawOptions::barycentrics: compute and store b1, b2
};

// The scalar reference: covers one triangle in one tile.
void cover_scalar(const TriSetup& t, const CoverContext& ctx, TileBuffer& tile);
// The SIMD kernel (Highway, dynamic dispatch): same bytes as cover_scalar.
void cover_simd(const TriSetup& t, const CoverContext& ctx, TileBuffer& tile);

// The samples of a multisampled triangle for cover_simd_samples: each one's
// edge constants (the c of a TriSetup at its origin), its box's rows and
// its tile. The TriSetup given beside it holds the rest, with a box whose
// columns hold every sample's.
struct SampleEdges {
    int samples = 0;
    int64_t c[limits::kMaxSamples][3];
    int32_t y0[limits::kMaxSamples], y1[limits::kMaxSamples];
    TileBuffer* tile[limits::kMaxSamples];
};
// cover_simd for every sample of `se` in one call: the same bytes in each
// sample's tile as cover_simd of t with that sample's constants and rows.
// The set-up of the vectors is shared.
void cover_simd_samples(const TriSetup& t, const SampleEdges& se, const CoverContext& ctx);

// Bit x set where a sample of pixel x of the tile row starting at `row`
// (an index into the tiles' planes) holds another triangle than sample 0,
// for x < w <= limits::kTileSize (Highway, dynamic dispatch).
uint64_t differing_samples(const TileBuffer* const* t, int samples, size_t row, int w);

// Whether the int32 lanes of the SIMD kernel can hold every edge value of
// `t` over its bounding box (else the scalar reference covers it), and the box
// is big enough for whole vectors to pay.
bool fits_int32(const TriSetup& t);

// The region pixels a draw may write (inclusive), after the scissor.
struct PixelBox {
    int64_t x0, y0, x1, y1;
};
inline PixelBox writable_box(const DrawOptions& opt, const Rect& region) {
    PixelBox b{0, 0, region.width - 1, region.height - 1};
    if (opt.scissor.width > 0) {
        b.x0 = std::max<int64_t>(b.x0, int64_t(opt.scissor.x) - region.x);
        b.y0 = std::max<int64_t>(b.y0, int64_t(opt.scissor.y) - region.y);
        b.x1 = std::min<int64_t>(b.x1, int64_t(opt.scissor.x) + opt.scissor.width - 1 - region.x);
        b.y1 = std::min<int64_t>(b.y1, int64_t(opt.scissor.y) + opt.scissor.height - 1 - region.y);
    }
    return b;
}

// What transform needs besides the vertices: the view-projection matrix
// (column-major, m[c * 4 + r]), the guard band in clip units, the frame size.
struct TransformParams {
    float m[16];
    float gx, gy;
    int width, height;
};
// The reference: vertices [begin, end) to clip space and snapped screen positions.
void transform_scalar(const TransformParams& tp, const glm::vec3* pos, size_t begin, size_t end,
                      glm::vec4* clip, ClipMesh::Screen* screen);
// The SIMD twin: the same bytes for vertices [0, k), k = the count returned
// (a multiple of the lane count, <= n); the caller does the rest.
size_t transform_simd(const TransformParams& tp, const glm::vec3* pos, size_t n, glm::vec4* clip,
                      ClipMesh::Screen* screen);

// What every triangle of one draw shares, worked out once per draw.
struct DrawContext {
    const ClipMesh* cm = nullptr;
    DrawOptions opt;
    Rect region;
    int64_t ox = 0, oy = 0; // region origin in sub-pixels
    PixelBox wbox{};        // the writable pixels (writable_box)
    bool cutouts = false;   // some material has an alpha cutout (else no triangle needs its texture)
};
// `sample` moves the origin by a sample's offset (raster/samples.hpp): the
// pixel centres of the moved draw are that sample's points.
inline DrawContext make_draw_context(const ClipMesh& cm, const DrawOptions& opt, const Rect& region,
                                     SampleOffset sample = {0, 0}) {
    DrawContext dc;
    dc.cm = &cm;
    dc.opt = opt;
    dc.region = region;
    dc.ox = int64_t(region.x) * limits::kSubpixel + int64_t(sample.x) * (limits::kSubpixel / 16);
    dc.oy = int64_t(region.y) * limits::kSubpixel + int64_t(sample.y) * (limits::kSubpixel / 16);
    dc.wbox = writable_box(opt, region);
    if (!cm.mesh->uvs.empty())
        for (const Material& m : cm.mesh->materials) dc.cutouts |= m.alpha_cutoff > 0.0f && m.texture >= 0;
    return dc;
}

// A tile's list entry: a triangle index, or kClippedEntry | an index into
// the chunk's clipped set-ups. In a multisampled draw a clipped set-up is
// one sample's (its origin is in the set-up), so its entry names the sample
// too: kClippedEntry | sample << kClippedSampleShift | index.
inline constexpr uint32_t kClippedEntry = 0x80000000u;
inline constexpr int kClippedSampleShift = 26;
inline constexpr uint32_t kClippedIndexMask = (1u << kClippedSampleShift) - 1;
static_assert(limits::kMaxSamples <= 1 << (31 - kClippedSampleShift));
// A chunk's clipped pieces, for every sample: at most 10 per triangle (a
// triangle clipped by six planes is a fan of at most 10).
static_assert(uint64_t(limits::kChunkTriangles) * 10 * limits::kMaxSamples <= kClippedIndexMask);
inline int clipped_sample(uint32_t entry) {
    return int((entry & ~kClippedEntry) >> kClippedSampleShift);
}

// Covers a tile's entries in order. An unclipped triangle is set up there
// and then, with the same bytes as setup_unclipped followed by cover_scalar:
// a box at most 4 pixels wide in the tile through the stamp kernel, other
// small boxes by a scalar walk that does the float set-up only once a pixel
// centre is found inside, larger ones through the SIMD kernel (all scalar
// with `scalar_reference`).
void cover_items(const DrawContext& dc, const uint32_t* items, size_t n, const TriSetup* clipped,
                 const CoverContext& ctx, TileBuffer& tile, bool scalar_reference);

// cover_items for a multisampled draw binned once for all its samples
// (dcs[s] is sample s's context, tiles[s] its buffer): each triangle of the
// list is covered at every sample's origin, each clipped set-up only into
// its own sample's buffer. Every buffer gets the bytes cover_items gives it
// from that sample's own list (a triangle there that covers none of the
// sample's points writes nothing).
void cover_items_samples(const DrawContext* dcs, int samples, const uint32_t* items, size_t n,
                         const TriSetup* clipped, const CoverContext& ctx, TileBuffer* const* tiles,
                         bool scalar_reference);

// What emit()'s affine planes need of an unclipped triangle, in emit's
// vertex order (after the swap that makes the area positive).
struct PlaneInputs {
    float z[3], inv_w[3]; // window depth and 1/w of emit's vertices 0, 1, 2
    int o1, o2;           // which original vertex emit's 1 and 2 are (1, 2 or 2, 1)
    int64_t area;         // twice the area in sub-pixel^2, > 0
};
struct Planes {
    float inv_area, z[3], w[3], u[3], v[3];
};
// emit()'s planes with its operations; the unclipped original vertex i
// carries u = 1/w for i = 1, v = 1/w for i = 2.
inline Planes make_planes(const PlaneInputs& p) {
    Planes q;
    const float pu0 = 0.0f, pq0 = 0.0f;
    const float pu1 = p.o1 == 1 ? p.inv_w[1] : 0.0f, pq1 = p.o1 == 2 ? p.inv_w[1] : 0.0f;
    const float pu2 = p.o2 == 1 ? p.inv_w[2] : 0.0f, pq2 = p.o2 == 2 ? p.inv_w[2] : 0.0f;
    q.inv_area = 1.0f / float(p.area);
    q.z[0] = p.z[0];
    q.z[1] = p.z[1] - p.z[0];
    q.z[2] = p.z[2] - p.z[0];
    q.w[0] = p.inv_w[0];
    q.w[1] = p.inv_w[1] - p.inv_w[0];
    q.w[2] = p.inv_w[2] - p.inv_w[0];
    q.u[0] = pu0;
    q.u[1] = pu1 - pu0;
    q.u[2] = pu2 - pu0;
    q.v[0] = pq0;
    q.v[1] = pq1 - pq0;
    q.v[2] = pq2 - pq0;
    return q;
}

// A triangle for the stamp kernel: its box in the tile at most 4 pixels
// wide, every edge value over the box (and 3 pixels beyond) exact in int32.
struct StampSetup {
    int32_t e[3];         // edge values at the centre of the box's first pixel
    int32_t ax[3], by[3]; // their steps one pixel right and one down
    int32_t t[3];         // inside where e >= t (the top-left rule)
    int x, y, w, h;       // the box in tile pixels, w <= 4
    uint32_t prim, object;
    PlaneInputs tri; // the planes, made once a pixel centre is inside
    bool bary;       // CoverContext::bary
};

// Where a triangle goes. Most need no clipping: they are binned by index
// (`direct`, with their pixel box) and set up by the tile that covers them, so
// setup records never travel through memory. The few that are clipped are set
// up at once, into `clipped`, and binned as records.
struct Bin {
    bool direct = false;
    int32_t x0 = 0, y0 = 0, x1 = -1, y1 = -1;      // pixel box of a direct triangle
    uint32_t first_clipped = 0, clipped_count = 0; // its clipped setups otherwise
};
// bin_simd's results for a block of triangles.
struct BinLanes {
    static constexpr size_t kBlock = 256; // triangles per call
    static constexpr size_t kMax = 32;    // more double lanes than any target has
    bool plain[kBlock];                   // all three vertices have outcode 0 (else: ignore the rest)
    bool keep[kBlock];                    // bin_triangle would bin it directly ...
    uint32_t range[kBlock];               // ... with this range of tiles (tile_range), set when kept
};
// Tiles are 2^kTileShift pixels a side.
inline constexpr int kTileShift = 6;
static_assert(1 << kTileShift == limits::kTileSize);
// bin_triangle's decisions for tris[0, k), k = the count returned (a multiple
// of the lane count, <= n <= kBlock), for the triangles that are plain; the
// caller bins the others and the rest with bin_triangle.
size_t bin_simd(const DrawContext& dc, const uint32_t* tris, size_t n, BinLanes& out);

// One chunk's triangles, binned by tile (CSR: the entries of tile t are
// items[offset[t] .. offset[t+1])). An entry is a triangle index, or
// kClippedEntry | an index into `clipped` for a triangle set up already.
struct Chunk {
    std::vector<TriSetup> clipped;
    std::vector<uint32_t> entry, range; // per binned item: its entry, its tile box (tile_box)
    std::vector<uint32_t> offset;
    std::vector<uint32_t> items;
    std::vector<uint32_t> fill; // scratch: where each tile's next item goes
};
// Tiles x0/64 .. x1/64, y0/64 .. y1/64 of a pixel box, 8 bits each:
// x0 | y0 << 8 | x1 << 16 | y1 << 24.
uint32_t tile_box(int x0, int y0, int x1, int y1);
// Bins triangles [begin, end) of the draw (dcs[0].opt's list, or the
// mesh's own order) into `ch`, over a region of tiles_x x (ntiles /
// tiles_x) tiles. With S > 1 samples, dcs[s] is sample s's context and the
// chunk is binned once for all of them (cover_items_samples).
void bin_chunk(const DrawContext* dcs, int S, uint64_t begin, uint64_t end, int tiles_x, uint32_t ntiles,
               Chunk& ch);

// Clips a triangle and appends the set-ups of the pieces.
void bin_clipped(const ClipMesh& cm, uint32_t tri, const DrawOptions& opt, const Rect& region, int64_t ox,
                 int64_t oy, std::vector<TriSetup>& clipped);

// Floor division by the sub-pixel scale (C++20 defines >> on negative values as floor).
inline int64_t floor_sub(int64_t a) {
    return a >> limits::kSubpixelBits;
}

// Whether the triangle covers the centre of a pixel in [x0, x1] x [y0, y1].
inline bool covers_a_centre(int64_t ax, int64_t ay, int64_t bx, int64_t by, int64_t cx, int64_t cy,
                            bool front, int64_t x0, int64_t y0, int64_t x1, int64_t y1) {
    if (front) { // emit() swaps vertices 1 and 2 of a negative area
        std::swap(bx, cx);
        std::swap(by, cy);
    }
    const int64_t vx[3] = {ax, bx, cx}, vy[3] = {ay, by, cy};
    int64_t ea[3], eb[3], ec[3], et[3];
    for (int k = 0; k < 3; ++k) {
        const int i = (k + 1) % 3, j = (k + 2) % 3;
        const int64_t dx = vx[j] - vx[i], dy = vy[j] - vy[i];
        ea[k] = -dy;
        eb[k] = dx;
        ec[k] = dy * vx[i] - dx * vy[i];
        et[k] = ((dy == 0 && dx > 0) || dy < 0) ? 0 : 1;
    }
    for (int64_t y = y0; y <= y1; ++y) {
        const int64_t Y = y * limits::kSubpixel + limits::kSubpixel / 2;
        for (int64_t x = x0; x <= x1; ++x) {
            const int64_t X = x * limits::kSubpixel + limits::kSubpixel / 2;
            bool in = true;
            for (int k = 0; k < 3; ++k) in &= ea[k] * X + eb[k] * Y + ec[k] >= et[k];
            if (in) return true;
        }
    }
    return false;
}

inline Bin bin_triangle(const DrawContext& dc, uint32_t tri, std::vector<TriSetup>& clipped) {
    const ClipMesh& cm = *dc.cm;
    const uint32_t* idx = &cm.mesh->indices[size_t(tri) * 3];
    const ClipMesh::Screen& s0 = cm.screen[idx[0]];
    const ClipMesh::Screen& s1 = cm.screen[idx[1]];
    const ClipMesh::Screen& s2 = cm.screen[idx[2]];
    const uint32_t any = s0.outcode | s1.outcode | s2.outcode;
    Bin bin;
    if (any != 0) {
        const uint32_t all = s0.outcode & s1.outcode & s2.outcode;
        if (any & kOutNonFinite) return bin;
        if (all & (kOutNear | kOutFar | kOutLeft | kOutRight | kOutBottom | kOutTop)) return bin;
        if (any & kNeedsClip) {
            bin.first_clipped = uint32_t(clipped.size());
            bin_clipped(cm, tri, dc.opt, dc.region, dc.ox, dc.oy, clipped);
            bin.clipped_count = uint32_t(clipped.size()) - bin.first_clipped;
            return bin;
        }
    }
    // The same box emit() computes, without the rest of the setup.
    const int64_t x0v = s0.x - dc.ox, x1v = s1.x - dc.ox, x2v = s2.x - dc.ox;
    const int64_t y0v = s0.y - dc.oy, y1v = s1.y - dc.oy, y2v = s2.y - dc.oy;
    const int64_t half = limits::kSubpixel / 2;
    int64_t x0 =
        std::max<int64_t>(floor_sub(std::min({x0v, x1v, x2v}) - half + limits::kSubpixel - 1), dc.wbox.x0);
    int64_t x1 = std::min<int64_t>(floor_sub(std::max({x0v, x1v, x2v}) - half), dc.wbox.x1);
    if (x0 > x1) return bin;
    int64_t y0 =
        std::max<int64_t>(floor_sub(std::min({y0v, y1v, y2v}) - half + limits::kSubpixel - 1), dc.wbox.y0);
    int64_t y1 = std::min<int64_t>(floor_sub(std::max({y0v, y1v, y2v}) - half), dc.wbox.y1);
    if (y0 > y1) return bin;
    const int64_t area = (x1v - x0v) * (y2v - y0v) - (y1v - y0v) * (x2v - x0v);
    if (area == 0) return bin;
    const bool front = area < 0;
    if ((dc.opt.cull == Cull::Back && !front) || (dc.opt.cull == Cull::Front && front)) return bin;
    // A box of a few pixel centres (most triangles of a dense mesh): drop the
    // triangle here if it covers none of them, with emit()'s edge functions
    // and top-left rule. It would write nothing, so nothing changes.
    if ((x1 - x0 + 1) * (y1 - y0 + 1) <= 4 &&
        !covers_a_centre(x0v, y0v, x1v, y1v, x2v, y2v, front, x0, y0, x1, y1))
        return bin;
    bin.direct = true;
    bin.x0 = int32_t(x0);
    bin.y0 = int32_t(y0);
    bin.x1 = int32_t(x1);
    bin.y1 = int32_t(y1);
    return bin;
}

// Sets up a triangle that needs no clipping; false when it covers nothing.
bool setup_unclipped(const ClipMesh& cm, uint32_t tri, const DrawOptions& opt, const Rect& region, int64_t ox,
                     int64_t oy, TriSetup& t);

// Where a draw without a G-buffer sends each tile of its region (tile
// origin and size in region pixels), from the worker that covered it.
struct TileSink {
    virtual ~TileSink() = default;
    // Every triangle is covered: `tile` holds the tile's G-buffer. Its depth
    // and prim are exact everywhere; id, b1 and b2 only where prim != 0 (b1
    // and b2 not at all without DrawOptions::barycentrics). `worker` is the
    // pool worker covering it.
    virtual void covered(const TileBuffer& tile, int x, int y, int w, int h, int worker) const = 0;
    // A multisampled draw (DrawOptions::samples > 1): `samples` buffers, one
    // per sample of the pattern in its order, each what covered() would see
    // of a one-sample draw at that sample's points. Only the sinks that
    // resolve samples (render_phong's) override it; the entry points of the
    // others refuse a multisampled draw before it starts.
    virtual void covered_samples(const TileBuffer* const* tiles, int samples, int x, int y, int w, int h,
                                 int worker) const {
        (void)tiles, (void)samples, (void)x, (void)y, (void)w, (void)h, (void)worker;
    }
    // No triangle touches the tile: every pixel is empty.
    virtual void empty(int x, int y, int w, int h, int worker) const = 0;
};
// A cleared draw of all of opt's triangles, tile by tile into `sink`, which
// sees every tile of the region once. Needs the triangles to fit one batch
// (limits::kBatchTriangles): tiles are not kept between batches.
Status draw_tiles(const ClipMesh& cm, const DrawOptions& opt, const TileSink& sink, ThreadPool& pool);
// A one-sample draw_tiles with the pixel centres moved to `origin`'s point
// of each pixel: what sample k of a multisampled draw is defined to be (the
// tests hold the two together, clipped triangles included).
Status draw_tiles_at(const ClipMesh& cm, const DrawOptions& opt, SampleOffset origin, const TileSink& sink,
                     ThreadPool& pool);

// Texture alpha at uv, bilinear, as the shading pass samples it.
float sample_alpha(const Texture& tex, float u, float v);

} // namespace canopy::raster::detail
