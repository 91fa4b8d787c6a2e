#include "npr/blobs/render_blobs.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <utility>

#include "npr/blobs/attach.hpp"
#include "npr/blobs/blend_mask.hpp"
#include "npr/blobs/blob_shape.hpp"
#include "npr/blobs/blob_work.hpp"
#include "npr/blobs/bspline.hpp"
#include "npr/blobs/composite.hpp"
#include "npr/blobs/detail.hpp"
#include "npr/blobs/height_field.hpp"
#include "npr/blobs/limits.hpp"
#include "npr/blobs/outline.hpp"
#include "npr/blobs/outline_fit.hpp"
#include "npr/blobs/shrink_wrap.hpp"
#include "npr/common/draw.hpp"
#include "npr/common/polygon.hpp"
#include "raster/limits.hpp"
#include "raster/samples.hpp"
#include "raster/shade.hpp"

namespace canopy::npr::blobs {
namespace {

using namespace work;

Error bad(const std::string& what) {
    return make_error(ErrorKind::InvalidInput, what);
}

bool finite3(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

} // namespace

Status validate_blob_options(const BlobOptions& o) {
    if (o.control_points < 3 || o.control_points > limits::kMaxControlPoints)
        return bad("control points: expected 3 to " + std::to_string(limits::kMaxControlPoints) + ", got " +
                   std::to_string(o.control_points));
    if (!(o.shrink_step > 0.0f && o.shrink_step < 1.0f))
        return bad("shrink step: expected a number in (0, 1), got " + std::to_string(o.shrink_step));
    if (o.spline_samples < 1 || o.spline_samples > limits::kMaxSplineSamples)
        return bad("spline samples: expected 1 to " + std::to_string(limits::kMaxSplineSamples) + ", got " +
                   std::to_string(o.spline_samples));
    if (!(o.gaussian_width > 0.0f && o.gaussian_width <= 10.0f))
        return bad("gaussian width: expected a number in (0, 10], got " + std::to_string(o.gaussian_width));
    if (!(o.blob_height >= 0.0f && o.blob_height <= 100.0f))
        return bad("blob height: expected a number in [0, 100], got " + std::to_string(o.blob_height));
    if (!(o.outline_width >= 0.0f && o.outline_width <= limits::kMaxOutlineWidth) ||
        !(o.outline_wide_width >= 0.0f && o.outline_wide_width <= limits::kMaxOutlineWidth))
        return bad("outline widths: expected 0 to " + std::to_string(int(limits::kMaxOutlineWidth)) +
                   " pixels");
    if (!(o.outline_reference >= 0.0f && o.outline_reference <= 16384.0f))
        return bad("outline reference: expected 0 to 16384 pixels, got " +
                   std::to_string(o.outline_reference));
    if (o.outline_fit != OutlineFit::Paper && o.outline_fit != OutlineFit::Leaves)
        return bad("outline fit: expected paper or leaves, got " + std::to_string(int(o.outline_fit)));
    if (o.outline_curve != OutlineCurve::BSpline && o.outline_curve != OutlineCurve::ThroughPoints)
        return bad("outline curve: expected bspline or through-points, got " +
                   std::to_string(int(o.outline_curve)));
    if (!(o.outline_mix >= 0.0f && o.outline_mix <= 1.0f))
        return bad("outline mix: expected a number in [0, 1], got " + std::to_string(o.outline_mix));
    if (!(o.detail >= 0.0f && o.detail <= 1.0f))
        return bad("detail: expected a number in [0, 1], got " + std::to_string(o.detail));
    if (!(o.silhouette_tone >= -1.0f && o.silhouette_tone <= 1.0f))
        return bad("silhouette tone: expected a number in [-1, 1], got " + std::to_string(o.silhouette_tone));
    if (!finite3(o.outline_color) || !std::isfinite(o.outline_direction.x) ||
        !std::isfinite(o.outline_direction.y))
        return bad("outline colour and direction: expected finite numbers");
    if (!finite3(o.blend_light.direction) || glm::length(o.blend_light.direction) == 0.0f ||
        !std::isfinite(o.blend_light.strength) || !std::isfinite(o.blend_light.diffuse) ||
        !std::isfinite(o.blend_light.ambient))
        return bad("blend light: expected a nonzero direction and finite shares");
    if (o.scene_lights.lights.size() > size_t(raster::limits::kMaxLights))
        return make_error(ErrorKind::LimitExceeded,
                          "scene lights: at most " + std::to_string(raster::limits::kMaxLights) + ", got " +
                              std::to_string(o.scene_lights.lights.size()));
    return {};
}

Result<BlobFrame> render_blobs(const plant::TreeModel& model, const BlobOptions& options,
                               const raster::Camera& camera, raster::ThreadPool& pool, BlobPasses* passes) {
    if (Status s = validate_blob_options(options); !s) return s.error();
    auto scene = build_blob_scene(model, options);
    if (!scene) return scene.error();
    return render_blobs(scene.value(), options, camera, pool, passes);
}

// What a workspace keeps (render_blobs.hpp BlobWorkspace).
struct BlobWorkspace::Kept {
    raster::ClipMesh tree; // the scene's mesh through the camera
    raster::LightSet blend;
    raster::GBuffer structure; // the structure's G-buffer (then its depth with the attached branches)
    StructureLayer layer;      // multisampled: the structure and attached branches
    StructureScratch structure_scratch;
    AttachScratch attach;
    std::vector<raster::Rect> regions;
    std::vector<uint32_t> order_of_work;
    std::vector<BlobOut> outs; // per group
    std::vector<BlobStageTimes> worker_times;
    std::vector<Scratch> scratch; // per worker
    std::vector<Billboard> billboards;
    std::vector<uint32_t> billboard_group; // billboard -> leafy index
    std::vector<int64_t> billboard_of;     // leafy index -> billboard
    std::vector<plant::Segment> pieces;
    std::vector<uint32_t> piece_source, piece_object;
    std::vector<float> push_depth;
    std::vector<size_t> order;
    std::vector<size_t> most; // equalize's
};

BlobWorkspace::BlobWorkspace() = default;
BlobWorkspace::~BlobWorkspace() = default;
BlobWorkspace::BlobWorkspace(BlobWorkspace&&) noexcept = default;
BlobWorkspace& BlobWorkspace::operator=(BlobWorkspace&&) noexcept = default;

Result<BlobFrame> render_blobs(const BlobScene& scene, const BlobOptions& options,
                               const raster::Camera& camera, raster::ThreadPool& pool, BlobPasses* passes,
                               raster::WorkBudget* budget, const FramePlan* plan, CompositeTrace* trace) {
    BlobFrame frame;
    BlobRenderOptions how;
    how.passes = passes;
    how.budget = budget;
    how.plan = plan;
    how.trace = trace;
    if (Status s = render_blobs_into(scene, options, camera, pool, frame, how); !s) return s.error();
    return frame;
}

Status render_blobs_into(const BlobScene& scene, const BlobOptions& options, const raster::Camera& camera,
                         raster::ThreadPool& pool, BlobFrame& frame, const BlobRenderOptions& how) {
    BlobPasses* const passes = how.passes;
    raster::WorkBudget* const budget = how.budget;
    const FramePlan* const plan = how.plan;
    if (Status s = validate_blob_options(options); !s) return s;
    if (!raster::valid_sample_count(how.samples))
        return make_error(ErrorKind::InvalidInput,
                          "blobs: samples must be 1, 4, 8 or 16, not " + std::to_string(how.samples));
    if (plan && plan->shapes.size() != scene.leafy.size())
        return make_error(ErrorKind::Internal, "frame plan: " + std::to_string(plan->shapes.size()) +
                                                   " shapes for " + std::to_string(scene.leafy.size()) +
                                                   " groups");
    auto t0 = Clock::now(), t = t0;
    std::optional<BlobWorkspace> own;
    BlobWorkspace& workspace = how.workspace ? *how.workspace : own.emplace();
    if (!workspace.kept) workspace.kept = std::make_unique<BlobWorkspace::Kept>();
    BlobWorkspace::Kept& ws = *workspace.kept;
    raster::ImageRGBA8& image = how.image ? *how.image : frame.image;
    if (how.image) frame.image = {};
    frame.times = {};
    raster::ClipMesh& tree = ws.tree;
    raster::transform(scene.mesh.mesh, camera, pool, tree);
    if (!tree.status) return tree.status;

    blend_lights(options.blend_light, camera, ws.blend);
    Shared sh{scene, options, camera, tree, ws.blend, {}, {}, budget};
    sh.samples = how.samples;
    StructureLayer* const layer = how.samples > 1 ? &ws.layer : nullptr;
    // The structure as the passes show it: the layer, when there is one,
    // laid over the frame's background.
    const auto structure_pass = [&] {
        passes->structure = image;
        if (!layer) return;
        for (int y = 0; y < layer->image.height; ++y)
            for (int x = 0; x < layer->image.width; ++x) {
                const int fx = layer->rect.x + x, fy = layer->rect.y + y;
                if (fx >= 0 && fy >= 0 && fx < image.width && fy < image.height)
                    raster::over_straight(layer->image.at(x, y), passes->structure.at(fx, fy));
            }
    };
    // Fig. 4a's mesh: the same triangles, each material in its texture's
    // mean colour (the scene's leaf and bark colours), untextured.
    std::optional<raster::Mesh> plain;
    raster::ClipMesh plain_clip;
    if (how.passes) {
        plain = scene.mesh.mesh;
        for (size_t m = 0; m < plain->materials.size(); ++m) {
            plain->materials[m].texture = -1;
            if (m == plant::kLeafMaterial) plain->materials[m].diffuse = scene.leaf_colour;
            if (m == plant::kBarkMaterial) plain->materials[m].diffuse = scene.bark_colour;
        }
        plain_clip.mesh = &*plain; // shading reads the mesh and the camera alone
        plain_clip.camera = tree.camera;
        sh.plain = &plain_clip;
    }
    std::tie(sh.outline.thin, sh.outline.wide) = frame_outline_widths(options, camera);
    glm::vec2 dir(options.outline_direction.x, -options.outline_direction.y);
    const float dl = glm::length(dir);
    sh.outline.direction = dl > 0.0f ? dir / dl : glm::vec2(0.0f);
    sh.ink_colour = scene.leaf_colour + (options.outline_color - scene.leaf_colour) * options.outline_mix;

    // Structure branches, z-buffered into the frame (only their screen box
    // is drawn and shaded; the rest of the frame is the background). It needs
    // nothing of the blobs, so it is one more job beside them (the first),
    // drawn on one thread like a blob.
    raster::GBuffer& sg = ws.structure;
    sg.reshape(0, 0); // none until drawn (its storage kept)
    sg.origin_x = sg.origin_y = 0;
    // Screen boxes from the clip-space positions as they are read: a table
    // of every vertex's screen position would hold 16 bytes a vertex for
    // the whole frame and save no work (a leaf's vertices are one group's).
    const raster::Rect structure_region = screen_rect(tree, scene.structure_triangles, 1);
    Status structure_status;
    double structure_seconds = since(t);
    auto render_structure = [&] {
        auto ts = Clock::now();
        raster::ThreadPool one(1);
        structure_status = draw_structure(tree, scene.structure_triangles, structure_region,
                                          options.scene_lights, options.background, options.scalar_reference,
                                          sg, image, one, budget, &ws.structure_scratch, how.samples, layer);
        if (passes) structure_pass();
        structure_seconds += since(ts);
    };

    // Each group's rectangle: its triangles' screen box plus room for the
    // outline. The largest go first, so the last blob a worker takes is a
    // small one and the workers finish together (the bytes do not depend on
    // the order: each blob has its own output).
    const size_t n = scene.leafy.size();
    const int pad = int(std::ceil(sh.outline.wide)) + 3;
    sh.pad = pad;
    std::vector<raster::Rect>& regions = ws.regions;
    std::vector<uint32_t>& order_of_work = ws.order_of_work;
    regions.assign(n, raster::Rect{});
    order_of_work.resize(n);
    pool.run(uint32_t(n), [&](uint32_t k, int) {
        regions[k] = group_screen_rect(tree, scene, k, pad);
        if (plan && plan->shapes[k].visible)
            regions[k] = planned_region(regions[k], plan->shapes[k], pad, camera.width, camera.height);
    });
    for (size_t k = 0; k < n; ++k) order_of_work[k] = uint32_t(k);
    auto area = [&](uint32_t k) { return int64_t(regions[k].width) * int64_t(regions[k].height); };
    // Each group's per-pixel passes (coverage, shrink-wrap, outline, wash,
    // detail, combine, billboard) visit its rectangle: charged before any runs.
    uint64_t group_pixels = 0;
    for (size_t k = 0; k < n; ++k) group_pixels += uint64_t(std::max<int64_t>(area(uint32_t(k)), 0));
    if (Status s = raster::charge(budget, group_pixels * uint64_t(how.samples)); !s) return s;
    // Largest first, equal areas in group order (a stable sort's order,
    // without its buffer).
    std::sort(order_of_work.begin(), order_of_work.end(), [&](uint32_t a, uint32_t b) {
        const int64_t sa = area(a), sb = area(b);
        return sa != sb ? sa > sb : a < b;
    });
    std::vector<BlobOut>& outs = ws.outs;
    outs.resize(n);
    std::vector<BlobStageTimes>& worker_times = ws.worker_times;
    worker_times.assign(size_t(pool.size()), BlobStageTimes{});
    std::vector<Scratch>& scratch = ws.scratch;
    if (scratch.size() < size_t(pool.size())) scratch.resize(size_t(pool.size()));
    std::vector<BlobGroupPasses> group_passes(passes ? n : 0);
    pool.run(uint32_t(n + 1), [&](uint32_t j, int worker) {
        if (j == 0) return render_structure();
        const uint32_t k = order_of_work[j - 1];
        render_blob(sh, k, regions[k], plan ? &plan->shapes[k] : nullptr, scratch[size_t(worker)],
                    worker_times[size_t(worker)], passes ? &group_passes[k] : nullptr, outs[k]);
    });
    equalize(scratch, ws.most);
    if (!structure_status) return structure_status;
    frame.times.structure = structure_seconds;
    // The visible groups' billboards, moved here to be composited (and back
    // to their groups after, so their storage is kept).
    std::vector<Billboard>& billboards = ws.billboards;
    std::vector<uint32_t>& billboard_group = ws.billboard_group;
    std::vector<int64_t>& billboard_of = ws.billboard_of;
    billboards.clear();
    billboard_group.clear();
    billboard_of.assign(n, -1);
    // The groups' own branches (attach.hpp), in group order, with the group's
    // id and, per id, its billboard's depth.
    std::vector<plant::Segment>& pieces = ws.pieces;
    std::vector<uint32_t>&piece_source = ws.piece_source, &piece_object = ws.piece_object;
    std::vector<float>& push_depth = ws.push_depth;
    pieces.clear();
    piece_source.clear();
    piece_object.clear();
    push_depth.clear();
    for (size_t k = 0; k < n; ++k) {
        if (!outs[k].status) return outs[k].status;
        if (!outs[k].visible) continue;
        if (!outs[k].pieces.empty()) {
            const uint32_t id = outs[k].billboard.id;
            if (push_depth.size() <= id) push_depth.resize(size_t(id) + 1, 0.0f);
            push_depth[id] = outs[k].billboard.depth;
            pieces.insert(pieces.end(), outs[k].pieces.begin(), outs[k].pieces.end());
            piece_source.insert(piece_source.end(), outs[k].piece_source.begin(), outs[k].piece_source.end());
            piece_object.resize(pieces.size(), id);
        }
        billboard_of[k] = int64_t(billboards.size());
        billboards.push_back(std::move(outs[k].billboard));
        billboard_group.push_back(uint32_t(k));
        if (passes) passes->groups.push_back(std::move(group_passes[k]));
    }
    // Back to their groups on every way out from here.
    struct GiveBack {
        std::vector<Billboard>& billboards;
        const std::vector<uint32_t>& group;
        std::vector<BlobOut>& outs;
        ~GiveBack() {
            for (size_t j = 0; j < billboards.size(); ++j)
                outs[group[j]].billboard = std::move(billboards[j]);
            billboards.clear();
        }
    } give_back{billboards, billboard_group, outs};
    for (const BlobStageTimes& w : worker_times) {
        frame.times.group_render += w.group_render;
        frame.times.shrink_wrap += w.shrink_wrap;
        frame.times.spline += w.spline;
        frame.times.geometry += w.geometry;
        frame.times.shading += w.shading;
        frame.times.combine += w.combine;
        frame.times.outline += w.outline;
        frame.times.attach += w.attach;
    }
    since(t);
    if (!pieces.empty()) {
        if (Status s = draw_attached(scene, pieces, piece_source, piece_object, push_depth, camera, options,
                                     sg, image, pool, budget, &ws.attach, how.samples, layer);
            !s)
            return s;
        if (passes) structure_pass();
        frame.times.attach += since(t);
    }
    // The structure's depth (with the attached branches), if any.
    const raster::GBuffer* structure_depth = sg.width > 0 && sg.height > 0 ? &sg : nullptr;
    std::vector<size_t>& order = ws.order;
    if (plan) {
        // The animation's order and cross-fades.
        order.clear();
        for (uint32_t k : plan->order)
            if (k < n && billboard_of[k] >= 0) order.push_back(size_t(billboard_of[k]));
        if (order.size() != billboards.size())
            return make_error(ErrorKind::Internal, "frame plan: the order misses a visible blob");
        for (const BlobFade& f : plan->fades)
            if (f.front < n && f.under < n && billboard_of[f.front] >= 0 && billboard_of[f.under] >= 0)
                billboards[size_t(billboard_of[f.front])].fade_under.push_back(
                    {uint32_t(billboard_of[f.under]), f.s});
    } else {
        painter_order(billboards, order);
    }
    composite(billboards, order, structure_depth, image, pool, layer);
    if (how.trace)
        trace_composite(billboards, order, structure_depth, camera.width, camera.height, *how.trace, pool);
    // The blobs' infos in painter's order (copied over the kept ones, whose
    // storage is reused).
    frame.blobs.resize(order.size());
    for (size_t i = 0; i < order.size(); ++i) frame.blobs[i] = outs[billboard_group[order[i]]].info;
    frame.times.composite = since(t);
    frame.times.total = std::chrono::duration<double>(Clock::now() - t0).count();
    return {};
}

Result<std::vector<BlobShape>> blob_shapes(const BlobScene& scene, const BlobOptions& options,
                                           const raster::Camera& camera, raster::ThreadPool& pool,
                                           raster::WorkBudget* budget, BlobWorkspace* kept_workspace) {
    if (Status s = validate_blob_options(options); !s) return s.error();
    std::optional<BlobWorkspace> own;
    BlobWorkspace& workspace = kept_workspace ? *kept_workspace : own.emplace();
    if (!workspace.kept) workspace.kept = std::make_unique<BlobWorkspace::Kept>();
    BlobWorkspace::Kept& ws = *workspace.kept;
    raster::ClipMesh& tree = ws.tree; // the next frame transforms its own again
    raster::transform(scene.mesh.mesh, camera, pool, tree);
    if (!tree.status) return tree.status.error();
    const size_t n = scene.leafy.size();
    const int pad = int(std::ceil(frame_outline_widths(options, camera).second)) + 3; // render_blobs' regions
    std::vector<BlobShape> out(n);
    std::vector<Status> status(n);
    std::vector<Scratch>& scratch = ws.scratch;
    if (scratch.size() < size_t(pool.size())) scratch.resize(size_t(pool.size()));
    pool.run(uint32_t(n), [&](uint32_t k, int worker) {
        raster::Rect region = group_screen_rect(tree, scene, k, pad);
        BlobShape& b = out[k];
        b.id = scene.grouping.groups[scene.leafy[k]].id;
        if (region.width <= 0) return;
        Wrap w;
        GroupKeep keep; // the shape only: the coverage, tile by tile when the group allows
        keep.gbuffer = scene.triangles[k].size() > raster::limits::kBatchTriangles;
        keep.barycentrics = false;
        status[k] = wrap_group(tree, scene.triangles[k], scene.mesh.closed_leaves, region, pad, options, true,
                               keep, scratch[size_t(worker)], w, budget);
        if (!status[k] || !w.on_screen) return;
        const glm::vec2 origin(float(region.x), float(region.y));
        const auto peaks = peak_centres(w.sw.points, w.centre);
        b.visible = true;
        b.depth = w.depth;
        b.centre = w.centre + origin;
        for (const glm::vec2& p : w.sw.points) b.points.push_back(p + origin);
        for (size_t i = 0; i < 3; ++i) b.peaks[i] = peaks[i] + origin;
    });
    for (const Status& s : status)
        if (!s) return s.error();
    return out;
}

} // namespace canopy::npr::blobs
