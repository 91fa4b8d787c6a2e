// npr/blobs/blob_work: the seam between a blob frame (render_blobs.cpp: the
// structure, the groups in parallel, the composite) and one blob's passes
// (wrap_group.cpp: group render and shrink-wrap; render_blob.cpp: spline,
// height field, wash, mask, detail, billboard), and what each worker keeps
// between blobs and frames (blob_scratch.cpp). Private to npr/blobs, not
// installed: the API is render_blobs.hpp.
#pragma once

#include <chrono>
#include <cstdint>
#include <utility>
#include <vector>

#include "npr/blobs/attach.hpp"
#include "npr/blobs/billboard.hpp"
#include "npr/blobs/blend_mask.hpp"
#include "npr/blobs/blob_shape.hpp"
#include "npr/blobs/bspline.hpp"
#include "npr/blobs/height_field.hpp"
#include "npr/blobs/outline.hpp"
#include "npr/blobs/outline_fit.hpp"
#include "npr/blobs/render_blobs.hpp"
#include "npr/blobs/shrink_wrap.hpp"
#include "npr/common/polygon.hpp"

namespace canopy::npr::blobs::work {

using Clock = std::chrono::steady_clock;
inline double since(Clock::time_point& t) {
    const auto now = Clock::now();
    const double s = std::chrono::duration<double>(now - t).count();
    t = now;
    return s;
}

inline void reshape(raster::ImageRGBA8& im, int w, int h) {
    im.width = w;
    im.height = h;
    im.pixels.resize(size_t(w) * size_t(h) * 4);
}

// Everything one blob needs besides its own buffers.
struct Shared {
    const BlobScene& scene;
    const BlobOptions& opt;
    const raster::Camera& camera;
    const raster::ClipMesh& tree;
    const raster::LightSet& blend;
    OutlineStyle outline;
    glm::vec3 ink_colour;
    raster::WorkBudget* budget = nullptr;
    int pad = 0; // room around a group's box for its outline (the regions' pad)
    // With passes: the tree's mesh in its materials' mean colours, untextured
    // (Fig. 4a shades the group with it); nullptr otherwise.
    const raster::ClipMesh* plain = nullptr;
    int samples = 1; // of the detail, the structure and the attached branches (BlobRenderOptions)
};

// One group's part of a frame, kept from frame to frame (its vectors keep
// their storage).
struct BlobOut {
    bool visible = false;
    Billboard billboard;
    BlobInfo info;
    Status status;
    // The group's own branches up to its outline (attach.hpp): copies of the
    // scene's segments, and which segment each is.
    std::vector<plant::Segment> pieces;
    std::vector<uint32_t> piece_source;
};

// A group drawn alone into `region` and shrink-wrapped, in region pixels.
struct Wrap {
    bool on_screen = false;
    float depth = 1.0f;
    glm::vec2 centre{0.0f};
    float radius = 0.0f;
    ShrinkWrap sw;
    size_t outside = 0; // covered pixels outside the fitted outline (OutlineFit::Leaves)
};

// One worker's buffers, reused from blob to blob and from frame to frame
// (they grow to the largest region the worker meets; equalize makes every
// worker's as large as the largest), so a blob allocates nothing.
struct Scratch {
    raster::GBuffer group, blob; // group: only when GroupKeep::gbuffer
    CoverageMask cov;
    std::vector<uint8_t> inside, need;
    // Multisampled: per pixel, how many samples the outline's polygon covers
    // (0..samples), and whether any does (the pixels the billboard draws).
    std::vector<uint8_t> cover, any;
    std::vector<glm::vec2> shifted; // the polygon moved to a sample's points
    std::vector<uint32_t> prim;
    std::vector<float> ink;
    std::vector<int> span_begin, span_end;
    std::vector<uint32_t> blob_tris;
    raster::ImageRGBA8 abstract, mask, detail; // the mix is made over the detail
    Wrap wrap;
    std::vector<float> shrink;          // shrink_wrap's coordinates
    std::vector<glm::vec2> poly, grown; // the outline; the one room_for_outline measures
    BsplineScratch spline;
    PolygonScratch fill;
    FitScratch fit;
    HeightField hf;
    raster::Mesh blob_mesh;
    std::vector<glm::dvec3> blob_vertices;
    raster::ClipMesh blob_clip;
    raster::DrawScratch draw;
    OutlineScratch outline;
    WashScratch wash;
    PieceScratch pieces;
};

// After a frame, every worker's buffers grown to the largest of their kind
// in any worker (blob_scratch.cpp).
void equalize(std::vector<Scratch>& all, std::vector<size_t>& most);

// What a group render keeps besides sc.cov and the smallest depth.
//  - gbuffer: the whole G-buffer in sc.group (with `barycentrics` for a
//    later shading): for the passes' pictures, and for a group of more
//    triangles than one batch of tiles (raster::limits::kBatchTriangles).
//  - otherwise the render goes tile by tile and keeps no G-buffer (20 bytes
//    a region pixel less, which is most of a blob's memory when one group
//    fills the frame); with `lights` each tile is Phong-shaded at once with
//    `so` into sc.detail (shade_phong's bytes over the G-buffer, so.background
//    must be 0: every covered pixel shaded, 0 elsewhere), and with `prim` the
//    tiles' prims go to sc.prim (the silhouettes need them).
struct GroupKeep {
    bool gbuffer = false;
    bool barycentrics = true;
    const raster::LightSet* lights = nullptr;
    raster::ShadeOptions so;
    bool prim = false;
    // With lights, the detail's samples: more than one and the detail is a
    // multisampled draw of its own (coverage in alpha over nothing), while
    // the coverage, depth and prims stay the one-sample draw's (the shape,
    // as blob_shapes sees it). A grown region's new pixels are charged once
    // per sample.
    int samples = 1;
    // Multisampled with lights: whether the one-sample draw is wanted at all.
    // An in-between (or any frame whose outline and depth are given) without
    // silhouettes reads only the multisampled detail, and skips it (sc.cov
    // then covers nothing and the depth is infinite).
    bool shape = true;
};

// Group render (into sc.cov and what `keep` says) and, with `shrink`, the
// shrink-wrap and the fit (BlobOptions::outline_fit). A fitted outline that
// leaves less than `pad` pixels of the region around it grows the region
// (charging `budget` the new pixels): the group's pixels are moved into the
// bigger buffers (the region already held all of them, so the new pixels
// are empty, as a render there would leave them), the points with them, and
// the fit checks the moved outline.
Status wrap_group(const raster::ClipMesh& tree, const std::vector<uint32_t>& tris, bool closed,
                  raster::Rect& region, int pad, const BlobOptions& opt, bool shrink, const GroupKeep& keep,
                  Scratch& sc, Wrap& w, raster::WorkBudget* budget);

// The region of a planned shape: the group's box and the control points'
// box (interpolated points may leave the group's box), with `pad`.
raster::Rect planned_region(raster::Rect box, const BlobShape& shape, int pad, int fw, int fh);

// Group k's blob into `r` (its storage reused).
void render_blob(const Shared& sh, size_t k, raster::Rect region, const BlobShape* planned, Scratch& sc,
                 BlobStageTimes& times, BlobGroupPasses* passes, BlobOut& r);

// The outline widths for this frame: BlobOptions::outline_reference.
std::pair<float, float> frame_outline_widths(const BlobOptions& o, const raster::Camera& camera);

} // namespace canopy::npr::blobs::work
