#include "npr/blobs/attach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include "npr/blobs/grow_plane.hpp"
#include "plant/mesher.hpp"
#include "raster/limits.hpp"
#include "raster/samples.hpp"
#include "raster/shade.hpp"

namespace canopy::npr::blobs {
namespace {

// The thinnest piece on screen: an 8-sided tube this thick covers a pixel
// centre in every row and column it crosses.
constexpr double kMinRadiusPixels = 0.6;

// Projects points and tests them against one blob's outline mask.
struct Sampler {
    glm::mat4 view_proj{1.0f};
    glm::vec3 right{1.0f, 0.0f, 0.0f}; // the camera's right, world space
    int width = 0, height = 0;
    raster::Rect region;
    const uint8_t* inside = nullptr;

    // Frame position (y down), as group_render's screen boxes; false at or
    // behind the eye.
    bool project(const glm::dvec3& p, glm::vec2& out) const {
        const glm::vec4 c = view_proj * glm::vec4(glm::vec3(p), 1.0f);
        if (!(c.w > 0.0f)) return false;
        out.x = (c.x / c.w * 0.5f + 0.5f) * float(width);
        out.y = (0.5f - c.y / c.w * 0.5f) * float(height);
        return std::isfinite(out.x) && std::isfinite(out.y);
    }
    bool in(glm::vec2 q) const {
        const float fx = std::floor(q.x) - float(region.x), fy = std::floor(q.y) - float(region.y);
        if (!(fx >= 0.0f && fy >= 0.0f && fx < float(region.width) && fy < float(region.height)))
            return false;
        return inside[size_t(fy) * size_t(region.width) + size_t(fx)] != 0;
    }
    bool inside_at(const glm::dvec3& p, glm::vec2& q) const { return project(p, q) && in(q); }
};

// Where segment s is cut: -1 = its centre line never enters the outline, 0 =
// its start is inside already (nothing of it is drawn), t in (0, 1] = it is
// drawn from its start to start + t (end - start): the first sample inside,
// then on while the line stays inside, up to 2 + twice its projected radius
// pixels further.
float cut_of(const Sampler& sa, const plant::Segment& s) {
    glm::vec2 a, b;
    int n = 256; // an end behind the eye: no screen length to go by
    if (sa.project(s.start, a) && sa.project(s.end, b)) {
        const float len = glm::length(b - a);
        n = std::isfinite(len) ? int(std::clamp(std::ceil(len), 1.0f, 4096.0f)) : 256;
    }
    const glm::dvec3 d = s.end - s.start;
    auto point = [&](int i) { return s.start + d * (double(i) / double(n)); };
    int first = -1;
    glm::vec2 at(0.0f);
    for (int i = 0; i <= n && first < 0; ++i)
        if (sa.inside_at(point(i), at)) first = i;
    if (first <= 0) return float(first);
    const double u = double(first) / double(n);
    const double r = s.radius_start + (s.radius_end - s.radius_start) * u;
    glm::vec2 side;
    float over = 2.0f;
    if (sa.project(point(first) + glm::dvec3(sa.right) * r, side)) {
        const float r_px = glm::length(side - at);
        if (std::isfinite(r_px)) over += 2.0f * std::min(r_px, 32.0f);
    }
    int last = first;
    for (int i = first + 1; i <= n; ++i) {
        glm::vec2 q;
        if (!sa.inside_at(point(i), q) || glm::length(q - at) > over) break;
        last = i;
    }
    return float(double(last) / double(n));
}

} // namespace

void attached_pieces(const BlobScene& scene, size_t k, int structure_level, const raster::Camera& camera,
                     raster::Rect region, const std::vector<uint8_t>& inside,
                     std::vector<plant::Segment>& out, std::vector<uint32_t>& source, PieceScratch* scratch) {
    const plant::Grouping& gr = scene.grouping;
    const std::vector<plant::Segment>& segs = scene.segments;
    if (k >= scene.leafy.size() || segs.size() != gr.segment_group.size()) return;
    if (region.width <= 0 || inside.size() != size_t(region.width) * size_t(region.height)) return;
    const plant::LeafGroup& g = gr.groups[scene.leafy[k]];
    if (g.root_on_structure || g.root_segment < 0 || g.segments.empty()) return;
    const uint32_t root = uint32_t(g.root_segment);
    if (root >= segs.size()) return;
    // Attached only to a structure segment that is drawn.
    const int32_t p = segs[root].parent;
    if (p < 0 || uint32_t(p) >= root || gr.segment_group[size_t(p)] >= 0 ||
        segs[size_t(p)].generation > structure_level)
        return;

    Sampler sa;
    sa.view_proj = camera.view_proj();
    sa.right = glm::transpose(glm::mat3(camera.view))[0];
    sa.width = camera.width;
    sa.height = camera.height;
    sa.region = region;
    sa.inside = inside.data();

    // The group's segments are in model order, each after its parent.
    const std::vector<uint32_t>& gs = g.segments;
    const size_t n = gs.size();
    auto local = [&](int32_t s) -> int32_t {
        if (s < 0) return -1;
        auto it = std::lower_bound(gs.begin(), gs.end(), uint32_t(s));
        return it != gs.end() && *it == uint32_t(s) ? int32_t(it - gs.begin()) : -1;
    };
    PieceScratch own;
    PieceScratch& sc = scratch ? *scratch : own;
    std::vector<float>& cut = sc.cut;
    std::vector<int32_t>& up = sc.up;
    std::vector<uint8_t>&reach = sc.reach, &full = sc.full;
    cut.assign(n, 0.0f);
    up.assign(n, 0);
    reach.assign(n, 0);
    full.assign(n, 0);
    // Outward ends first: a segment reaches the outline when it enters it or
    // a segment after it does.
    for (size_t i = n; i-- > 0;) {
        const int32_t pl = local(segs[gs[i]].parent);
        up[i] = pl >= 0 && size_t(pl) < i ? pl : -1;
        cut[i] = cut_of(sa, segs[gs[i]]);
        if (cut[i] >= 0.0f) reach[i] = 1;
        if (reach[i] && up[i] >= 0) reach[size_t(up[i])] = 1;
    }
    const int32_t root_local = local(int32_t(root));
    for (size_t i = 0; i < n; ++i) {
        const bool on = int32_t(i) == root_local || (up[i] >= 0 && full[size_t(up[i])]);
        if (!on || !reach[i] || cut[i] == 0.0f) continue;
        plant::Segment piece = segs[gs[i]];
        if (cut[i] > 0.0f) {
            const double t = double(cut[i]);
            piece.end = piece.start + (piece.end - piece.start) * t;
            piece.radius_end = piece.radius_start + (piece.radius_end - piece.radius_start) * t;
        } else {
            full[i] = 1;
        }
        out.push_back(piece);
        source.push_back(gs[i]);
    }
}

Status draw_attached(const BlobScene& scene, const std::vector<plant::Segment>& pieces,
                     const std::vector<uint32_t>& source, const std::vector<uint32_t>& object,
                     const std::vector<float>& push_depth, const raster::Camera& camera,
                     const BlobOptions& options, raster::GBuffer& structure, raster::ImageRGBA8& frame,
                     raster::ThreadPool& pool, raster::WorkBudget* budget, AttachScratch* scratch,
                     int samples, StructureLayer* layer) {
    if (pieces.empty()) return {};
    if (source.size() != pieces.size() || object.size() != pieces.size())
        return make_error(ErrorKind::Internal, "attached branches: lists of different lengths");
    std::optional<AttachScratch> own;
    AttachScratch& sc = scratch ? *scratch : own.emplace();
    // The pieces as a tree of their own, parents renumbered (a piece's
    // parent, when drawn, is an earlier piece of the same group).
    plant::TreeModel& m = sc.model;
    m.contour_sides = scene.contour_sides;
    m.segments = pieces;
    // At least kMinRadiusPixels thick on screen: a twig thinner than a pixel
    // would be drawn as a dotted line, and its blob would float again.
    {
        Sampler sa;
        sa.view_proj = camera.view_proj();
        sa.right = glm::transpose(glm::mat3(camera.view))[0];
        sa.width = camera.width;
        sa.height = camera.height;
        auto widen = [&](const glm::dvec3& p, double& r) {
            glm::vec2 a, b;
            if (!sa.project(p, a) || !sa.project(p + glm::dvec3(sa.right), b)) return;
            const double per_unit = double(glm::length(b - a));
            if (per_unit > 0.0 && std::isfinite(per_unit) && r * per_unit < kMinRadiusPixels)
                r = kMinRadiusPixels / per_unit;
        };
        for (plant::Segment& s : m.segments) {
            widen(s.start, s.radius_start);
            widen(s.end, s.radius_end);
        }
    }
    std::vector<int32_t>& at = sc.at;
    at.assign(scene.segments.size(), -1);
    for (size_t i = 0; i < source.size(); ++i)
        if (source[i] < at.size()) at[source[i]] = int32_t(i);
    for (plant::Segment& s : m.segments)
        s.parent = s.parent >= 0 && size_t(s.parent) < at.size() ? at[size_t(s.parent)] : -1;
    plant::MeshOptions& mo = sc.mesh_options;
    mo.texture_size = 0;
    mo.segment_object = object;
    // Meshing clears the kept mesh's textures: the bark texture is taken out
    // first (into `sc.bark`, copied over below), so its pixels' storage is kept.
    if (!sc.mesh.mesh.textures.empty()) sc.bark = std::move(sc.mesh.mesh.textures.front());
    if (Status s = plant::mesh_tree_into(m, mo, sc.mesh, sc.meshing); !s) return s;
    raster::Mesh& mesh = sc.mesh.mesh;
    if (mesh.triangle_count() == 0) return {};
    // The structure's bark.
    const raster::Mesh& sm = scene.mesh.mesh;
    if (scene.bark_material < sm.materials.size()) {
        raster::Material mat = sm.materials[scene.bark_material];
        if (mat.texture >= 0 && size_t(mat.texture) < sm.textures.size()) {
            sc.bark = sm.textures[size_t(mat.texture)];
            mesh.textures.clear();
            mesh.textures.push_back(std::move(sc.bark));
            mat.texture = 0;
        } else {
            mat.texture = -1;
        }
        mesh.materials.assign(1, mat);
        mesh.material_ids.assign(mesh.triangle_count(), 0);
    }

    raster::ClipMesh& cm = sc.clip;
    raster::transform(mesh, camera, pool, cm);
    if (!cm.status) return cm.status.error();
    std::vector<uint32_t>& tris = sc.triangles;
    tris.resize(mesh.triangle_count());
    std::iota(tris.begin(), tris.end(), 0u);
    const raster::Rect region = screen_rect(cm, tris, 1);
    if (region.width <= 0) return {};
    raster::DrawOptions d;
    d.region = region;
    d.budget = budget;
    d.scalar_reference = options.scalar_reference;
    d.scratch = &sc.draw;
    raster::ShadeOptions so;
    so.background = options.background;
    so.scalar_reference = options.scalar_reference;

    // One depth buffer over the structure and the pieces.
    int x0 = region.x, y0 = region.y, x1 = region.x + region.width, y1 = region.y + region.height;
    const bool had = structure.width > 0 && structure.height > 0 &&
                     structure.depth.size() == size_t(structure.width) * size_t(structure.height);
    if (had) {
        x0 = std::min(x0, structure.origin_x);
        y0 = std::min(y0, structure.origin_y);
        x1 = std::max(x1, structure.origin_x + structure.width);
        y1 = std::max(y1, structure.origin_y + structure.height);
    }
    // The structure's depth grown in place to hold the pieces' box too (its
    // pixels keep their frame places; the new ones are empty), so the
    // pieces are z-buffered against it with no second buffer.
    const raster::Rect to{x0, y0, x1 - x0, y1 - y0};
    constexpr float kInf = std::numeric_limits<float>::infinity();
    if (had)
        grow_plane(structure.depth,
                   raster::Rect{structure.origin_x, structure.origin_y, structure.width, structure.height},
                   to, kInf);
    else
        structure.depth.assign(size_t(to.width) * size_t(to.height), kInf);
    structure.width = to.width;
    structure.height = to.height;
    structure.origin_x = to.x;
    structure.origin_y = to.y;
    structure.id.clear();
    structure.prim.clear();
    structure.b1.clear();
    structure.b2.clear();
    if (samples > 1) {
        if (!layer) return make_error(ErrorKind::Internal, "draw_attached: samples without a layer");
        // The layer grown to the same box as the depth.
        if (layer->rect.width > 0 && layer->rect.height > 0)
            grow_plane(layer->image.pixels, layer->rect, to, uint8_t(0), 4);
        else
            layer->image.pixels.assign(size_t(to.width) * size_t(to.height) * 4, 0);
        layer->image.width = to.width;
        layer->image.height = to.height;
        layer->rect = to;
        d.samples = samples;
        raster::ImageRGBA8& part = sc.part;
        if (Status s = render_over_nothing(cm, d, options.scene_lights, so, "attached branches", part, pool);
            !s)
            return s;
        // Each covered pixel: the nearest covered sample against the
        // structure's depth there, which then becomes the nearer (pushed
        // behind the group's billboard, as below).
        sc.front.assign(size_t(region.width) * size_t(region.height), 0);
        struct Nearest final : raster::TileConsumer {
            raster::GBuffer* depth;
            const std::vector<float>* push_depth;
            uint8_t* front;
            raster::Rect region;
            int x0, y0;
            bool takes_samples() const override { return true; }
            void consume(const raster::TileView&) const override {} // nothing drawn there
            void consume_samples(std::span<const raster::TileView> v) const override {
                for (int y = 0; y < v[0].height; ++y)
                    for (int x = 0; x < v[0].width; ++x) {
                        const size_t i = size_t(y) * v[0].stride + size_t(x);
                        float da = kInf;
                        uint32_t id = 0;
                        for (const raster::TileView& s : v)
                            if (s.prim[i] != 0 && s.depth[i] < da) {
                                da = s.depth[i];
                                id = s.id[i];
                            }
                        if (!(da < kInf)) continue;
                        const int fx = region.x + v[0].x + x, fy = region.y + v[0].y + y;
                        float& dd = depth->depth[depth->index(fx - x0, fy - y0)];
                        if (!(da < dd)) continue; // the structure is in front
                        front[size_t(v[0].y + y) * size_t(region.width) + size_t(v[0].x + x)] = 1;
                        const float push = id < push_depth->size() ? (*push_depth)[id] : 0.0f;
                        const float behind = da > push ? da : std::nextafter(push, kInf);
                        dd = std::min(behind, dd);
                    }
            }
        } nearest;
        nearest.depth = &structure;
        nearest.push_depth = &push_depth;
        nearest.front = sc.front.data();
        nearest.region = region;
        nearest.x0 = x0;
        nearest.y0 = y0;
        if (Status s = raster::rasterize_tiles(cm, d, nearest, pool); !s) return s;
        for (int y = 0; y < region.height; ++y)
            for (int x = 0; x < region.width; ++x) {
                const uint8_t* p = part.at(x, y);
                if (p[3] == 0) continue;
                uint8_t* l = layer->image.at(region.x + x - to.x, region.y + y - to.y);
                if (sc.front[size_t(y) * size_t(region.width) + size_t(x)]) {
                    raster::over_straight(p, l);
                } else {
                    uint8_t under[4] = {p[0], p[1], p[2], p[3]};
                    raster::over_straight(l, under);
                    std::copy_n(under, 4, l);
                }
            }
        return {};
    }
    // The pieces drawn and shaded tile by tile, each pixel merged by depth
    // while the tile is in cache: no G-buffer or image of their region.
    struct Merge final : raster::ShadedTileConsumer {
        raster::GBuffer* depth;
        raster::ImageRGBA8* frame;
        const std::vector<float>* push_depth;
        raster::Rect region;
        int x0, y0;
        void consume(const raster::ShadedTile& t) const override {
            if (!t.g.prim) return;
            for (int y = 0; y < t.g.height; ++y)
                for (int x = 0; x < t.g.width; ++x) {
                    const size_t i = size_t(y) * t.g.stride + size_t(x);
                    if (t.g.prim[i] == 0) continue;
                    const float da = t.g.depth[i];
                    const int fx = region.x + t.g.x + x, fy = region.y + t.g.y + y;
                    float& dd = depth->depth[depth->index(fx - x0, fy - y0)];
                    if (!(da < dd)) continue; // the structure is in front
                    std::copy_n(t.rgba + size_t(y) * t.rgba_stride + size_t(x) * 4, 4, frame->at(fx, fy));
                    const uint32_t id = t.g.id[i];
                    const float push = id < push_depth->size() ? (*push_depth)[id] : 0.0f;
                    const float behind = da > push ? da : std::nextafter(push, kInf);
                    dd = std::min(behind, dd); // never behind the structure it covers
                }
        }
    } merge;
    merge.depth = &structure;
    merge.frame = &frame;
    merge.push_depth = &push_depth;
    merge.region = region;
    merge.x0 = x0;
    merge.y0 = y0;
    if (mesh.triangle_count() <= raster::limits::kBatchTriangles) {
        if (Status s = raster::render_phong_tiles(cm, d, options.scene_lights, so, merge, pool); !s) return s;
    } else {
        // Too many for one pass of tiles: a G-buffer of the region, merged the same way.
        raster::GBuffer& ag = sc.g;
        if (Status s = raster::rasterize(cm, d, ag, pool); !s) return s;
        raster::ImageRGBA8& part = sc.part;
        raster::shade_phong(cm, ag, options.scene_lights, so, part, pool);
        raster::ShadedTile whole;
        whole.g.width = region.width;
        whole.g.height = region.height;
        whole.g.stride = size_t(region.width);
        whole.g.depth = ag.depth.data();
        whole.g.id = ag.id.data();
        whole.g.prim = ag.prim.data();
        whole.rgba = part.pixels.data();
        whole.rgba_stride = size_t(region.width) * 4;
        merge.consume(whole);
    }
    return {};
}

} // namespace canopy::npr::blobs
