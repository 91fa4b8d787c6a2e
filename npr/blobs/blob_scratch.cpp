// What each worker of a blob frame keeps between blobs and frames
// (npr/blobs/blob_work.hpp): every buffer of its Scratch, visited in a fixed
// order, so that after a frame all workers hold as much as any needed.
#include <algorithm>
#include <vector>

#include "npr/blobs/blob_work.hpp"

namespace canopy::npr::blobs::work {
namespace {

// Every buffer of a worker's scratch with its slot, in a fixed order.
template <class F>
void each_buffer(Scratch& s, F&& f) {
    int slot = 0;
    auto v = [&](auto& vec) { f(slot++, vec); };
    auto gbuffer = [&](raster::GBuffer& g) {
        v(g.depth);
        v(g.id);
        v(g.prim);
        v(g.b1);
        v(g.b2);
    };
    gbuffer(s.group);
    gbuffer(s.blob);
    v(s.cov.covered);
    v(s.inside);
    v(s.need);
    v(s.cover);
    v(s.any);
    v(s.shifted);
    v(s.prim);
    v(s.ink);
    v(s.span_begin);
    v(s.span_end);
    v(s.blob_tris);
    for (raster::ImageRGBA8* im : {&s.abstract, &s.mask, &s.detail}) v(im->pixels);
    v(s.wrap.sw.points);
    v(s.wrap.sw.steps);
    v(s.wrap.sw.landed);
    v(s.shrink);
    v(s.poly);
    v(s.grown);
    for (BsplineScratch* b : {&s.spline, &s.fit.spline}) {
        v(b->weights);
        v(b->xs);
        v(b->ys);
        v(b->ox);
        v(b->oy);
    }
    for (PolygonScratch* p : {&s.fill, &s.fit.fill}) {
        v(p->start);
        v(p->fill);
        v(p->xs);
    }
    v(s.fit.dir);
    v(s.fit.rel);
    v(s.fit.push);
    v(s.fit.poly);
    v(s.fit.start);
    v(s.fit.segs);
    v(s.fit.lo);
    v(s.fit.len);
    v(s.fit.at);
    v(s.hf.h);
    v(s.blob_mesh.positions);
    v(s.blob_mesh.normals);
    v(s.blob_mesh.uvs);
    v(s.blob_mesh.indices);
    v(s.blob_mesh.object_ids);
    v(s.blob_mesh.material_ids);
    v(s.blob_mesh.materials);
    v(s.blob_vertices);
    v(s.blob_clip.clip);
    v(s.blob_clip.screen);
    v(s.outline.inside);
    v(s.outline.widths);
    v(s.outline.edge);
    v(s.wash.scene.lights);
    v(s.wash.blend.lights);
    v(s.wash.floats);
    v(s.wash.bytes);
    v(s.wash.where);
    v(s.pieces.cut);
    v(s.pieces.up);
    v(s.pieces.reach);
    v(s.pieces.full);
}

} // namespace

// Which worker draws which group varies from frame to frame, so after a
// frame every buffer is grown to the largest of its slot in any worker: a
// frame drawn again then needs no more than every worker holds.
void equalize(std::vector<Scratch>& all, std::vector<size_t>& most) {
    most.clear();
    for (Scratch& s : all)
        each_buffer(s, [&](int slot, auto& v) {
            if (most.size() <= size_t(slot)) most.resize(size_t(slot) + 1, 0);
            most[size_t(slot)] = std::max(most[size_t(slot)], v.capacity());
        });
    for (Scratch& s : all) each_buffer(s, [&](int slot, auto& v) { v.reserve(most[size_t(slot)]); });
    for (Scratch& a : all)
        for (const Scratch& b : all) a.draw.reserve_like(b.draw);
}

} // namespace canopy::npr::blobs::work
