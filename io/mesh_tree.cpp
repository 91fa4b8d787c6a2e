#include "io/mesh_tree.hpp"

#include "io/nearest_segment.hpp"

#include "core/text.hpp"

#include "io/limits.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <numeric>
#include <queue>
#include <tuple>

namespace canopy::io {
namespace {

using limits::kMaxNearestWork;
using limits::kMaxRings;

struct UnionFind {
    std::vector<uint32_t> p;
    explicit UnionFind(size_t n) : p(n) { std::iota(p.begin(), p.end(), 0u); }
    uint32_t find(uint32_t x) {
        while (p[x] != x) x = p[x] = p[p[x]];
        return x;
    }
    void join(uint32_t a, uint32_t b) {
        a = find(a);
        b = find(b);
        if (a == b) return;
        if (a < b)
            p[b] = a; // the smaller index is the root: deterministic
        else
            p[a] = b;
    }
};

glm::dvec3 dv(glm::vec3 v) {
    return glm::dvec3(v);
}

// Any unit vector perpendicular to unit `h`.
glm::dvec3 perpendicular(const glm::dvec3& h) {
    glm::dvec3 a = std::abs(h.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    return glm::normalize(glm::cross(a, h));
}

void set_frame(plant::Segment& s) {
    glm::dvec3 d = s.end - s.start;
    double len = glm::length(d);
    s.heading = len > 0.0 ? d / len : glm::dvec3(0, 1, 0);
    s.up = perpendicular(s.heading);
    s.left = glm::cross(s.up, s.heading);
}

} // namespace

const char* leaf_rule_name(LeafRule rule) {
    switch (rule) {
    case LeafRule::Override:
        return "leaf_materials";
    case LeafRule::Material:
        return "material name";
    case LeafRule::Group:
        return "group name";
    case LeafRule::Object:
        return "object name";
    case LeafRule::Alpha:
        return "texture alpha";
    case LeafRule::Geometry:
        return "geometry";
    }
    return "?";
}

int leaf_word_vote(const std::string& name) {
    // Fruit hangs in the crown with the leaves (a blob's detail, a leaf's
    // colour region), never on the branch skeleton.
    static const char* const leaf_words[] = {"leaf",   "leaves",  "foliage", "needle", "green",  "frond",
                                             "canopy", "crown",   "blossom", "flower", "petal",  "conifer",
                                             "berry",  "berries", "fruit",   "apple",  "cherry", "acorn"};
    static const char* const bark_words[] = {"bark", "wood", "trunk", "branch",
                                             "stem", "twig", "limb",  "root"};
    std::string n = ascii_lower(name);
    bool leaf = false, bark = false;
    for (const char* w : leaf_words) leaf = leaf || n.find(w) != std::string::npos;
    for (const char* w : bark_words) bark = bark || n.find(w) != std::string::npos;
    if (leaf == bark) return 0;
    return leaf ? 1 : -1;
}

// A closed leaf part (at most 1 % of its edges on one triangle only) bigger
// than options.mass_fraction of the whole mesh is a mass of foliage (a crown
// modelled as one closed surface), not a leaf (cards, open, are leaves
// however big they are or however they join): it is cut
// into cells options.mass_cells to the mesh's largest side, each cell's
// triangles (by centroid) a leaf of their own, numbered in order of their
// first triangle, in the part's place. So the region style colours a crown
// in regions (each piece has its own position and facing) and the blob style
// groups it by the branches the pieces hang on.
template <class Tv>
void split_foliage_masses(const MeshTreeOptions& options, const std::vector<glm::dvec3>& wpos, Tv tv,
                          std::vector<std::vector<uint32_t>>& leaf_tris,
                          std::vector<int32_t>& triangle_leaf) {
    if (wpos.empty() || !(options.mass_fraction > 0.0) || options.mass_cells < 1) return;
    glm::dvec3 lo = wpos[0], hi = wpos[0];
    for (const glm::dvec3& p : wpos) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const double whole = glm::length(hi - lo);
    const glm::dvec3 e = hi - lo;
    const double cell = std::max({e.x, e.y, e.z}) / double(options.mass_cells);
    if (!(whole > 0.0) || !(cell > 0.0)) return;
    std::vector<std::vector<uint32_t>> out;
    for (std::vector<uint32_t>& tris : leaf_tris) {
        glm::dvec3 plo = wpos[tv(tris[0], 0)], phi = plo;
        for (uint32_t t : tris)
            for (int k = 0; k < 3; ++k) {
                plo = glm::min(plo, wpos[tv(t, k)]);
                phi = glm::max(phi, wpos[tv(t, k)]);
            }
        bool mass = glm::length(phi - plo) > options.mass_fraction * whole;
        if (mass) {
            std::map<std::pair<uint32_t, uint32_t>, uint32_t> uses; // edge -> triangles on it
            for (uint32_t t : tris)
                for (int k = 0; k < 3; ++k) {
                    const uint32_t a = tv(t, k), b = tv(t, (k + 1) % 3);
                    ++uses[{std::min(a, b), std::max(a, b)}];
                }
            size_t open = 0;
            for (const auto& [edge, n] : uses) open += n == 1;
            mass = open * 100 <= uses.size();
        }
        if (!mass) {
            out.push_back(std::move(tris));
            continue;
        }
        std::map<std::tuple<int64_t, int64_t, int64_t>, size_t> piece; // cell -> index in out
        for (uint32_t t : tris) {
            const glm::dvec3 c = (wpos[tv(t, 0)] + wpos[tv(t, 1)] + wpos[tv(t, 2)]) / 3.0;
            const glm::dvec3 q = glm::floor((c - lo) / cell);
            const auto key = std::make_tuple(int64_t(q.x), int64_t(q.y), int64_t(q.z));
            auto [it, fresh] = piece.emplace(key, out.size());
            if (fresh) out.emplace_back();
            out[it->second].push_back(t);
        }
    }
    leaf_tris = std::move(out);
    for (size_t i = 0; i < leaf_tris.size(); ++i)
        for (uint32_t t : leaf_tris[i]) triangle_leaf[t] = int32_t(i);
}

Result<MeshTree> mesh_to_tree(const ObjScene& scene, const MeshTreeOptions& options) {
    const raster::Mesh& in = scene.mesh;
    const size_t nt = in.triangle_count();
    MeshTree out;
    out.mesh = in;
    if (scene.triangle_group.size() != nt || scene.triangle_object.size() != nt)
        return make_error(ErrorKind::Internal, "mesh_to_tree: per-triangle names do not match the mesh");
    for (uint32_t i : in.indices)
        if (i >= in.positions.size())
            return make_error(ErrorKind::InvalidInput, "mesh_to_tree: vertex index out of range");
    const int rings = std::clamp(options.rings, 1, kMaxRings);

    // Welded vertices: one id per distinct position (uv and normal seams
    // join; -0 and +0 are one), ids in order of first appearance. Sorted, not
    // mapped: the vertices in position order (ties by index), each run of
    // equal positions one id, then the ids renumbered by the run's first
    // vertex.
    std::vector<uint32_t> weld(in.positions.size());
    std::vector<glm::dvec3> wpos;
    {
        const size_t nv = in.positions.size();
        // Each coordinate as an unsigned key in the float's order (-0 as +0;
        // the reader keeps positions finite), then plain integer sorting.
        auto ordered = [](float f) {
            if (f == 0.0f) f = 0.0f;
            uint32_t b;
            std::memcpy(&b, &f, 4);
            return (b & 0x80000000u) ? ~b : (b | 0x80000000u);
        };
        struct Key {
            uint32_t x, y, z, v;
            bool same_place(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
            bool operator<(const Key& o) const {
                if (x != o.x) return x < o.x;
                if (y != o.y) return y < o.y;
                if (z != o.z) return z < o.z;
                return v < o.v;
            }
        };
        std::vector<Key> keys(nv);
        for (size_t v = 0; v < nv; ++v) {
            const glm::vec3& p = in.positions[v];
            keys[v] = {ordered(p.x), ordered(p.y), ordered(p.z), uint32_t(v)};
        }
        std::sort(keys.begin(), keys.end());
        std::vector<uint32_t> run_first; // per run: its lowest vertex (runs in position order)
        std::vector<uint32_t> run_of(nv);
        for (size_t k = 0; k < nv; ++k) {
            if (k == 0 || !keys[k - 1].same_place(keys[k])) run_first.push_back(keys[k].v);
            run_of[keys[k].v] = uint32_t(run_first.size() - 1);
        }
        std::vector<uint32_t> by_first(run_first.size());
        std::iota(by_first.begin(), by_first.end(), 0u);
        std::sort(by_first.begin(), by_first.end(),
                  [&](uint32_t a, uint32_t b) { return run_first[a] < run_first[b]; });
        std::vector<uint32_t> id_of_run(run_first.size());
        wpos.resize(run_first.size());
        for (size_t i = 0; i < by_first.size(); ++i) {
            id_of_run[by_first[i]] = uint32_t(i);
            wpos[i] = dv(in.positions[run_first[by_first[i]]]);
        }
        for (size_t v = 0; v < nv; ++v) weld[v] = id_of_run[run_of[v]];
    }
    const size_t nw = wpos.size();
    auto tv = [&](size_t t, int k) { return weld[in.indices[3 * t + size_t(k)]]; };

    // 1. Leaf or bark by the rules that need no geometry.
    std::vector<int> material_vote(scene.materials.size(), 0);
    std::vector<uint8_t> material_alpha(in.materials.size(), 0);
    for (size_t m = 0; m < in.materials.size(); ++m) {
        int t = in.materials[m].texture;
        if (t < 0 || size_t(t) >= in.textures.size()) continue;
        const auto& px = in.textures[size_t(t)].rgba;
        for (size_t p = 3; p < px.size() && !material_alpha[m]; p += 4) material_alpha[m] = px[p] < 255;
    }
    std::vector<uint8_t> is_override(scene.materials.size(), 0);
    for (const auto& name : options.leaf_materials) {
        size_t m = 0;
        while (m < scene.materials.size() && scene.materials[m].mtl.name != name) ++m;
        if (m == scene.materials.size())
            return make_error(ErrorKind::InvalidInput,
                              "leaf_materials: the mesh has no material '" + name + "'");
        is_override[m] = 1;
    }
    for (size_t m = 0; m < scene.materials.size(); ++m)
        material_vote[m] = leaf_word_vote(scene.materials[m].mtl.name);
    std::vector<int> group_vote, object_vote;
    for (const auto& g : scene.group_names) group_vote.push_back(leaf_word_vote(g));
    for (const auto& o : scene.object_names) object_vote.push_back(leaf_word_vote(o));

    out.triangle_is_leaf.assign(nt, 0);
    out.triangle_rule.assign(nt, LeafRule::Geometry);
    std::vector<uint8_t> decided(nt, 0);
    for (size_t t = 0; t < nt; ++t) {
        size_t m = in.material_of(t);
        auto decide = [&](int vote, LeafRule rule) {
            if (vote == 0 || decided[t]) return;
            decided[t] = 1;
            out.triangle_is_leaf[t] = vote > 0;
            out.triangle_rule[t] = rule;
        };
        if (!options.leaf_materials.empty()) {
            decide(m < is_override.size() && is_override[m] ? 1 : -1, LeafRule::Override);
            continue;
        }
        if (m < material_vote.size()) decide(material_vote[m], LeafRule::Material);
        decide(group_vote[scene.triangle_group[t]], LeafRule::Group);
        decide(object_vote[scene.triangle_object[t]], LeafRule::Object);
        if (m < material_alpha.size() && material_alpha[m]) decide(1, LeafRule::Alpha);
    }

    // 2. Geometry for the rest: small, flat connected parts are leaves.
    {
        glm::dvec3 lo(0.0), hi(0.0);
        for (size_t w = 0; w < nw; ++w) {
            lo = w ? glm::min(lo, wpos[w]) : wpos[w];
            hi = w ? glm::max(hi, wpos[w]) : wpos[w];
        }
        const double whole = glm::length(hi - lo);
        UnionFind uf(nw);
        for (size_t t = 0; t < nt; ++t)
            if (!decided[t]) {
                uf.join(tv(t, 0), tv(t, 1));
                uf.join(tv(t, 0), tv(t, 2));
            }
        struct Part {
            glm::dvec3 lo{0.0}, hi{0.0}, area{0.0};
            double total = 0.0;
            bool any = false;
        };
        std::map<uint32_t, Part> parts;
        for (size_t t = 0; t < nt; ++t) {
            if (decided[t]) continue;
            Part& p = parts[uf.find(tv(t, 0))];
            glm::dvec3 a = wpos[tv(t, 0)], b = wpos[tv(t, 1)], c = wpos[tv(t, 2)];
            glm::dvec3 n = glm::cross(b - a, c - a) * 0.5;
            p.area += n;
            p.total += glm::length(n);
            for (const auto& q : {a, b, c}) {
                p.lo = p.any ? glm::min(p.lo, q) : q;
                p.hi = p.any ? glm::max(p.hi, q) : q;
                p.any = true;
            }
        }
        for (size_t t = 0; t < nt; ++t) {
            if (decided[t]) continue;
            const Part& p = parts[uf.find(tv(t, 0))];
            bool small = glm::length(p.hi - p.lo) < options.small_fraction * whole;
            bool flat = p.total > 0.0 && glm::length(p.area) >= options.flat_agreement * p.total;
            out.triangle_is_leaf[t] = small && flat;
            out.triangle_rule[t] = LeafRule::Geometry;
        }
    }
    for (size_t t = 0; t < nt; ++t) (out.triangle_is_leaf[t] ? out.leaf_triangles : out.bark_triangles)++;

    // 3. Bark: graph of welded vertices, parts lowest first, rings by geodesic distance.
    std::vector<std::vector<std::pair<uint32_t, double>>> adj(nw);
    std::vector<uint8_t> bark_vertex(nw, 0);
    auto add_edge = [&](uint32_t a, uint32_t b) {
        if (a == b) return;
        double len = glm::length(wpos[a] - wpos[b]);
        adj[a].push_back({b, len});
        adj[b].push_back({a, len});
    };
    for (size_t t = 0; t < nt; ++t) {
        if (out.triangle_is_leaf[t]) continue;
        uint32_t a = tv(t, 0), b = tv(t, 1), c = tv(t, 2);
        add_edge(a, b);
        add_edge(b, c);
        add_edge(c, a);
        bark_vertex[a] = bark_vertex[b] = bark_vertex[c] = 1;
    }
    UnionFind bark_uf(nw);
    for (uint32_t a = 0; a < nw; ++a)
        for (auto [b, len] : adj[a]) bark_uf.join(a, b);
    // Lowest vertex of each part (ties: smaller id), parts sorted by it.
    std::map<uint32_t, uint32_t> lowest; // part root -> lowest vertex
    for (uint32_t v = 0; v < nw; ++v) {
        if (!bark_vertex[v]) continue;
        uint32_t r = bark_uf.find(v);
        auto it = lowest.find(r);
        if (it == lowest.end())
            lowest.emplace(r, v);
        else if (wpos[v].y < wpos[it->second].y)
            it->second = v;
    }
    std::vector<uint32_t> roots;
    for (auto& [r, v] : lowest) roots.push_back(v);
    std::sort(roots.begin(), roots.end(),
              [&](uint32_t a, uint32_t b) { return wpos[a].y != wpos[b].y ? wpos[a].y < wpos[b].y : a < b; });
    out.bark_parts = roots.size();

    std::vector<int32_t> vertex_segment(nw, -1);
    // One union-find for every part's rings: a part joins only its own
    // vertices, which are reset after it (a fresh one per part cost the
    // whole mesh's vertices each time).
    UnionFind ring(nw);
    std::vector<double> dist(nw, -1.0);
    std::vector<uint32_t> pred(nw, UINT32_MAX);
    std::vector<int> level(nw, 0);
    std::vector<int32_t> piece_of(nw, -1);
    auto& segs = out.tree.segments;
    for (uint32_t root : roots) {
        // Dijkstra from the lowest vertex (ties by vertex id: deterministic).
        std::vector<uint32_t> verts;
        using Item = std::pair<double, uint32_t>;
        std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
        dist[root] = 0.0;
        heap.push({0.0, root});
        while (!heap.empty()) {
            auto [d, v] = heap.top();
            heap.pop();
            if (d > dist[v]) continue;
            if (piece_of[v] == -2) continue; // already settled
            piece_of[v] = -2;
            verts.push_back(v);
            for (auto [w, len] : adj[v]) {
                double nd = d + len;
                if (dist[w] < 0.0 || nd < dist[w] || (nd == dist[w] && v < pred[w])) {
                    dist[w] = nd;
                    pred[w] = v;
                    heap.push({nd, w});
                }
            }
        }
        std::sort(verts.begin(), verts.end());
        double maxd = 0.0;
        for (uint32_t v : verts) maxd = std::max(maxd, dist[v]);
        double step = maxd > 0.0 ? maxd / rings : 1.0;
        for (uint32_t v : verts) level[v] = std::min(rings - 1, int(dist[v] / step));
        // Ring pieces: vertices of one level joined by edges within that level.
        for (uint32_t v : verts)
            for (auto [w, len] : adj[v])
                if (level[w] == level[v]) ring.join(v, w);
        struct Piece {
            int level = 0;
            uint32_t first = 0;   // smallest vertex id
            uint32_t nearest = 0; // vertex with the smallest distance
            glm::dvec3 sum{0.0};
            size_t count = 0;
            double radius = 0.0;
            int32_t parent = -1;
            size_t subtree = 0;
            int generation = 1;
        };
        std::map<uint32_t, size_t> piece_index; // ring root -> index in pieces
        std::vector<Piece> pieces;
        for (uint32_t v : verts) { // verts sorted by id: ring roots are the smallest ids
            uint32_t r = ring.find(v);
            auto [it, fresh] = piece_index.emplace(r, pieces.size());
            if (fresh) {
                Piece p;
                p.level = level[v];
                p.first = v;
                p.nearest = v;
                pieces.push_back(p);
            }
            Piece& p = pieces[it->second];
            p.sum += wpos[v];
            p.count++;
            if (dist[v] < dist[p.nearest]) p.nearest = v;
        }
        std::vector<size_t> order(pieces.size());
        std::iota(order.begin(), order.end(), size_t(0));
        std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
            return pieces[a].level != pieces[b].level ? pieces[a].level < pieces[b].level
                                                      : pieces[a].first < pieces[b].first;
        });
        std::vector<size_t> rank(pieces.size());
        for (size_t i = 0; i < order.size(); ++i) rank[order[i]] = i;
        std::vector<Piece> sorted(pieces.size());
        for (size_t i = 0; i < order.size(); ++i) sorted[i] = pieces[order[i]];
        pieces.swap(sorted);
        for (uint32_t v : verts) piece_of[v] = int32_t(rank[piece_index[ring.find(v)]]);
        for (auto& p : pieces) p.sum /= double(p.count);
        for (uint32_t v : verts)
            pieces[size_t(piece_of[v])].radius += glm::length(wpos[v] - pieces[size_t(piece_of[v])].sum);
        for (size_t i = 0; i < pieces.size(); ++i) {
            Piece& p = pieces[i];
            p.radius /= double(p.count);
            uint32_t pr = pred[p.nearest];
            if (p.nearest != root && pr != UINT32_MAX && piece_of[pr] >= 0 && size_t(piece_of[pr]) != i)
                p.parent = piece_of[pr];
        }
        for (size_t i = pieces.size(); i-- > 0;) {
            pieces[i].subtree += pieces[i].count;
            if (pieces[i].parent >= 0) pieces[size_t(pieces[i].parent)].subtree += pieces[i].subtree;
        }
        // The root piece's segment starts at the part's lowest point, below its centre.
        const size_t base = segs.size();
        plant::Segment first;
        first.start = glm::dvec3(pieces[0].sum.x, wpos[root].y, pieces[0].sum.z);
        int32_t attach = -1;
        double attach_path = 0.0;
        int base_gen = 1;
        if (base > 0) { // hang on the nearest earlier segment
            double best = 0.0;
            for (size_t s = 0; s < base; ++s) {
                double along = 0.0;
                double d = point_segment(wpos[root], segs[s], nullptr, &along);
                if (attach < 0 || d < best) {
                    best = d;
                    attach = int32_t(s);
                    attach_path = segs[s].path_start + along + d;
                }
            }
            base_gen = segs[size_t(attach)].generation + 1;
        }
        // Main child of each piece: the largest subtree (ties: the first).
        std::vector<int32_t> main_child(pieces.size(), -1);
        for (size_t i = 1; i < pieces.size(); ++i) {
            int32_t p = pieces[i].parent;
            if (p < 0) continue;
            int32_t& m = main_child[size_t(p)];
            if (m < 0 || pieces[i].subtree > pieces[size_t(m)].subtree) m = int32_t(i);
        }
        for (size_t i = 0; i < pieces.size(); ++i) {
            Piece& p = pieces[i];
            plant::Segment s;
            if (p.parent < 0) {
                s.start = i == 0 ? first.start : glm::dvec3(p.sum);
                s.parent = i == 0 ? attach : -1;
                p.generation = i == 0 ? base_gen : base_gen + 1;
                s.path_start = i == 0 ? attach_path : 0.0;
            } else {
                const Piece& q = pieces[size_t(p.parent)];
                s.start = q.sum;
                s.parent = int32_t(base + size_t(p.parent));
                p.generation = main_child[size_t(p.parent)] == int32_t(i) ? q.generation : q.generation + 1;
                s.path_start = segs[size_t(s.parent)].path_end;
            }
            s.end = p.sum;
            s.radius_start = s.radius_end = p.radius;
            s.generation = p.generation;
            s.path_end = s.path_start + s.length();
            set_frame(s);
            segs.push_back(s);
        }
        for (uint32_t v : verts) vertex_segment[v] = int32_t(base + size_t(piece_of[v]));
        for (uint32_t v : verts) ring.p[v] = v;
    }
    plant::taper_axes(out.tree);

    // 4. Leaves: connected leaf triangles, hung on the nearest segment.
    UnionFind leaf_uf(nw);
    for (size_t t = 0; t < nt; ++t)
        if (out.triangle_is_leaf[t]) {
            leaf_uf.join(tv(t, 0), tv(t, 1));
            leaf_uf.join(tv(t, 0), tv(t, 2));
        }
    std::vector<int32_t> leaf_index(nw, -1); // component root -> leaf, in order of first triangle
    std::vector<std::vector<uint32_t>> leaf_tris;
    out.triangle_leaf.assign(nt, -1);
    for (size_t t = 0; t < nt; ++t) {
        if (!out.triangle_is_leaf[t]) continue;
        int32_t& li = leaf_index[leaf_uf.find(tv(t, 0))];
        if (li < 0) {
            li = int32_t(leaf_tris.size());
            leaf_tris.emplace_back();
        }
        leaf_tris[size_t(li)].push_back(uint32_t(t));
        out.triangle_leaf[t] = li;
    }
    split_foliage_masses(
        options, wpos, [&](size_t t, int k) { return tv(t, k); }, leaf_tris, out.triangle_leaf);
    // The nearest segment through a grid: the brute-force rule's answer
    // (io/nearest_segment.hpp) at a cost that grows with the leaves.
    const SegmentGrid grid = build_segment_grid(segs);
    std::vector<uint32_t> seen;
    uint64_t nearest_work = 0;
    for (const auto& tris : leaf_tris) {
        std::vector<uint32_t> lv;
        glm::dvec3 centre(0.0), area(0.0);
        for (uint32_t t : tris) {
            for (int k = 0; k < 3; ++k) lv.push_back(tv(t, k));
            area += glm::cross(wpos[tv(t, 1)] - wpos[tv(t, 0)], wpos[tv(t, 2)] - wpos[tv(t, 0)]);
        }
        std::sort(lv.begin(), lv.end());
        lv.erase(std::unique(lv.begin(), lv.end()), lv.end());
        for (uint32_t v : lv) centre += wpos[v];
        centre /= double(lv.size());
        plant::Leaf leaf;
        glm::dvec3 anchor = centre;
        if (!segs.empty()) {
            const Nearest near = nearest_segment(grid, segs, centre, seen, &nearest_work);
            if (nearest_work > kMaxNearestWork)
                return make_error(ErrorKind::LimitExceeded,
                                  std::to_string(leaf_tris.size()) + " leaves and " +
                                      std::to_string(segs.size()) +
                                      " branch segments: hanging leaves on branches visited more than " +
                                      std::to_string(kMaxNearestWork) + " cells and segments");
            leaf.parent = near.segment;
            anchor = near.closest;
            leaf.generation = segs[size_t(leaf.parent)].generation;
            leaf.path_length = segs[size_t(leaf.parent)].path_start + near.along;
        }
        uint32_t base_v = lv[0];
        for (uint32_t v : lv)
            if (glm::length(wpos[v] - anchor) < glm::length(wpos[base_v] - anchor)) base_v = v;
        uint32_t tip_v = lv[0];
        for (uint32_t v : lv)
            if (glm::length(wpos[v] - wpos[base_v]) > glm::length(wpos[tip_v] - wpos[base_v])) tip_v = v;
        leaf.position = wpos[base_v];
        glm::dvec3 axis = wpos[tip_v] - wpos[base_v];
        leaf.size = glm::length(axis);
        leaf.heading = leaf.size > 0.0 ? axis / leaf.size : glm::dvec3(0, 1, 0);
        glm::dvec3 n = area - leaf.heading * glm::dot(area, leaf.heading);
        leaf.up = glm::length(n) > 0.0 ? glm::normalize(n) : perpendicular(leaf.heading);
        leaf.left = glm::cross(leaf.up, leaf.heading);
        if (leaf.parent >= 0) leaf.path_length += glm::length(leaf.position - anchor);
        out.tree.leaves.push_back(leaf);
    }

    // 5. Ids in the mesh: leaf i -> 1 + i; bark -> 1 + leaves + segment.
    const uint32_t nl = uint32_t(out.tree.leaves.size());
    out.mesh.object_ids.assign(nt, 0);
    out.triangle_segment.assign(nt, -1);
    for (size_t t = 0; t < nt; ++t) {
        if (out.triangle_leaf[t] >= 0)
            out.mesh.object_ids[t] = 1 + uint32_t(out.triangle_leaf[t]);
        else {
            int32_t s = vertex_segment[tv(t, 0)];
            out.triangle_segment[t] = s;
            out.mesh.object_ids[t] = 1 + nl + uint32_t(std::max(s, 0));
        }
    }
    return out;
}

} // namespace canopy::io
