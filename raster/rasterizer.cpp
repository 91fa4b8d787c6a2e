// The rasterizer's driver: transform, then per batch set up and bin by
// fixed-size chunks, then cover tile by tile.
#include "raster/rasterizer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "raster/pipeline.hpp"

namespace canopy::raster {

namespace detail {

ClipMesh::Screen project_vertex(double x, double y, double z, double w, int width, int height) {
    ClipMesh::Screen s;
    double inv = 1.0 / w;
    double sx = (x * inv * 0.5 + 0.5) * double(width);
    double sy = (0.5 - y * inv * 0.5) * double(height);
    double fx = std::floor(sx * limits::kSubpixel + 0.5);
    double fy = std::floor(sy * limits::kSubpixel + 0.5);
    const double lim = double(1 << 30);
    if (!std::isfinite(fx) || !std::isfinite(fy) || std::fabs(fx) > lim || std::fabs(fy) > lim) {
        s.outcode = kOutNonFinite;
        return s;
    }
    s.x = int32_t(fx);
    s.y = int32_t(fy);
    s.z = float(z * inv * 0.5 + 0.5);
    s.inv_w = float(inv);
    return s;
}

} // namespace detail

namespace {

// validate_mesh, with the index scan (the one pass over the whole index
// buffer) split over `pool` when there is one.
Status validate(const Mesh& m, ThreadPool* pool) {
    auto bad = [](std::string what) { return Status(make_error(ErrorKind::InvalidInput, "mesh: " + what)); };
    size_t nv = m.positions.size(), nt = m.triangle_count();
    if (m.indices.size() % 3 != 0) return bad("index count is not a multiple of 3");
    if (nt > limits::kMaxTriangles) return bad("too many triangles");
    if (!m.normals.empty() && m.normals.size() != nv) return bad("normals and positions differ in count");
    if (!m.uvs.empty() && m.uvs.size() != nv) return bad("uvs and positions differ in count");
    if (!m.object_ids.empty() && m.object_ids.size() != nt)
        return bad("object ids and triangles differ in count");
    if (!m.material_ids.empty() && m.material_ids.size() != nt)
        return bad("material ids and triangles differ in count");
    // A plain reduction first (vectorised, by blocks), the culprit only on failure.
    const size_t ni = m.indices.size(), block = size_t(1) << 18;
    const uint32_t nblocks = uint32_t((ni + block - 1) / block);
    // Per worker, not per block: a maximum does not depend on the order, and
    // a fixed array costs no allocation.
    std::array<uint32_t, limits::kMaxThreads> worker_max{};
    const auto scan = [&](uint32_t b, int worker) {
        uint32_t mx = 0;
        for (size_t i = size_t(b) * block, end = std::min(ni, i + block); i < end; ++i)
            mx = std::max(mx, m.indices[i]);
        worker_max[size_t(worker)] = std::max(worker_max[size_t(worker)], mx);
    };
    if (pool)
        pool->run(nblocks, scan);
    else
        for (uint32_t b = 0; b < nblocks; ++b) scan(b, 0);
    uint32_t max_index = 0;
    for (uint32_t mx : worker_max) max_index = std::max(max_index, mx);
    if (ni > 0 && max_index >= nv)
        for (size_t i = 0; i < m.indices.size(); ++i)
            if (m.indices[i] >= nv) return bad("index " + std::to_string(i) + " is out of range");
    size_t nm = std::max<size_t>(m.materials.size(), 1);
    for (uint16_t id : m.material_ids)
        if (id >= nm) return bad("material id " + std::to_string(id) + " is out of range");
    for (const Material& mat : m.materials) {
        if (mat.texture >= int(m.textures.size())) return bad("material texture index is out of range");
        if (mat.texture >= 0) {
            const Texture& t = m.textures[size_t(mat.texture)];
            if (t.width <= 0 || t.height <= 0 || t.rgba.size() != size_t(t.width) * size_t(t.height) * 4)
                return bad("texture size does not match its pixels");
        }
    }
    return {};
}

} // namespace

Status validate_mesh(const Mesh& m) {
    return validate(m, nullptr);
}

namespace detail {

void transform_scalar(const TransformParams& tp, const glm::vec3* pos, size_t begin, size_t end,
                      glm::vec4* clip, ClipMesh::Screen* screen) {
    const float* m = tp.m;
    for (size_t i = begin; i < end; ++i) {
        const glm::vec3 p = pos[i];
        glm::vec4 c;
        // Written out: a fixed order of operations, whatever GLM's build.
        for (int r = 0; r < 4; ++r) c[r] = ((m[r] * p.x + m[4 + r] * p.y) + m[8 + r] * p.z) + m[12 + r];
        clip[i] = c;
        screen[i] = ClipMesh::Screen{};
        uint32_t code = 0;
        if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z) || !std::isfinite(c.w)) {
            screen[i].outcode = kOutNonFinite;
            continue;
        }
        if (c.z < -c.w) code |= kOutNear;
        if (c.z > c.w) code |= kOutFar;
        if (c.x < -c.w) code |= kOutLeft;
        if (c.x > c.w) code |= kOutRight;
        if (c.y < -c.w) code |= kOutBottom;
        if (c.y > c.w) code |= kOutTop;
        if (std::fabs(c.x) > tp.gx * c.w || std::fabs(c.y) > tp.gy * c.w) code |= kOutGuard;
        if (code & kNeedsClip) {
            screen[i].outcode = code;
            continue;
        }
        ClipMesh::Screen s = project_vertex(c.x, c.y, c.z, c.w, tp.width, tp.height);
        s.outcode |= code;
        screen[i] = s;
    }
}

} // namespace detail

ClipMesh transform(const Mesh& mesh, const Camera& camera, ThreadPool& pool) {
    ClipMesh cm;
    transform(mesh, camera, pool, cm);
    return cm;
}

void transform(const Mesh& mesh, const Camera& camera, ThreadPool& pool, ClipMesh& cm) {
    cm.mesh = &mesh;
    cm.camera = camera;
    cm.status = validate(mesh, &pool);
    if (camera.width <= 0 || camera.height <= 0 || camera.width > limits::kMaxTargetSize ||
        camera.height > limits::kMaxTargetSize)
        cm.status = Status(make_error(ErrorKind::LimitExceeded, "camera frame must be 1 to " +
                                                                    std::to_string(limits::kMaxTargetSize) +
                                                                    " pixels on each side"));
    if (!cm.status.ok()) {
        cm.clip.clear();
        cm.screen.clear();
        return;
    }
    const size_t n = mesh.positions.size();
    // Every element is written below: resizing a reused ClipMesh costs nothing.
    cm.clip.resize(n);
    cm.screen.resize(n);
    detail::TransformParams tp;
    const glm::mat4 m = camera.view_proj();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) tp.m[c * 4 + r] = m[c][r];
    tp.gx = 1.0f + 2.0f * float(limits::kGuardBand) / float(camera.width);
    tp.gy = 1.0f + 2.0f * float(limits::kGuardBand) / float(camera.height);
    tp.width = camera.width;
    tp.height = camera.height;
    const uint32_t block = 8192;
    pool.run(uint32_t((n + block - 1) / block), [&](uint32_t b, int) {
        const size_t begin = size_t(b) * block, end = std::min(n, begin + block);
        const size_t done = detail::transform_simd(tp, mesh.positions.data() + begin, end - begin,
                                                   cm.clip.data() + begin, cm.screen.data() + begin);
        detail::transform_scalar(tp, mesh.positions.data(), begin + done, end, cm.clip.data(),
                                 cm.screen.data());
    });
}

using detail::Chunk;

struct DrawScratch::Impl {
    std::vector<std::unique_ptr<detail::TileBuffer>> buffers; // per worker, made when first needed
    std::vector<Chunk> chunks;
    std::vector<uint64_t> part; // estimate_work's per-chunk sums
};

DrawScratch::DrawScratch() : impl(std::make_unique<Impl>()) {}
DrawScratch::~DrawScratch() = default;
DrawScratch::DrawScratch(DrawScratch&&) noexcept = default;
DrawScratch& DrawScratch::operator=(DrawScratch&&) noexcept = default;

void DrawScratch::reserve_like(const DrawScratch& other) {
    if (!impl) impl = std::make_unique<Impl>();
    if (!other.impl || other.impl.get() == impl.get()) return;
    const Impl& o = *other.impl;
    Impl& me = *impl;
    if (me.buffers.size() < o.buffers.size()) me.buffers.resize(o.buffers.size());
    for (size_t i = 0; i < o.buffers.size(); ++i)
        if (o.buffers[i] && !me.buffers[i]) me.buffers[i] = std::make_unique<detail::TileBuffer>();
    if (me.chunks.size() < o.chunks.size()) me.chunks.resize(o.chunks.size());
    for (size_t c = 0; c < o.chunks.size(); ++c) {
        const Chunk& from = o.chunks[c];
        Chunk& to = me.chunks[c];
        to.clipped.reserve(from.clipped.capacity());
        to.entry.reserve(from.entry.capacity());
        to.range.reserve(from.range.capacity());
        to.offset.reserve(from.offset.capacity());
        to.items.reserve(from.items.capacity());
        to.fill.reserve(from.fill.capacity());
    }
    me.part.reserve(o.part.capacity());
}

namespace {

// With `bary` false, b1 and b2 are neither read nor written.
void load_tile(const GBuffer& g, int tx, int ty, int w, int h, bool bary, detail::TileBuffer& t) {
    for (int y = 0; y < h; ++y) {
        size_t src = g.index(tx, ty + y);
        size_t dst = size_t(y) * detail::kTileStride;
        std::copy_n(&g.depth[src], w, &t.depth[dst]);
        std::copy_n(&g.id[src], w, &t.id[dst]);
        std::copy_n(&g.prim[src], w, &t.prim[dst]);
        if (!bary) continue;
        std::copy_n(&g.b1[src], w, &t.b1[dst]);
        std::copy_n(&g.b2[src], w, &t.b2[dst]);
    }
}

void clear_gbuffer_tile(GBuffer& g, int tx, int ty, int w, int h, bool bary) {
    for (int y = 0; y < h; ++y) {
        const size_t i = g.index(tx, ty + y);
        std::fill_n(&g.depth[i], w, std::numeric_limits<float>::infinity());
        std::fill_n(&g.id[i], w, 0u);
        std::fill_n(&g.prim[i], w, 0u);
        if (!bary) continue;
        std::fill_n(&g.b1[i], w, 0.0f);
        std::fill_n(&g.b2[i], w, 0.0f);
    }
}

// Clears depth and prim only: id, b1 and b2 are written together with prim,
// so store_tile(cleared = true) takes them where prim is set and 0 elsewhere.
void clear_tile(int h, detail::TileBuffer& t) {
    const size_t n = size_t(h) * detail::kTileStride;
    std::fill_n(t.depth, n, std::numeric_limits<float>::infinity());
    std::fill_n(t.prim, n, 0u);
}

template <typename T>
void copy_covered(const T* src, const uint32_t* prim, int n, T* dst) {
    for (int i = 0; i < n; ++i) dst[i] = prim[i] != 0 ? src[i] : T(0);
}

void store_tile(const detail::TileBuffer& t, int tx, int ty, int w, int h, bool cleared, bool bary,
                GBuffer& g) {
    for (int y = 0; y < h; ++y) {
        size_t dst = g.index(tx, ty + y);
        size_t src = size_t(y) * detail::kTileStride;
        std::copy_n(&t.depth[src], w, &g.depth[dst]);
        std::copy_n(&t.prim[src], w, &g.prim[dst]);
        if (cleared) {
            copy_covered(&t.id[src], &t.prim[src], w, &g.id[dst]);
            if (!bary) continue;
            copy_covered(&t.b1[src], &t.prim[src], w, &g.b1[dst]);
            copy_covered(&t.b2[src], &t.prim[src], w, &g.b2[dst]);
        } else {
            std::copy_n(&t.id[src], w, &g.id[dst]);
            if (!bary) continue;
            std::copy_n(&t.b1[src], w, &g.b1[dst]);
            std::copy_n(&t.b2[src], w, &g.b2[dst]);
        }
    }
}

} // namespace

// Checks what every draw needs and works out its region (width 0 = the frame).
static Status check_draw(const ClipMesh& cm, const DrawOptions& opt, Rect& region) {
    if (!cm.status.ok()) return cm.status;
    if (cm.mesh == nullptr)
        return make_error(ErrorKind::Internal, "rasterize: no mesh (call transform first)");
    region = opt.region;
    if (region.width == 0) region = {0, 0, cm.camera.width, cm.camera.height};
    if (region.width <= 0 || region.height <= 0 || region.width > limits::kMaxTargetSize ||
        region.height > limits::kMaxTargetSize)
        return make_error(ErrorKind::LimitExceeded, "rasterize: region must be 1 to " +
                                                        std::to_string(limits::kMaxTargetSize) +
                                                        " pixels a side");
    if (!valid_sample_count(opt.samples))
        return make_error(ErrorKind::InvalidInput,
                          "rasterize: samples must be 1, 4, 8 or 16, not " + std::to_string(opt.samples));
    for (uint32_t t : opt.triangles)
        if (t >= cm.mesh->triangle_count())
            return make_error(ErrorKind::InvalidInput,
                              "rasterize: triangle " + std::to_string(t) + " out of range");
    return {};
}

// The pixel work a draw would do, for its budget (raster/work_budget.hpp):
// per triangle its pixel box clipped to the writable pixels, or the whole
// writable box when it needs clipping; nothing for one that is dropped
// (non-finite) or wholly beyond one side of the view. Sums per chunk, in
// chunk order, so the total is the same for any thread count.
static uint64_t estimate_work(const ClipMesh& cm, const DrawOptions& opt, const detail::DrawContext& dc,
                              uint64_t total, ThreadPool& pool, std::vector<uint64_t>& part) {
    const detail::PixelBox& wb = dc.wbox;
    if (wb.x1 < wb.x0 || wb.y1 < wb.y0) return 0;
    const uint64_t whole = uint64_t(wb.x1 - wb.x0 + 1) * uint64_t(wb.y1 - wb.y0 + 1);
    const uint32_t* idx = cm.mesh->indices.data();
    const ClipMesh::Screen* scr = cm.screen.data();
    constexpr uint32_t kOutSides = detail::kOutLeft | detail::kOutRight | detail::kOutBottom |
                                   detail::kOutTop | detail::kOutNear | detail::kOutFar;
    const uint32_t nchunks = uint32_t((total + limits::kChunkTriangles - 1) / limits::kChunkTriangles);
    part.assign(nchunks, 0);
    pool.run(nchunks, [&](uint32_t c, int) {
        uint64_t sum = 0;
        const uint64_t begin = uint64_t(c) * limits::kChunkTriangles;
        const uint64_t end = std::min<uint64_t>(begin + limits::kChunkTriangles, total);
        for (uint64_t k = begin; k < end; ++k) {
            const size_t t = opt.triangles.empty() ? size_t(k) : size_t(opt.triangles[k]);
            const ClipMesh::Screen& a = scr[idx[3 * t]];
            const ClipMesh::Screen& b = scr[idx[3 * t + 1]];
            const ClipMesh::Screen& d = scr[idx[3 * t + 2]];
            const uint32_t any = a.outcode | b.outcode | d.outcode;
            if ((any & detail::kOutNonFinite) || (a.outcode & b.outcode & d.outcode & kOutSides)) continue;
            if (any & detail::kNeedsClip) {
                sum += whole;
                continue;
            }
            const int64_t x0 = std::max<int64_t>(detail::floor_sub(std::min({a.x, b.x, d.x}) - dc.ox), wb.x0);
            const int64_t y0 = std::max<int64_t>(detail::floor_sub(std::min({a.y, b.y, d.y}) - dc.oy), wb.y0);
            const int64_t x1 = std::min<int64_t>(detail::floor_sub(std::max({a.x, b.x, d.x}) - dc.ox), wb.x1);
            const int64_t y1 = std::min<int64_t>(detail::floor_sub(std::max({a.y, b.y, d.y}) - dc.oy), wb.y1);
            if (x1 >= x0 && y1 >= y0) sum += uint64_t(x1 - x0 + 1) * uint64_t(y1 - y0 + 1);
        }
        part[c] = sum;
    });
    uint64_t sum = 0;
    for (uint64_t p : part) sum += p;
    return sum;
}

// Draws into `out` (cleared first if `clear`), or, when `sink` is given, into
// no G-buffer at all: each tile goes to the sink once covered (a cleared draw
// of a single batch only).
static Status draw(const ClipMesh& cm, const DrawOptions& opt, GBuffer* out, ThreadPool& pool, bool clear,
                   const detail::TileSink* sink, SampleOffset shift = {0, 0}) {
    Rect region;
    if (Status s = check_draw(cm, opt, region); !s) return s;
    if (out && (out->width != region.width || out->height != region.height))
        return make_error(ErrorKind::Internal, "rasterize_into: G-buffer size differs from the region");
    if (out) {
        out->origin_x = region.x;
        out->origin_y = region.y;
    }
    const Mesh& mesh = *cm.mesh;
    const uint64_t total = opt.triangles.empty() ? mesh.triangle_count() : opt.triangles.size();
    if (sink && total > limits::kBatchTriangles)
        return make_error(ErrorKind::Internal, "draw_tiles: more triangles than one batch");
    // Multisampled: each sample is the one-sample draw with the origin moved
    // by the sample's offset (make_draw_context), covered into its own tile
    // buffer. The triangles are binned once for all samples (bin_samples)
    // and covered at every origin from one fetch (cover_items_samples); the
    // sink gets a tile's samples together.
    const int S = opt.samples;
    if (S > 1 && !sink)
        return make_error(ErrorKind::InvalidInput,
                          "rasterize: a multisampled draw goes to tiles (render_phong), not a G-buffer");
    const std::span<const SampleOffset> pattern = sample_pattern(S);

    const int tiles_x = (region.width + limits::kTileSize - 1) / limits::kTileSize;
    const int tiles_y = (region.height + limits::kTileSize - 1) / limits::kTileSize;
    const uint32_t ntiles = uint32_t(tiles_x * tiles_y);
    std::optional<DrawScratch> own;
    DrawScratch::Impl& scratch = *(opt.scratch ? opt.scratch : &own.emplace())->impl;
    auto& buffers = scratch.buffers;
    if (buffers.size() < size_t(pool.size()) * size_t(S)) buffers.resize(size_t(pool.size()) * size_t(S));
    // Every worker's, now: which worker covers a tile varies from draw to
    // draw, so a buffer made on first use would make a kept scratch allocate
    // again in a later frame.
    if (total > 0)
        for (auto& b : buffers)
            if (!b) b = std::make_unique<detail::TileBuffer>();
    auto& chunks = scratch.chunks;
    const detail::DrawContext dc = detail::make_draw_context(cm, opt, region, shift);
    std::array<detail::DrawContext, limits::kMaxSamples> dcs;
    for (int k = 0; k < S; ++k)
        dcs[size_t(k)] = detail::make_draw_context(cm, opt, region, pattern[size_t(k)]);
    if (opt.budget)
        if (Status s =
                charge(opt.budget, estimate_work(cm, opt, dc, total, pool, scratch.part) * uint64_t(S));
            !s)
            return s;

    if (clear && total == 0 && out) {
        out->clear();
        return {};
    }
    // The loop runs once for an empty draw too, so a sink sees every tile.
    for (uint64_t base = 0; base < total || (base == 0 && sink); base += limits::kBatchTriangles) {
        const bool first = base == 0;
        const uint64_t count = std::min<uint64_t>(limits::kBatchTriangles, total - base);
        const uint32_t nchunks = uint32_t((count + limits::kChunkTriangles - 1) / limits::kChunkTriangles);
        if (chunks.size() < nchunks) chunks.resize(nchunks);
        pool.run(nchunks, [&](uint32_t c, int) {
            const uint64_t begin = base + uint64_t(c) * limits::kChunkTriangles;
            const uint64_t end = std::min<uint64_t>(begin + limits::kChunkTriangles, base + count);
            detail::bin_chunk(S > 1 ? dcs.data() : &dc, S, begin, end, tiles_x, ntiles, chunks[c]);
        });
        pool.run(ntiles, [&](uint32_t t, int worker) {
            bool any = false;
            for (uint32_t c = 0; c < nchunks && !any; ++c)
                any = chunks[c].offset[t + 1] > chunks[c].offset[t];
            // A cleared buffer's untouched tile must still be cleared, once.
            if (!any && !(clear && first)) return;
            if (!any) { // cleared and nothing to draw: straight into the G-buffer
                const int tx = int(t % uint32_t(tiles_x)) * limits::kTileSize;
                const int ty = int(t / uint32_t(tiles_x)) * limits::kTileSize;
                const int w = std::min(limits::kTileSize, region.width - tx);
                const int h = std::min(limits::kTileSize, region.height - ty);
                if (sink)
                    sink->empty(tx, ty, w, h, worker);
                else
                    clear_gbuffer_tile(*out, tx, ty, w, h, opt.barycentrics);
                return;
            }
            detail::CoverContext ctx;
            ctx.mesh = &mesh;
            ctx.tile_x = int(t % uint32_t(tiles_x)) * limits::kTileSize;
            ctx.tile_y = int(t / uint32_t(tiles_x)) * limits::kTileSize;
            ctx.width = std::min(limits::kTileSize, region.width - ctx.tile_x);
            ctx.height = std::min(limits::kTileSize, region.height - ctx.tile_y);
            ctx.bary = opt.barycentrics;
            std::array<detail::TileBuffer*, limits::kMaxSamples> bufs{};
            for (int k = 0; k < S; ++k) {
                detail::TileBuffer& buf = *buffers[size_t(worker) * size_t(S) + size_t(k)];
                bufs[size_t(k)] = &buf;
                if (clear && first)
                    clear_tile(ctx.height, buf);
                else
                    load_tile(*out, ctx.tile_x, ctx.tile_y, ctx.width, ctx.height, ctx.bary, buf);
            }
            for (uint32_t c = 0; c < nchunks; ++c) {
                const Chunk& ch = chunks[c];
                const uint32_t k0 = ch.offset[t], k1 = ch.offset[t + 1];
                if (k1 == k0) continue;
                if (S > 1)
                    detail::cover_items_samples(dcs.data(), S, ch.items.data() + k0, k1 - k0,
                                                ch.clipped.data(), ctx, bufs.data(), opt.scalar_reference);
                else
                    detail::cover_items(dc, ch.items.data() + k0, k1 - k0, ch.clipped.data(), ctx, *bufs[0],
                                        opt.scalar_reference);
            }
            const detail::TileBuffer& buf0 = *bufs[0];
            if (sink && S > 1)
                sink->covered_samples(bufs.data(), S, ctx.tile_x, ctx.tile_y, ctx.width, ctx.height, worker);
            else if (sink)
                sink->covered(buf0, ctx.tile_x, ctx.tile_y, ctx.width, ctx.height, worker);
            else
                store_tile(buf0, ctx.tile_x, ctx.tile_y, ctx.width, ctx.height, clear && first, ctx.bary,
                           *out);
        });
    }
    return {};
}

Status rasterize(const ClipMesh& cm, const DrawOptions& opt, GBuffer& out, ThreadPool& pool) {
    Rect region;
    if (Status s = check_draw(cm, opt, region); !s) return s;
    out.reshape(region.width, region.height);
    return draw(cm, opt, &out, pool, true, nullptr);
}

Status rasterize_into(const ClipMesh& cm, const DrawOptions& opt, GBuffer& out, ThreadPool& pool) {
    return draw(cm, opt, &out, pool, false, nullptr);
}

namespace detail {

Status draw_tiles(const ClipMesh& cm, const DrawOptions& opt, const TileSink& sink, ThreadPool& pool) {
    return draw(cm, opt, nullptr, pool, true, &sink);
}

Status draw_tiles_at(const ClipMesh& cm, const DrawOptions& opt, SampleOffset origin, const TileSink& sink,
                     ThreadPool& pool) {
    if (opt.samples != 1)
        return make_error(ErrorKind::InvalidInput, "draw_tiles_at: one sample per pixel only");
    return draw(cm, opt, nullptr, pool, true, &sink, origin);
}

} // namespace detail

namespace {

// rasterize_tiles' adapter from the internal tile buffer to the public view.
struct ConsumerSink final : detail::TileSink {
    const TileConsumer* consumer = nullptr;
    bool bary = true;
    void covered(const detail::TileBuffer& t, int x, int y, int w, int h, int worker) const override {
        TileView v;
        v.x = x;
        v.y = y;
        v.width = w;
        v.height = h;
        v.stride = detail::kTileStride;
        v.depth = t.depth;
        v.id = t.id;
        v.prim = t.prim;
        if (bary) {
            v.b1 = t.b1;
            v.b2 = t.b2;
        }
        v.worker = worker;
        consumer->consume(v);
    }
    void covered_samples(const detail::TileBuffer* const* t, int samples, int x, int y, int w, int h,
                         int worker) const override {
        std::array<TileView, limits::kMaxSamples> views;
        for (int k = 0; k < samples; ++k) {
            TileView& v = views[size_t(k)];
            v.x = x;
            v.y = y;
            v.width = w;
            v.height = h;
            v.stride = detail::kTileStride;
            v.depth = t[k]->depth;
            v.id = t[k]->id;
            v.prim = t[k]->prim;
            if (bary) {
                v.b1 = t[k]->b1;
                v.b2 = t[k]->b2;
            }
            v.worker = worker;
        }
        consumer->consume_samples(std::span<const TileView>(views.data(), size_t(samples)));
    }
    void empty(int x, int y, int w, int h, int worker) const override {
        TileView v;
        v.x = x;
        v.y = y;
        v.width = w;
        v.height = h;
        v.worker = worker;
        consumer->consume(v);
    }
};

} // namespace

Status rasterize_tiles(const ClipMesh& cm, const DrawOptions& opt, const TileConsumer& consumer,
                       ThreadPool& pool) {
    const uint64_t total =
        opt.triangles.empty() && cm.mesh ? cm.mesh->triangle_count() : opt.triangles.size();
    if (opt.samples != 1 && !consumer.takes_samples())
        return make_error(ErrorKind::InvalidInput,
                          "rasterize_tiles: this consumer takes one sample per pixel, not " +
                              std::to_string(opt.samples));
    if (total > limits::kBatchTriangles)
        return make_error(ErrorKind::LimitExceeded, "rasterize_tiles: " + std::to_string(total) +
                                                        " triangles, more than one batch (" +
                                                        std::to_string(limits::kBatchTriangles) + ")");
    ConsumerSink sink;
    sink.consumer = &consumer;
    sink.bary = opt.barycentrics;
    return detail::draw_tiles(cm, opt, sink, pool);
}

} // namespace canopy::raster
