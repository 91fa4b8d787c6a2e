#include "npr/regions/render_regions.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

#include "npr/regions/clusters.hpp"
#include "npr/regions/facing.hpp"
#include "npr/regions/limits.hpp"
#include "npr/regions/lookup.hpp"
#include "npr/regions/slf.hpp"
#include "npr/regions/synthesis.hpp"
#include "plant/mesher.hpp"
#include "raster/gbuffer.hpp"
#include "raster/limits.hpp"
#include "raster/rasterizer.hpp"
#include "raster/samples.hpp"
#include "raster/shade.hpp"

namespace canopy::npr::regions {
namespace {

constexpr int kRowsPerItem = 32;

// Runs fn(first_pixel, count) over the frame in row bands.
template <typename Fn>
void for_bands(const raster::GBuffer& g, raster::ThreadPool& pool, Fn fn) {
    const uint32_t bands = uint32_t((g.height + kRowsPerItem - 1) / kRowsPerItem);
    pool.run(bands, [&](uint32_t b, int) {
        const int y0 = int(b) * kRowsPerItem, y1 = std::min(g.height, y0 + kRowsPerItem);
        fn(size_t(y0) * size_t(g.width), size_t(y1 - y0) * size_t(g.width));
    });
}

// Flat branch paint: per triangle (front, back) colours, lit or shaded by
// the sign of the face normal . light.
struct BranchPaint {
    uint32_t id = 0;
    const uint32_t *front = nullptr, *back = nullptr;
    size_t count = 0; // triangles
};

// Fills `front` and `back` (per triangle) and returns the paint over them.
BranchPaint branch_paint(const raster::Mesh& mesh, uint32_t branch_id, const RegionOptions& o,
                         glm::dvec3 light, std::vector<uint32_t>& front, std::vector<uint32_t>& back);

// Resolves a per-object table (index 0 = empty) into a new frame-sized
// image; with `branches`, their pixels are painted in the same pass over
// the band (the id buffer read once while it is in cache).
raster::ImageRGBA8 resolve(const raster::GBuffer& g, const std::vector<uint32_t>& table,
                           raster::ThreadPool& pool, bool scalar, const BranchPaint* branches = nullptr) {
    raster::ImageRGBA8 img(g.width, g.height);
    for_bands(g, pool, [&](size_t first, size_t count) {
        resolve_ids(g.id.data() + first, count, table.data(), uint32_t(table.size()),
                    img.pixels.data() + 4 * first, scalar);
        if (!branches) return;
        const size_t nt = branches->count;
        for (size_t i = first; i < first + count; ++i) {
            if (g.id[i] != branches->id) continue;
            const uint32_t p = g.prim[i];
            const size_t t = size_t((p & ~raster::kBackFaceBit) - 1);
            if (t >= nt) continue;
            std::memcpy(&img.pixels[4 * i],
                        (p & raster::kBackFaceBit) ? &branches->back[t] : &branches->front[t], 4);
        }
    });
    return img;
}

// The frame straight from the rasterizer's tiles, while they are in cache:
// the same bytes as rasterize + resolve (+ the palette branches), without a
// G-buffer written and read back. An untouched tile stays transparent (the
// image starts so). With `counts`, each worker counts its leaves' pixels.
struct ResolveTiles final : raster::TileConsumer {
    const std::vector<uint32_t>* table = nullptr;
    const BranchPaint* branches = nullptr;
    raster::ImageRGBA8* img = nullptr;
    std::vector<std::vector<uint32_t>>* counts = nullptr; // [worker][leaf]
    bool scalar = false;

    // Row r of the tile into `out` (pixels nothing was drawn on left as
    // they are) and each pixel's id into `ids` (0 where empty).
    void row(const raster::TileView& v, int r, uint8_t* out, uint32_t* ids) const {
        // Without palette branches no id is watched (0 never reaches the pass).
        const uint32_t watch = branches ? branches->id : 0u;
        const uint32_t* prim = v.prim + size_t(r) * v.stride;
        const uint32_t* id = v.id + size_t(r) * v.stride;
        // A tile's id is kept only where a triangle was drawn.
        const bool branch_row = resolve_tile_row(id, prim, size_t(v.width), table->data(),
                                                 uint32_t(table->size()), out, ids, watch, scalar);
        if (!branches || !branch_row) return;
        const size_t nt = branches->count;
        for (int j = 0; j < v.width; ++j) {
            if (ids[j] != branches->id) continue;
            const size_t t = size_t((prim[j] & ~raster::kBackFaceBit) - 1);
            if (t >= nt) continue;
            std::memcpy(out + 4 * size_t(j),
                        (prim[j] & raster::kBackFaceBit) ? &branches->back[t] : &branches->front[t], 4);
        }
    }
    void count(const uint32_t* ids, int n, int worker) const {
        if (!counts) return;
        // By runs: a leaf covers whole spans of a row.
        const size_t nl = table->size() - 1;
        std::vector<uint32_t>& c = (*counts)[size_t(worker)];
        uint32_t cur = ids[0], run = 0;
        for (int j = 0; j < n; ++j) {
            if (ids[j] == cur) {
                ++run;
                continue;
            }
            if (cur >= 1 && cur <= nl) c[cur - 1] += run;
            cur = ids[j];
            run = 1;
        }
        if (cur >= 1 && cur <= nl) c[cur - 1] += run;
    }

    void consume(const raster::TileView& v) const override {
        if (!v.prim) return;
        uint32_t ids[raster::limits::kTileSize];
        for (int r = 0; r < v.height; ++r) {
            row(v, r, img->at(v.x, v.y + r), ids);
            count(ids, v.width, v.worker);
        }
    }

    // Multisampled: each sample's row resolved apart (a table lookup is
    // the whole of a leaf's shading), then each pixel's samples averaged
    // (raster::SampleSum; empty samples transparent, as the frame starts).
    // The leaves' pixel counts are the first sample's.
    bool takes_samples() const override { return true; }
    void consume_samples(std::span<const raster::TileView> v) const override {
        constexpr int kT = raster::limits::kTileSize;
        uint8_t rows[raster::limits::kMaxSamples][kT * 4];
        uint32_t ids[raster::limits::kMaxSamples][kT];
        const int S = int(v.size()), w = v[0].width;
        for (int r = 0; r < v[0].height; ++r) {
            for (int k = 0; k < S; ++k) {
                std::memset(rows[k], 0, size_t(w) * 4);
                row(v[size_t(k)], r, rows[k], ids[k]);
            }
            count(ids[0], w, v[0].worker);
            uint8_t* out = img->at(v[0].x, v[0].y + r);
            for (int j = 0; j < w; ++j) {
                const uint8_t* c0 = rows[0] + 4 * size_t(j);
                bool same = true;
                for (int k = 1; k < S && same; ++k) same = std::memcmp(rows[k] + 4 * size_t(j), c0, 4) == 0;
                if (same) {
                    std::memcpy(out + 4 * size_t(j), c0, 4);
                    continue;
                }
                raster::SampleSum sum;
                for (int k = 0; k < S; ++k) sum.add(rows[k] + 4 * size_t(j), 1);
                sum.resolve(uint32_t(S), out + 4 * size_t(j));
            }
        }
    }
};

glm::vec3 rgb(Rgb8 c) {
    return glm::vec3(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f);
}

BranchPaint branch_paint(const raster::Mesh& mesh, uint32_t branch_id, const RegionOptions& o,
                         glm::dvec3 light, std::vector<uint32_t>& front, std::vector<uint32_t>& back) {
    const size_t nt = mesh.triangle_count();
    front.assign(nt, 0);
    back.assign(nt, 0);
    const glm::vec3 lit = rgb(o.branch_color), dark = lit * o.branch_shade;
    const uint32_t lit_c = pack_rgba(lit), dark_c = pack_rgba(dark);
    for (size_t t = 0; t < nt; ++t) {
        if (mesh.object_of(t) != branch_id) continue;
        const glm::dvec3 a = mesh.positions[mesh.indices[3 * t]], b = mesh.positions[mesh.indices[3 * t + 1]],
                         c = mesh.positions[mesh.indices[3 * t + 2]];
        const double d = glm::dot(glm::cross(b - a, c - a), light);
        front[t] = d > 0.0 ? lit_c : dark_c;
        back[t] = d < 0.0 ? lit_c : dark_c;
    }
    return {branch_id, front.data(), back.data(), nt};
}

raster::LightSet bark_lights(glm::dvec3 light) {
    raster::LightSet s;
    s.ambient = glm::vec3(0.3f);
    raster::Light key;
    key.vector = glm::vec3(light);
    key.diffuse = 0.75f;
    key.specular = 0.05f;
    s.lights = {key};
    return s;
}

// Returns how many tree pixels fell outside the painting (cut off).
size_t over_background(const raster::ImageRGBA8& tree, const RegionOptions& o, raster::ImageRGBA8& out) {
    out = *o.background;
    size_t cut = 0;
    for (int y = 0; y < tree.height; ++y) {
        const int by = y + o.background_y;
        for (int x = 0; x < tree.width; ++x) {
            const int bx = x + o.background_x;
            const uint8_t* s = tree.at(x, y);
            if (s[3] == 0) continue;
            if (by < 0 || by >= out.height || bx < 0 || bx >= out.width) {
                ++cut;
                continue;
            }
            uint8_t* d = out.at(bx, by);
            if (s[3] == 255) {
                std::memcpy(d, s, 4);
                continue;
            }
            raster::blend_over(s, d); // a multisampled edge over the painting
        }
    }
    return cut;
}

} // namespace

Status validate_region_options(const RegionOptions& o) {
    if (!(o.facing_rate >= 0.0 && o.facing_rate <= 1.0))
        return make_error(ErrorKind::InvalidInput,
                          "regions: facing rate must be in [0, 1], got " + std::to_string(o.facing_rate));
    if (!std::isfinite(o.light_latitude) || !std::isfinite(o.light_longitude))
        return make_error(ErrorKind::InvalidInput, "regions: light latitude and longitude must be finite");
    if (!(o.branch_shade >= 0.0f && o.branch_shade <= 1.0f))
        return make_error(ErrorKind::InvalidInput,
                          "regions: branch shade must be in [0, 1], got " + std::to_string(o.branch_shade));
    if (o.background &&
        (o.background->width <= 0 || o.background->height <= 0 ||
         o.background->pixels.size() != size_t(o.background->width) * size_t(o.background->height) * 4))
        return make_error(ErrorKind::InvalidInput, "regions: the background image is empty or malformed");
    return validate_layers(o.layers);
}

// The source mesh with leaf i = object i + 1, bark = `branch_id` (0 when
// hidden), and each leaf's vertices turned as face_leaves turns its frame.
Result<raster::Mesh> source_geometry(const plant::TreeModel& model, SourceMesh src, glm::dvec3 eye,
                                     double rate, uint32_t branch_id) {
    const raster::Mesh& in = *src.mesh;
    const std::vector<int32_t>& tl = *src.triangle_leaf;
    const size_t nt = in.triangle_count();
    if (tl.size() != nt)
        return make_error(ErrorKind::InvalidInput, "regions: the source mesh has " + std::to_string(nt) +
                                                       " triangles but " + std::to_string(tl.size()) +
                                                       " leaf entries");
    raster::Mesh m = in;
    m.object_ids.assign(nt, branch_id);
    // Vertex -> leaf (components are by shared position, so a vertex is in
    // one leaf at most; -1 = bark).
    std::vector<int32_t> vertex_leaf(m.positions.size(), -1);
    for (size_t t = 0; t < nt; ++t) {
        const int32_t leaf = tl[t];
        if (leaf < -1 || leaf >= int32_t(model.leaves.size()))
            return make_error(ErrorKind::InvalidInput, "regions: triangle " + std::to_string(t) +
                                                           " names leaf " + std::to_string(leaf) + " of " +
                                                           std::to_string(model.leaves.size()));
        if (leaf < 0) continue;
        m.object_ids[t] = uint32_t(leaf) + 1;
        for (int k = 0; k < 3; ++k) {
            const uint32_t v = m.indices[3 * t + size_t(k)];
            if (v < vertex_leaf.size()) vertex_leaf[v] = leaf;
        }
    }
    if (!(rate > 0.0)) return m;
    std::vector<LeafTurn> turns(model.leaves.size());
    for (size_t i = 0; i < turns.size(); ++i) turns[i] = leaf_turn(model.leaves[i], eye, rate);
    const bool normals = m.normals.size() == m.positions.size();
    for (size_t v = 0; v < m.positions.size(); ++v) {
        if (vertex_leaf[v] < 0) continue;
        const plant::Leaf& leaf = model.leaves[size_t(vertex_leaf[v])];
        const LeafTurn& t = turns[size_t(vertex_leaf[v])];
        m.positions[v] = glm::vec3(leaf.position + turn(t, glm::dvec3(m.positions[v]) - leaf.position));
        if (normals) m.normals[v] = glm::vec3(turn(t, glm::dvec3(m.normals[v])));
    }
    return m;
}

namespace {

// The spherical SLF compares every leaf with every cluster of each generation.
Status check_pairs(size_t nl, const plant::Clusters& clusters) {
    uint64_t pairs = 0;
    for (const auto& level : clusters.levels) pairs += uint64_t(nl) * uint64_t(level.size());
    if (pairs > limits::kMaxSphericalPairs)
        return make_error(ErrorKind::LimitExceeded,
                          "regions: " + std::to_string(nl) + " leaves against their clusters make " +
                              std::to_string(pairs) +
                              " leaf-cluster pairs for the spherical shading, more than " +
                              std::to_string(limits::kMaxSphericalPairs) + " (npr/regions/limits.hpp)");
    return {};
}

} // namespace

Result<RegionShading> prepare_region_shading(const plant::TreeModel& tree) {
    RegionShading s;
    s.leaves = tree.leaves.size();
    s.clusters = region_clusters(tree);
    if (Status st = check_pairs(s.leaves, s.clusters); !st) return st.error();
    s.fixed = slf_fixed(tree, s.clusters);
    return s;
}

Result<RegionGeometry> prepare_region_geometry(const plant::TreeModel& model, const RegionOptions& options,
                                               const raster::Camera& camera, SourceMesh source,
                                               const plant::TreeModel* shading_tree,
                                               const RegionShading* shading, raster::ThreadPool* pool) {
    if (Status s = validate_region_options(options); !s) return s.error();
    const size_t nl = model.leaves.size();
    if (nl >= 0x7ffffff0u) return make_error(ErrorKind::LimitExceeded, "regions: too many leaves");
    if (shading_tree && shading_tree->leaves.size() != nl)
        return make_error(ErrorKind::InvalidInput, "regions: the shading tree has " +
                                                       std::to_string(shading_tree->leaves.size()) +
                                                       " leaves, the drawn one " + std::to_string(nl));
    if (shading && (shading->leaves != nl || shading->fixed.leaves != nl))
        return make_error(ErrorKind::InvalidInput, "regions: the prepared shading has " +
                                                       std::to_string(shading->leaves) +
                                                       " leaves, the tree " + std::to_string(nl));
    RegionGeometry geo;
    geo.eye = glm::dvec3(camera.eye);
    geo.view = camera.view;
    geo.facing_rate = options.facing_rate;
    geo.branches = options.branches;
    // Geometry: leaf i = object i + 1, every branch = object nl + 1.
    geo.branch_id = uint32_t(nl) + 1;

    // Two independent halves: the drawn tree faced and meshed, and the SLF
    // basis of the shading tree. With two workers they run side by side.
    const bool side_by_side = pool && pool->size() > 1;
    Status geometry_status, shading_status;
    const auto geometry = [&] {
        geo.faced = face_leaves(model, geo.eye, options.facing_rate);
        if (source.given()) {
            auto m = source_geometry(model, source, geo.eye, options.facing_rate,
                                     options.branches == BranchStyle::Hidden ? 0u : geo.branch_id);
            if (!m) {
                geometry_status = m.error();
                return;
            }
            geo.mesh = std::move(*m);
            return;
        }
        plant::MeshOptions mo;
        mo.leaf_thickness = 0.0;
        mo.texture_size = options.branches == BranchStyle::Photoreal ? 128 : 0;
        mo.leaf_object.resize(nl);
        for (size_t i = 0; i < nl; ++i) mo.leaf_object[i] = uint32_t(i) + 1;
        mo.segment_object.assign(model.segments.size(),
                                 options.branches == BranchStyle::Hidden ? 0u : geo.branch_id);
        auto tm = plant::mesh_tree(geo.faced, mo);
        if (!tm) {
            geometry_status = tm.error();
            return;
        }
        geo.mesh = std::move(tm->mesh);
    };
    const auto shade = [&] {
        // The shading tree as faced (face_leaves is a pure function, so a
        // copy of its own beside the meshing gives the same leaves).
        plant::TreeModel own;
        const plant::TreeModel* shaded = &geo.faced;
        if (shading_tree || side_by_side) {
            own = face_leaves(shading_tree ? *shading_tree : model, geo.eye, options.facing_rate);
            shaded = &own;
        }
        if (shading) {
            geo.clusters = shading->clusters;
            geo.slf_basis = slf_basis(shading->fixed, *shaded, geo.clusters, camera);
            return;
        }
        geo.clusters = region_clusters(*shaded);
        if (Status s = check_pairs(nl, geo.clusters); !s) {
            shading_status = s;
            return;
        }
        geo.slf_basis = slf_basis(*shaded, geo.clusters, camera);
    };
    if (side_by_side) {
        pool->run(2, [&](uint32_t k, int) { k == 0 ? geometry() : shade(); });
    } else {
        geometry();
        shade();
    }
    if (!shading_status) return shading_status.error();
    if (!geometry_status) return geometry_status.error();
    return geo;
}

Result<RegionFrame> render_regions(const plant::TreeModel& model, const RegionOptions& options,
                                   const raster::Camera& camera, raster::ThreadPool& pool, SourceMesh source,
                                   RegionPasses* passes, const RegionRenderOptions& render) {
    auto geo =
        prepare_region_geometry(model, options, camera, source, render.shading_tree, render.shading, &pool);
    if (!geo) return geo.error();
    return render_regions(*geo, options, camera, pool, passes, render);
}

Result<RegionFrame> render_regions(const plant::TreeModel& model, const RegionOptions& options,
                                   const raster::Camera& camera, raster::ThreadPool& pool,
                                   RegionPasses* passes, const RegionRenderOptions& render) {
    auto geo =
        prepare_region_geometry(model, options, camera, {}, render.shading_tree, render.shading, &pool);
    if (!geo) return geo.error();
    return render_regions(*geo, options, camera, pool, passes, render);
}

Result<RegionFrame> render_regions(const RegionGeometry& geo, const RegionOptions& options,
                                   const raster::Camera& camera, raster::ThreadPool& pool,
                                   RegionPasses* passes, const RegionRenderOptions& render) {
    if (Status s = validate_region_options(options); !s) return s.error();
    if (glm::dvec3(camera.eye) != geo.eye)
        return make_error(ErrorKind::InvalidInput,
                          "regions: the camera's eye is not the one the geometry was prepared for");
    if (camera.view != geo.view)
        return make_error(ErrorKind::InvalidInput,
                          "regions: the camera's view is not the one the geometry was prepared for");
    if (options.facing_rate != geo.facing_rate)
        return make_error(ErrorKind::InvalidInput,
                          "regions: the facing rate is not the one the geometry was prepared for");
    if (options.branches != geo.branches)
        return make_error(ErrorKind::InvalidInput,
                          "regions: the branch style is not the one the geometry was prepared for");
    const bool scalar = render.scalar_reference;
    const plant::TreeModel& faced = geo.faced;
    const size_t nl = faced.leaves.size();
    RegionFrame frame;
    frame.leaves = nl;
    frame.light = light_direction(options.light_latitude, options.light_longitude,
                                  options.light_relative_to_camera ? &camera : nullptr);
    std::optional<RegionScratch> own_scratch;
    RegionScratch& sc = render.scratch ? *render.scratch : own_scratch.emplace();
    raster::ImageRGBA8& out = render.image ? *render.image : frame.image;

    // Per leaf: SLFs, masks, colours.
    SlfTable& slfs = sc.slfs;
    slfs_for_light(geo.slf_basis, frame.light, slfs);
    std::vector<std::vector<float>> masks;
    std::vector<uint32_t>& colours = sc.colours;
    leaf_colours(options, slfs, colours, passes || render.trace_leaves ? &masks : nullptr);

    const uint32_t branch_id = geo.branch_id;
    frame.triangles = geo.mesh.triangle_count();
    raster::ClipMesh& cm = sc.clip;
    raster::transform(geo.mesh, camera, pool, cm);
    raster::DrawOptions dopt;
    dopt.scalar_reference = scalar;
    dopt.budget = render.budget;
    dopt.scratch = &sc.draw;
    dopt.samples = render.samples;
    // Only the photoreal bark is shaded (and so interpolated).
    dopt.barycentrics = options.branches == BranchStyle::Photoreal;

    // Leaves (and transparent empties) by table; then branches.
    std::vector<uint32_t>& table = sc.table;
    table.resize(nl + 1);
    table[0] = 0;
    std::copy(colours.begin(), colours.end(), table.begin() + 1);
    BranchPaint paint;
    if (options.branches == BranchStyle::Palette)
        paint = branch_paint(geo.mesh, branch_id, options, frame.light, sc.branch_front, sc.branch_back);

    // The passes: SLFs and masks as grey images over one-sample ids, the
    // frame itself (`composite`, before any painting) and the colour shares.
    const auto fill_passes = [&](const raster::GBuffer& g, const raster::ImageRGBA8& composite) {
        // Empty pixels of the grey passes: opaque dark blue, told apart from black (an SLF's 0).
        const uint32_t empty = pack_rgba(glm::vec3(0.16f, 0.18f, 0.32f));
        auto grey_pass = [&](const std::string& name, const std::vector<float>& v) {
            std::vector<uint32_t> t(nl + 1, empty);
            for (size_t i = 0; i < nl; ++i) t[i + 1] = pack_grey(v[i]);
            passes->images.push_back({name, resolve(g, t, pool, scalar)});
        };
        grey_pass("slf_diffuse", slfs.values[size_t(Slf::Diffuse)][0]);
        for (Slf s : {Slf::Spherical, Slf::Centre, Slf::Age, Slf::View})
            for (int gen = 1; gen <= kGenerations; ++gen)
                grey_pass("slf_" + std::string(slf_name(s)) + "_g" + std::to_string(gen),
                          slfs.values[size_t(s)][size_t(gen - 1)]);
        for (size_t k = 0; k < masks.size(); ++k) {
            std::string name = options.layers[k].name;
            for (char& c : name)
                if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'))) c = '_';
            grey_pass("mask_" + std::to_string(k + 1) + "_" + name, masks[k]);
        }
        passes->images.push_back({"composite", composite});
        std::vector<uint32_t> pixels(nl, 0);
        for (uint32_t id : g.id)
            if (id >= 1 && id <= nl) ++pixels[id - 1];
        passes->shares = paint_shares(masks, pixels);
    };

    // The per-leaf trace, each leaf's pixels counted in a one-sample G-buffer.
    const auto trace_from = [&](const raster::GBuffer& g) {
        frame.leaf_layer = dominant_layers(masks, nl);
        frame.leaf_colour = colours;
        frame.leaf_pixels.assign(nl, 0);
        for (uint32_t id : g.id)
            if (id >= 1 && id <= nl) ++frame.leaf_pixels[id - 1];
    };

    // Most frames need nothing of the G-buffer but this one lookup: resolved
    // tile by tile as the rasterizer finishes each. A multisampled frame is
    // always made so (its passes from a one-sample G-buffer beside it).
    if ((!passes || render.samples > 1) && options.branches != BranchStyle::Photoreal &&
        frame.triangles <= raster::limits::kBatchTriangles) {
        // Drawn straight into the output unless it goes over a painting.
        raster::ImageRGBA8& img = options.background ? sc.tree : out;
        img.width = camera.width;
        img.height = camera.height;
        img.pixels.assign(size_t(camera.width) * size_t(camera.height) * 4, 0); // untouched tiles stay clear
        std::vector<std::vector<uint32_t>> counts;
        if (render.trace_leaves) counts.assign(size_t(pool.size()), std::vector<uint32_t>(nl, 0));
        ResolveTiles tiles;
        tiles.table = &table;
        tiles.branches = options.branches == BranchStyle::Palette ? &paint : nullptr;
        tiles.img = &img;
        tiles.counts = render.trace_leaves ? &counts : nullptr;
        tiles.scalar = scalar;
        if (Status s = raster::rasterize_tiles(cm, dopt, tiles, pool); !s) return s.error();
        if (render.trace_leaves) {
            frame.leaf_layer = dominant_layers(masks, nl);
            frame.leaf_colour = colours;
            frame.leaf_pixels.assign(nl, 0);
            for (const auto& c : counts)
                for (size_t i = 0; i < nl; ++i) frame.leaf_pixels[i] += c[i];
        }
        if (passes) {
            raster::GBuffer own;
            raster::GBuffer& g = render.gbuffer ? *render.gbuffer : own;
            raster::DrawOptions one = dopt;
            one.samples = 1;
            if (Status s = raster::rasterize(cm, one, g, pool); !s) return s.error();
            fill_passes(g, img);
        }
        if (options.background) frame.cut_pixels = over_background(img, options, out);
        return frame;
    }

    // Multisampled photoreal bark: one multisampled Phong draw in which the
    // leaves are flat paint (their table colours, unlit) and only the
    // branches are lit, resolved per pixel like any multisampled frame. The
    // passes and the leaves' pixel counts come from a one-sample G-buffer
    // beside it (pixel centres).
    if (render.samples > 1 && options.branches == BranchStyle::Photoreal &&
        frame.triangles <= raster::limits::kBatchTriangles) {
        raster::ImageRGBA8& img = options.background ? sc.tree : out;
        raster::ShadeOptions so;
        so.scalar_reference = scalar;
        so.flat_colours = table; // branch_id (nl + 1) is past it: lit
        if (Status s = raster::render_phong(cm, dopt, bark_lights(frame.light), so, img, pool); !s)
            return s.error();
        if (passes || render.trace_leaves) {
            raster::GBuffer own;
            raster::GBuffer& g = render.gbuffer ? *render.gbuffer : own;
            raster::DrawOptions one = dopt;
            one.samples = 1;
            if (Status s = raster::rasterize(cm, one, g, pool); !s) return s.error();
            if (passes) fill_passes(g, img);
            if (render.trace_leaves) trace_from(g);
        }
        if (options.background) frame.cut_pixels = over_background(img, options, out);
        return frame;
    }

    if (render.samples != 1)
        return make_error(ErrorKind::InvalidInput, "regions: a frame of more than " +
                                                       std::to_string(raster::limits::kBatchTriangles) +
                                                       " triangles is drawn at one sample per pixel, not " +
                                                       std::to_string(render.samples));
    raster::GBuffer own;
    raster::GBuffer& g = render.gbuffer ? *render.gbuffer : own;
    if (Status s = raster::rasterize(cm, dopt, g, pool); !s) return s.error();
    raster::ImageRGBA8 img =
        resolve(g, table, pool, scalar, options.branches == BranchStyle::Palette ? &paint : nullptr);
    if (options.branches == BranchStyle::Photoreal) {
        raster::ImageRGBA8 bark;
        raster::ShadeOptions so;
        so.scalar_reference = scalar;
        raster::shade_phong(cm, g, bark_lights(frame.light), so, bark, pool);
        for (size_t i = 0; i < g.id.size(); ++i)
            if (g.id[i] == branch_id) std::memcpy(&img.pixels[4 * i], &bark.pixels[4 * i], 4);
    }

    if (passes) fill_passes(g, img);

    if (render.trace_leaves) trace_from(g);

    if (options.background)
        frame.cut_pixels = over_background(img, options, out);
    else
        out = std::move(img);
    return frame;
}

} // namespace canopy::npr::regions
