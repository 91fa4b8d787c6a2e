// One blob's passes (Dudley & Grimm §4.2, Fig. 4 a-h) for render_blobs.cpp:
// the group drawn alone and shrink-wrapped (wrap_group.cpp), its outline,
// blob mesh, wash, mask and detail, mixed and clipped into its billboard
// (npr/blobs/blob_work.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "npr/blobs/attach.hpp"
#include "npr/blobs/blob_work.hpp"
#include "npr/blobs/detail.hpp"
#include "npr/blobs/grow_plane.hpp"
#include "npr/blobs/limits.hpp"
#include "npr/common/draw.hpp"
#include "raster/limits.hpp"
#include "raster/samples.hpp"
#include "raster/shade.hpp"

namespace canopy::npr::blobs::work {
namespace {

// 0 .. triangle count - 1 of the mesh, in `buf`.
const std::vector<uint32_t>& blob_triangles(const raster::Mesh& m, std::vector<uint32_t>& buf) {
    buf.resize(m.triangle_count());
    for (size_t t = 0; t < buf.size(); ++t) buf[t] = uint32_t(t);
    return buf;
}

void side_view(const raster::Mesh& blob, const raster::Camera& cam, int w, int h, raster::ImageRGBA8& out) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& p : blob.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const glm::vec3 c = (lo + hi) * 0.5f;
    const float r = glm::length(hi - lo) * 0.5f + 1e-6f;
    const glm::mat3 rot = glm::transpose(glm::mat3(cam.view));
    const glm::vec3 right = rot[0], up = rot[1];
    raster::Camera side = raster::look_at_ortho(c + right * (3.0f * r), c, up, r * 1.1f, w, h, r, 5.0f * r);
    raster::ThreadPool one(1);
    raster::Mesh m = blob;
    m.materials[0].diffuse = glm::vec3(0.75f);
    raster::ClipMesh cm = raster::transform(m, side, one);
    raster::GBuffer g;
    if (!raster::rasterize(cm, {}, g, one)) return;
    raster::ShadeOptions so;
    so.background = glm::vec4(1.0f);
    raster::LightSet ls;
    ls.ambient = glm::vec3(0.25f);
    raster::Light l;
    l.vector = right + up * 0.5f;
    l.diffuse = 0.75f;
    l.specular = 0.0f;
    ls.lights.push_back(l);
    raster::shade_phong(cm, g, ls, so, out, one);
}

} // namespace

// The region of a planned shape: the group's box and the control points'
// box (interpolated points may leave the group's box), with `pad`.
raster::Rect planned_region(raster::Rect box, const BlobShape& shape, int pad, int fw, int fh) {
    float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
    for (const glm::vec2& p : shape.points) {
        x0 = std::min(x0, p.x);
        y0 = std::min(y0, p.y);
        x1 = std::max(x1, p.x);
        y1 = std::max(y1, p.y);
    }
    if (!(x1 >= x0)) return box;
    int bx0 = std::max(0, int(std::floor(std::max(x0, -1e6f))) - pad);
    int by0 = std::max(0, int(std::floor(std::max(y0, -1e6f))) - pad);
    int bx1 = std::min(fw, int(std::ceil(std::min(x1, 1e6f))) + pad + 1);
    int by1 = std::min(fh, int(std::ceil(std::min(y1, 1e6f))) + pad + 1);
    if (box.width > 0) {
        bx0 = std::min(bx0, box.x);
        by0 = std::min(by0, box.y);
        bx1 = std::max(bx1, box.x + box.width);
        by1 = std::max(by1, box.y + box.height);
    }
    if (bx1 <= bx0 || by1 <= by0) return raster::Rect{};
    return raster::Rect{bx0, by0, bx1 - bx0, by1 - by0};
}

// Group k's blob into `r` (its storage reused).
void render_blob(const Shared& sh, size_t k, raster::Rect region, const BlobShape* planned, Scratch& sc,
                 BlobStageTimes& times, BlobGroupPasses* passes, BlobOut& r) {
    r.visible = false;
    r.status = {};
    r.billboard.fade_under.clear();
    r.info.control_points.clear();
    r.info.missed_points = 0;
    r.info.outside_pixels = 0;
    r.pieces.clear();
    r.piece_source.clear();
    raster::ThreadPool one(1);
    auto t = Clock::now();
    const plant::LeafGroup& group = sh.scene.grouping.groups[sh.scene.leafy[k]];
    const std::vector<uint32_t>& tris = sh.scene.triangles[k];
    if (planned && !planned->visible) return;
    if (region.width <= 0) return;
    raster::GBuffer& g = sc.group;
    Wrap& w = sc.wrap;
    // With passes to keep, the group's G-buffer, the blob's, the wash and the
    // mask are kept whole (and for a group of more than one batch of tiles,
    // the group's); otherwise the detail is shaded as the group is drawn and
    // the wash and mask are made tile by tile, mixed at once (below).
    const bool all = passes != nullptr;
    const bool lean = !all && tris.size() <= raster::limits::kBatchTriangles;
    raster::ShadeOptions so;
    so.scalar_reference = sh.opt.scalar_reference;
    so.background = glm::vec4(0.0f);
    GroupKeep keep;
    keep.gbuffer = !lean;
    if (lean) {
        keep.lights = &sh.opt.scene_lights;
        keep.so = so;
        keep.prim = sh.opt.silhouettes;
    }
    keep.samples = sh.samples; // (also what a grown region's pixels are charged)
    keep.shape = !planned || sh.opt.silhouettes;
    // The detail multisampled (its coverage in alpha): every group of one
    // batch; a larger one keeps its one-sample G-buffer detail.
    const bool detail_alpha = sh.samples > 1 && tris.size() <= raster::limits::kBatchTriangles;
    if (Status s = wrap_group(sh.tree, tris, sh.scene.mesh.closed_leaves, region, sh.pad, sh.opt, !planned,
                              keep, sc, w, sh.budget);
        !s) {
        r.status = s;
        return;
    }
    const int W = region.width, H = region.height;
    const size_t npix = size_t(W) * size_t(H);
    CoverageMask& cov = sc.cov;
    const glm::vec2 origin(float(region.x), float(region.y));
    float depth = w.depth;
    if (planned) {
        // The shape comes from the keyframes; the pixels (the detail) are this frame's.
        depth = planned->depth;
        w.centre = planned->centre - origin;
        w.sw.points.resize(planned->points.size());
        for (size_t i = 0; i < planned->points.size(); ++i) w.sw.points[i] = planned->points[i] - origin;
        w.sw.landed.assign(planned->points.size(), 1);
        w.sw.steps.assign(planned->points.size(), 0);
        float rr = 0.0f;
        for (const glm::vec2& p : w.sw.points) rr = std::max(rr, glm::length(p - w.centre));
        w.radius = rr;
    }
    times.group_render += since(t);
    if (!planned && !w.on_screen) return; // nothing on screen

    // Shrink-wrap and outline.
    const glm::vec2 centre = w.centre;
    const float radius = w.radius;
    const ShrinkWrap& sw = w.sw;
    times.shrink_wrap += since(t);
    std::vector<glm::vec2>& poly = sc.poly;
    bspline_closed(sw.points, sh.opt.spline_samples, sh.opt.scalar_reference, sh.opt.outline_curve, poly,
                   sc.spline);
    std::vector<uint8_t>& inside = sc.inside;
    fill_polygon(poly, W, H, inside, sc.fill);
    // Multisampled, the polygon's edge is antialiased too: each sample's fill
    // (the polygon moved by minus its offset), counted per pixel. The
    // outline's ink keeps to the pixel centres' `inside`; `drawn` is what
    // the billboard draws (any sample inside).
    const bool clip_samples = sh.samples > 1;
    const std::vector<uint8_t>& drawn = clip_samples ? sc.any : inside;
    if (clip_samples) {
        fill_polygon_samples(poly, W, H, raster::sample_pattern(sh.samples), sc.cover, sc.shifted, sc.fill);
        sc.any.resize(npix);
        for (size_t i = 0; i < npix; ++i) sc.any[i] = uint8_t(sc.cover[i] != 0);
    }
    times.spline += since(t);

    // Blob geometry: peaks, height field, mesh at the group's depth.
    std::array<glm::vec2, 3> peaks;
    if (planned)
        for (size_t i = 0; i < 3; ++i) peaks[i] = planned->peaks[i] - origin;
    else
        peaks = peak_centres(sw.points, centre);
    double mean_r = 0.0;
    for (const glm::vec2& p : sw.points) mean_r += double(glm::length(p - centre));
    mean_r /= double(std::max<size_t>(sw.points.size(), 1));
    const float sigma = std::max(1.0f, sh.opt.gaussian_width * float(mean_r));
    glm::vec2 lo(1e30f), hi(-1e30f);
    for (const glm::vec2& p : poly) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    lo = glm::max(lo - 2.0f, glm::vec2(0.0f)) + origin;
    hi = glm::min(hi + 2.0f, glm::vec2(float(W), float(H))) + origin;
    std::array<glm::vec2, 3> fpeaks{peaks[0] + origin, peaks[1] + origin, peaks[2] + origin};
    HeightField& hf = sc.hf;
    height_field(lo, hi, fpeaks, sigma, limits::kHeightFieldCells, hf);
    float vz = view_depth(sh.camera, glm::vec3(group.centre));
    if (!(vz < 0.0f)) vz = -1e-3f;
    raster::Mesh& blob = sc.blob_mesh;
    blob_mesh(hf, sh.camera, vz, sh.opt.blob_height, sh.scene.leaf_colour, blob, sc.blob_vertices);
    raster::ClipMesh& bcm = sc.blob_clip;
    raster::transform(blob, sh.camera, one, bcm);
    raster::GBuffer& bg = sc.blob;
    // The blob mesh lies over the outline's box: drawn only there (a
    // sub-rectangle gives the pixels a whole-frame draw gives), the rest of
    // the region is empty.
    raster::DrawOptions bd;
    bd.scratch = &sc.draw;
    bd.scalar_reference = sh.opt.scalar_reference;
    {
        raster::Rect box = screen_rect(bcm, blob_triangles(blob, sc.blob_tris), 1);
        const int x0 = std::max(box.x, region.x), y0 = std::max(box.y, region.y);
        const int x1 = std::min(box.x + box.width, region.x + region.width);
        const int y1 = std::min(box.y + box.height, region.y + region.height);
        bd.region = x1 > x0 && y1 > y0 ? raster::Rect{x0, y0, x1 - x0, y1 - y0} : region;
    }
    if (all) {
        if (Status s = raster::rasterize(bcm, bd, bg, one); !s) {
            r.status = s;
            return;
        }
    }
    times.geometry += since(t);

    // The outline's ink first: where it is 1 the billboard is the ink alone.
    std::vector<float>& ink = sc.ink;
    OutlineStyle outline = sh.outline;
    const float widest = float(mean_r) * limits::kOutlineShareOfRadius;
    outline.thin = std::min(outline.thin, widest);
    outline.wide = std::min(outline.wide, widest);
    outline_ink(poly, inside, W, H, outline, ink, sh.opt.scalar_reference, &sc.outline);
    std::vector<uint8_t>& need = sc.need;
    need.resize(npix);
    for (size_t i = 0; i < npix; ++i) need[i] = uint8_t(drawn[i] & uint8_t(ink[i] != 1.0f));
    times.outline += since(t);

    // Wash, mask, detail. The billboard shows the mix only inside the
    // outline and not under full ink (clip_to_outline: there the mix is
    // multiplied by 1 - ink = 0), so without passes to keep, the wash and
    // the mask are shaded only where `need`, and the detail's pixels
    // elsewhere (shaded by the lean group render, or left empty) never reach
    // the billboard.
    raster::ImageRGBA8 &abstract = sc.abstract, &mask = sc.mask, &detail = sc.detail;
    WashOptions wo;
    wo.only = all ? nullptr : need.data();
    wo.out = region;
    wo.scalar_reference = sh.opt.scalar_reference;
    wo.scratch = &sc.wash;
    if (all)
        shade_wash_and_mask(blob, bg, sh.scene.leaf_colour, sh.opt.scene_lights, sh.blend, abstract, mask,
                            wo);
    if (all && detail_alpha) {
        raster::DrawOptions d;
        d.scratch = &sc.draw;
        d.scalar_reference = sh.opt.scalar_reference;
        d.cull = sh.scene.mesh.closed_leaves ? raster::Cull::Back : raster::Cull::None;
        d.budget = sh.budget;
        d.region = region;
        d.triangles = tris;
        d.samples = sh.samples;
        reshape(detail, W, H); // in its kept storage
        if (Status s = raster::render_phong(sh.tree, d, sh.opt.scene_lights, so, detail, one); !s) {
            r.status = s;
            return;
        }
    } else if (all) {
        reshape(detail, W, H);
        raster::shade_phong(sh.tree, g, sh.opt.scene_lights, so, detail, one);
    } else if (!lean) {
        reshape(detail, W, H);
        // The group's triangles outside the outline are dropped for the
        // Phong pass (nothing reads g.prim after it but the silhouettes,
        // which must still see every leaf's neighbours: they get a copy).
        if (sh.opt.silhouettes) {
            sc.prim.resize(npix);
            for (size_t i = 0; i < npix; ++i) sc.prim[i] = need[i] ? g.prim[i] : 0u;
            std::swap(sc.prim, g.prim);
        } else {
            uint32_t* prim = g.prim.data();
            const uint8_t* in = need.data();
            for (size_t i = 0; i < npix; ++i) prim[i] = in[i] ? prim[i] : 0u;
        }
        raster::shade_phong(sh.tree, g, sh.opt.scene_lights, so, detail, one);
        if (sh.opt.silhouettes) std::swap(sc.prim, g.prim);
    }
    if (sh.opt.silhouettes)
        draw_silhouettes(lean ? sc.prim.data() : g.prim.data(), W, H, sh.scene.mesh.triangle_element,
                         silhouette_colour(sh.scene.leaf_colour, sh.opt.silhouette_tone), detail);
    if (passes) {
        passes->detail = detail;
        flatten(passes->detail, {255, 255, 255, 255});
    }
    // Empty detail pixels take the wash. The mix is per byte, so it is made
    // only over each row's span of inside pixels, the only ones
    // clip_to_outline reads (the rest of `combined` is left as it was).
    raster::ImageRGBA8& detail_filled = detail;
    std::vector<int>&x0s = sc.span_begin, &x1s = sc.span_end;
    x0s.assign(size_t(H), 0);
    x1s.assign(size_t(H), 0);
    for (int y = 0; y < H; ++y) {
        const uint8_t* in = drawn.data() + size_t(y) * size_t(W);
        int x0 = 0, x1 = W;
        while (x0 < W && !in[x0]) ++x0;
        while (x1 > x0 && !in[x1 - 1]) --x1;
        x0s[size_t(y)] = x0;
        x1s[size_t(y)] = x1;
        if (!all) continue;
        for (size_t i = size_t(y) * size_t(W) + size_t(x0), end = size_t(y) * size_t(W) + size_t(x1); i < end;
             ++i)
            if (detail_alpha) { // the detail's coverage over the wash
                uint8_t under[4];
                std::copy_n(&abstract.pixels[i * 4], 4, under);
                raster::blend_over(&detail_filled.pixels[i * 4], under);
                std::copy_n(under, 4, &detail_filled.pixels[i * 4]);
            } else if (!cov.covered[i]) {
                std::copy_n(&abstract.pixels[i * 4], 4, &detail_filled.pixels[i * 4]);
            }
    }
    times.shading += since(t);

    // In place over the detail: the mix reads each byte before it writes it,
    // and nothing reads the detail after (a fifth less memory per worker).
    raster::ImageRGBA8& combined = detail_filled;
    if (!all) {
        // The wash and the mask tile by tile, each pixel mixed at once (the
        // same bytes as the whole images, the fill and the mix below).
        WashMix wm;
        wm.colour = sh.scene.leaf_colour;
        wm.scene = &sh.opt.scene_lights;
        wm.blend = &sh.blend;
        wm.out = region;
        wm.need = need.data();
        wm.covered = cov.covered.data();
        wm.amount = sh.opt.detail;
        wm.detail = &detail;
        wm.detail_alpha = detail_alpha;
        wm.scalar_reference = sh.opt.scalar_reference;
        wm.scratch = &sc.wash;
        if (Status s = wash_and_mix(bcm, blob, bd, wm, one); !s) {
            r.status = s;
            return;
        }
        for (int y = 0; y < H; ++y) mix_unshaded(wm, y, x0s[size_t(y)], x1s[size_t(y)]);
    }
    for (int y = 0; all && y < H; ++y) {
        const size_t at = (size_t(y) * size_t(W) + size_t(x0s[size_t(y)])) * 4;
        const size_t bytes = size_t(x1s[size_t(y)] - x0s[size_t(y)]) * 4;
        if (sh.opt.scalar_reference)
            combine_scalar(&abstract.pixels[at], &mask.pixels[at], &detail_filled.pixels[at], sh.opt.detail,
                           &combined.pixels[at], bytes);
        else
            combine_simd(&abstract.pixels[at], &mask.pixels[at], &detail_filled.pixels[at], sh.opt.detail,
                         &combined.pixels[at], bytes);
    }
    times.combine += since(t);

    r.billboard.id = group.id;
    r.billboard.depth = depth;
    {
        const glm::vec4 c = sh.camera.view_proj() * glm::vec4(glm::vec3(group.centre), 1.0f);
        r.billboard.centre_depth = c.w > 0.0f ? c.z / c.w * 0.5f + 0.5f : depth;
    }
    // Kept to the drawn pixels' box until the composite (the passes show
    // the whole region).
    raster::Rect crop;
    clip_to_outline(combined, inside, ink, sh.ink_colour, r.billboard.image, &r.billboard.span_begin,
                    &r.billboard.span_end, all ? nullptr : &crop, clip_samples ? &sc.cover : nullptr,
                    sh.samples);
    r.billboard.region =
        all ? region : raster::Rect{region.x + crop.x, region.y + crop.y, crop.width, crop.height};
    if (planned && planned->alpha < 1.0f) // fading in or out
        for (size_t i = 3; i < r.billboard.image.pixels.size(); i += 4)
            r.billboard.image.pixels[i] =
                raster::to_u8(float(r.billboard.image.pixels[i]) / 255.0f * planned->alpha);
    times.outline += since(t);

    r.visible = true;
    r.info.id = group.id;
    r.info.region = region;
    r.info.depth = depth;
    r.info.outside_pixels = planned ? 0 : w.outside;
    for (size_t i = 0; i < sw.points.size(); ++i) {
        r.info.control_points.push_back(sw.points[i] + origin);
        if (!sw.landed[i]) ++r.info.missed_points;
    }
    if (sh.opt.attach_branches && !sh.scene.segments.empty()) {
        attached_pieces(sh.scene, k, sh.opt.structure_level, sh.camera, region, inside, r.pieces,
                        r.piece_source, &sc.pieces);
        times.attach += since(t);
    }

    if (passes) {
        passes->id = group.id;
        passes->region = region;
        raster::ShadeOptions white;
        white.background = glm::vec4(1.0f);
        // a) the group rendered: Phong under the scene lights in its
        // materials' mean colours (the paper's Fig. 4a), not its ids.
        if (sh.plain)
            raster::shade_phong(*sh.plain, g, sh.opt.scene_lights, white, passes->group, one);
        else
            raster::shade_ids(g, white, passes->group);
        passes->shrink = raster::ImageRGBA8(W, H);
        raster::shade_flat(g, glm::vec4(0.55f, 0.6f, 0.55f, 1.0f), white, passes->shrink);
        for (int i = 0; i < int(sw.points.size()); ++i) {
            const glm::vec2 s0 = start_point(centre, radius, i, int(sw.points.size()));
            draw_line(passes->shrink, s0, sw.points[size_t(i)], {200, 200, 200, 255});
        }
        for (size_t i = 0; i < poly.size(); ++i)
            draw_line(passes->shrink, poly[i], poly[(i + 1) % poly.size()], {30, 60, 220, 255});
        for (size_t i = 0; i < sw.points.size(); ++i)
            draw_dot(passes->shrink, sw.points[i], 2,
                     sw.landed[i] ? Rgba8{220, 30, 30, 255} : Rgba8{240, 160, 0, 255});
        draw_dot(passes->shrink, centre, 2, {0, 0, 0, 255});
        passes->peaks = raster::ImageRGBA8(W, H);
        fill_image(passes->peaks, {255, 255, 255, 255});
        for (size_t i = 0; i < inside.size(); ++i)
            if (inside[i]) std::copy_n(&mask.pixels[i * 4], 4, &passes->peaks.pixels[i * 4]);
        const int n = hf.cells + 1;
        auto gp = [&](int i, int j) {
            return glm::vec2(hf.lo.x + (hf.hi.x - hf.lo.x) * float(i) / float(hf.cells),
                             hf.lo.y + (hf.hi.y - hf.lo.y) * float(j) / float(hf.cells)) -
                   origin;
        };
        for (int j = 0; j < n; ++j) draw_line(passes->peaks, gp(0, j), gp(hf.cells, j), {170, 170, 200, 255});
        for (int i = 0; i < n; ++i) draw_line(passes->peaks, gp(i, 0), gp(i, hf.cells), {170, 170, 200, 255});
        for (size_t i = 0; i < poly.size(); ++i)
            draw_line(passes->peaks, poly[i], poly[(i + 1) % poly.size()], {30, 60, 220, 255});
        const Rgba8 pc[3] = {{220, 30, 30, 255}, {30, 160, 30, 255}, {30, 30, 220, 255}};
        for (size_t i = 0; i < sw.points.size(); ++i)
            draw_dot(passes->peaks, sw.points[i], 1, pc[(3 * i) / sw.points.size()]);
        for (int i = 0; i < 3; ++i) draw_dot(passes->peaks, peaks[size_t(i)], 3, pc[i]);
        side_view(blob, sh.camera, W, H, passes->side);
        passes->abstract = abstract;
        passes->mask = mask;
        passes->billboard = r.billboard.image;
        flatten(passes->billboard, {255, 255, 255, 255});
    }
}

// The outline widths for this frame: BlobOptions::outline_reference.
std::pair<float, float> frame_outline_widths(const BlobOptions& o, const raster::Camera& camera) {
    const float scale = o.outline_reference > 0.0f
                            ? float(std::min(camera.width, camera.height)) / o.outline_reference
                            : 1.0f;
    return {std::min(o.outline_width * scale, limits::kMaxOutlineWidth),
            std::min(o.outline_wide_width * scale, limits::kMaxOutlineWidth)};
}

} // namespace canopy::npr::blobs::work
