#include <catch2/catch.hpp>

#include <cmath>

#include "core/rng.hpp"
#include "plant/clusters.hpp"
#include "plant/grouping.hpp"
#include "plant/grow.hpp"
#include "plant/mesher.hpp"
#include "plant/obj_export.hpp"
#include "plant/presets.hpp"
#include "plant/turtle.hpp"

using namespace canopy;
using namespace canopy::plant;

namespace {

uint64_t fnv(const void* data, size_t n, uint64_t h = 1469598103934665603ull) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

uint64_t mesh_hash(const raster::Mesh& m) {
    uint64_t h = fnv(m.positions.data(), m.positions.size() * sizeof(glm::vec3));
    h = fnv(m.normals.data(), m.normals.size() * sizeof(glm::vec3), h);
    h = fnv(m.uvs.data(), m.uvs.size() * sizeof(glm::vec2), h);
    h = fnv(m.indices.data(), m.indices.size() * 4, h);
    for (const auto& t : m.textures) h = fnv(t.rgba.data(), t.rgba.size(), h);
    return h;
}

} // namespace

TEST_CASE("random module strings never crash the turtle, grouping, clusters, mesher or export", "[robust]") {
    const char* names[] = {"F", "G", "f", "g", "+", "-", "&", "^", "\\", "/",  "|", "@v",  "[", "]",
                           "!", "#", ";", ",", "{", ".", "}", "~", "l",  "@O", "A", "@Te", "~r"};
    const double specials[] = {0.0, -1.0, 1e-300, 1e300, 360.0, -0.0, 1e8, 3.0};
    Rng rng(12345);
    size_t ok = 0, errors = 0;
    for (int round = 0; round < 300; ++round) {
        SymbolTable t;
        ModuleString s;
        int n = 1 + static_cast<int>(rng.below(300));
        for (int i = 0; i < n; ++i) {
            uint32_t sym = t.intern(names[rng.below(sizeof names / sizeof names[0])]);
            std::vector<double> p;
            uint32_t np = rng.below(3);
            for (uint32_t k = 0; k < np; ++k)
                p.push_back(rng.below(4) == 0 ? specials[rng.below(8)] : rng.uniform(-90.0, 90.0));
            s.push(sym, p);
        }
        ViewParams v;
        v.initial_elasticity = rng.uniform(-1.0, 1.0);
        auto m = interpret(s, t, v);
        if (!m) {
            ++errors;
            CHECK_FALSE(m.error().message.empty());
            continue;
        }
        ++ok;
        Grouping g = group_leaves(m.value(), rng.uniform(0.0, 2.0));
        Clusters c = cluster_leaves(m.value());
        for (const auto& level : c.levels)
            for (const auto& cl : level) REQUIRE_FALSE(cl.leaves.empty());
        MeshOptions o;
        o.sides = 3 + static_cast<int>(rng.below(6));
        o.texture_size = 0;
        use_grouping(o, g, rng.below(2) == 0);
        auto mesh = mesh_tree(m.value(), o);
        if (!mesh) {
            CHECK(mesh.error().kind == ErrorKind::LimitExceeded);
            continue;
        }
        for (uint32_t i : mesh->mesh.indices) REQUIRE(i < mesh->mesh.positions.size());
        for (const glm::vec3& p : mesh->mesh.positions)
            REQUIRE((std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)));
        auto obj = export_obj(m.value(), mesh.value(), &g);
        REQUIRE(obj.ok());
    }
    CHECK(ok > 50);
    CHECK(errors > 10); // unmatched ']' and huge moves do happen
}

TEST_CASE("stochastic grammars: same seed, same mesh bytes; another seed, another tree", "[robust]") {
    const char* grammar = "Lsystem: 1\n"
                          "derivation length: 5\n"
                          "Axiom: !(0.2)A\n"
                          "A --> F[+(30)!(0.1)A]/(137)A : 0.5\n"
                          "A --> F[&(40)!(0.1)A~l(0.3)]^(10)A : 0.5\n"
                          "endlsystem\n";
    GrowOptions o;
    o.seed = 7;
    auto a = grow_tree(grammar, "s.l", ViewParams{}, o);
    auto b = grow_tree(grammar, "s.l", ViewParams{}, o);
    o.seed = 8;
    auto c = grow_tree(grammar, "s.l", ViewParams{}, o);
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    REQUIRE(c.ok());
    auto ma = mesh_tree(a->model), mb = mesh_tree(b->model), mc = mesh_tree(c->model);
    REQUIRE(ma.ok());
    CHECK(mesh_hash(ma->mesh) == mesh_hash(mb->mesh));
    CHECK(mesh_hash(ma->mesh) != mesh_hash(mc->mesh));
}

TEST_CASE("the default tree's mesh bytes are fixed (gcc and clang, any -O)", "[robust]") {
    // A golden hash: it changes when the grammar, the turtle, the mesher, the
    // textures or dmath change on purpose; then update it (and look at a render).
    auto t = grow_preset(*find_preset(kDefaultPreset));
    REQUIRE(t.ok());
    auto m = mesh_tree(t->model);
    REQUIRE(m.ok());
    CHECK(m->mesh.positions.size() == 80073u); // leaves: 4 vertices per outline point (sheets and rim)
    CHECK(m->mesh.triangle_count() == 76796u);
    CHECK(mesh_hash(m->mesh) == 0x35bfab2edf486489ull);
}
