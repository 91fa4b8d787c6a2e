// io/mesh_tree and io/texture_bind on the five textured Quaternius trees
// (tests/data/obj/meshes/quaternius-trees) and on small hand-made meshes.
// Leaf counts were checked independently: connected components (by vertex
// position) of each material's faces, counted by a separate script from the
// OBJ text.
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <string>

#include "io/mesh_source.hpp"
#include "io/mesh_tree.hpp"
#include "io/texture_bind.hpp"

using namespace canopy;

namespace {

const std::string kObjDir = std::string(CANOPY_TEST_DATA) + "/obj/meshes/quaternius-trees/OBJ/";
const std::string kTexDir = std::string(CANOPY_TEST_DATA) + "/meshes/quaternius-trees/Textures";

io::ObjScene load(const std::string& name) {
    auto s = io::load_obj(kObjDir + name + ".obj");
    REQUIRE(s.ok());
    return std::move(s).value();
}

size_t count_leaf_triangles(const io::MeshTree& t) {
    size_t n = 0;
    for (auto v : t.triangle_is_leaf) n += v;
    return n;
}

void check_tree_invariants(const io::MeshTree& t) {
    const auto& segs = t.tree.segments;
    for (size_t i = 0; i < segs.size(); ++i) {
        REQUIRE(segs[i].parent < int32_t(i));
        if (segs[i].parent >= 0) {
            REQUIRE(segs[i].path_start >= segs[size_t(segs[i].parent)].path_start);
            REQUIRE(segs[i].generation >= segs[size_t(segs[i].parent)].generation);
        }
        REQUIRE(segs[i].generation >= 1);
        REQUIRE(segs[i].path_end >= segs[i].path_start);
    }
    for (const auto& l : t.tree.leaves) {
        REQUIRE(l.parent >= 0);
        REQUIRE(size_t(l.parent) < segs.size());
        REQUIRE(l.generation == segs[size_t(l.parent)].generation);
        REQUIRE(l.size > 0.0);
    }
    REQUIRE(t.mesh.object_ids.size() == t.mesh.triangle_count());
    for (size_t tri = 0; tri < t.mesh.triangle_count(); ++tri) {
        if (t.triangle_is_leaf[tri]) {
            REQUIRE(t.mesh.object_ids[tri] == uint32_t(1 + t.triangle_leaf[tri]));
            REQUIRE(t.triangle_segment[tri] == -1);
        } else {
            REQUIRE(t.triangle_leaf[tri] == -1);
            REQUIRE(t.triangle_segment[tri] >= 0);
            REQUIRE(t.mesh.object_ids[tri] ==
                    uint32_t(1 + t.tree.leaves.size() + size_t(t.triangle_segment[tri])));
        }
    }
}

} // namespace

TEST_CASE("the five Quaternius trees: leaves found by material name, one per connected part") {
    struct Case {
        const char* name;
        size_t leaves, leaf_tris, bark_tris, bark_parts;
    };
    // Triangles: faces are quads (2 triangles); bark has 5- and 10-gon caps.
    const Case cases[] = {
        {"Tree_1", 15, 360, 444, 8},     {"Tree_3", 29, 696, 1392, 14}, {"Pine_1", 43, 516, 148, 1},
        {"Birch_3", 43, 1032, 1458, 15}, {"DeadTree_1", 0, 0, 444, 8},
    };
    for (const auto& c : cases) {
        INFO(c.name);
        auto scene = load(c.name);
        auto t = io::mesh_to_tree(scene, {});
        REQUIRE(t.ok());
        CHECK(t->tree.leaves.size() == c.leaves);
        CHECK(count_leaf_triangles(*t) == c.leaf_tris);
        CHECK(t->leaf_triangles == c.leaf_tris);
        CHECK(t->bark_triangles == c.bark_tris);
        CHECK(t->bark_parts == c.bark_parts);
        for (size_t tri = 0; tri < t->mesh.triangle_count(); ++tri)
            REQUIRE(t->triangle_rule[tri] == io::LeafRule::Material);
        REQUIRE(!t->tree.segments.empty());
        CHECK(t->tree.segments[0].generation == 1);
        CHECK(t->tree.segments[0].parent == -1);
        check_tree_invariants(*t);
    }
}

TEST_CASE("mesh_to_tree is deterministic") {
    auto scene = load("Tree_3");
    auto a = io::mesh_to_tree(scene, {});
    auto b = io::mesh_to_tree(scene, {});
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    REQUIRE(a->tree.segments.size() == b->tree.segments.size());
    for (size_t i = 0; i < a->tree.segments.size(); ++i) {
        CHECK(a->tree.segments[i].start == b->tree.segments[i].start);
        CHECK(a->tree.segments[i].end == b->tree.segments[i].end);
        CHECK(a->tree.segments[i].parent == b->tree.segments[i].parent);
    }
    CHECK(a->mesh.object_ids == b->mesh.object_ids);
}

TEST_CASE("leaf_materials overrides the names") {
    auto scene = load("Tree_1");
    io::MeshTreeOptions opt;
    opt.leaf_materials = {"Bark"}; // perverse on purpose: now the bark is the leaves
    auto t = io::mesh_to_tree(scene, opt);
    REQUIRE(t.ok());
    CHECK(t->tree.leaves.size() == 8);
    CHECK(t->leaf_triangles == 444);
    CHECK(t->triangle_rule[0] == io::LeafRule::Override);
    opt.leaf_materials = {"Nope"};
    auto bad = io::mesh_to_tree(scene, opt);
    REQUIRE(!bad.ok());
    CHECK(bad.error().message == "leaf_materials: the mesh has no material 'Nope'");
}

TEST_CASE("leaf words") {
    CHECK(io::leaf_word_vote("Tree_Leaves") == 1);
    CHECK(io::leaf_word_vote("Pine_Leaves") == 1);
    CHECK(io::leaf_word_vote("DarkGreen") == 1);
    CHECK(io::leaf_word_vote("Needles") == 1);
    CHECK(io::leaf_word_vote("Birch_Bark") == -1);
    CHECK(io::leaf_word_vote("Wood") == -1);
    CHECK(io::leaf_word_vote("TRUNK") == -1);
    CHECK(io::leaf_word_vote("Berry") == 1); // fruit hangs with the leaves
    CHECK(io::leaf_word_vote("Fruit_Red") == 1);
    CHECK(io::leaf_word_vote("Rock") == 0);
    CHECK(io::leaf_word_vote("branch_leaves") == 0); // both: undecided
    CHECK(io::leaf_word_vote("") == 0);
}

TEST_CASE("geometry decides when no name does: small flat parts are leaves") {
    // A tall thin box (the trunk, 12 triangles) and two small quads beside its top.
    const char* obj = "v 0 0 0\nv 0.2 0 0\nv 0.2 0 0.2\nv 0 0 0.2\n"
                      "v 0 4 0\nv 0.2 4 0\nv 0.2 4 0.2\nv 0 4 0.2\n"
                      "f 1 2 3 4\nf 5 8 7 6\nf 1 5 6 2\nf 2 6 7 3\nf 3 7 8 4\nf 4 8 5 1\n"
                      "v 0.5 3.5 0\nv 0.8 3.5 0\nv 0.8 3.8 0\nv 0.5 3.8 0\n"
                      "v -0.5 3.0 0\nv -0.2 3.0 0\nv -0.2 3.3 0.01\nv -0.5 3.3 0.01\n"
                      "f 9 10 11 12\nf 13 14 15 16\n";
    auto scene = io::parse_obj(obj, "g.obj", {});
    REQUIRE(scene.ok());
    auto t = io::mesh_to_tree(*scene, {});
    REQUIRE(t.ok());
    CHECK(t->tree.leaves.size() == 2);
    CHECK(t->leaf_triangles == 4);
    CHECK(t->bark_triangles == 12);
    CHECK(t->bark_parts == 1);
    CHECK(t->triangle_rule[0] == io::LeafRule::Geometry);
    check_tree_invariants(*t);
    // The higher leaf hangs further along the trunk.
    CHECK(t->tree.leaves[0].path_length > t->tree.leaves[1].path_length);
    CHECK(t->tree.leaves[0].position.x == 0.5); // the side facing the trunk
    CHECK(t->tree.leaves[1].position.x == double(-0.2f));
}

TEST_CASE("textures bound by material name: MATERIAL=FILE bindings and map_Kd") {
    auto scene = load("Tree_1");
    io::TextureOptions opt;
    opt.obj_folder = kObjDir;
    opt.texture_dirs = {kTexDir};
    for (const char* b : {"Bark=Tree_Bark.jpg", "Tree_Leaves=Tree_Leaves.png"}) {
        auto tb = io::parse_texture_binding(b);
        REQUIRE(tb.ok());
        opt.bindings.push_back(*tb);
    }
    std::vector<Error> warnings;
    auto bound = io::bind_textures(scene, opt, &warnings);
    REQUIRE(bound.ok());
    CHECK(warnings.empty());
    REQUIRE(bound->size() == 2);
    CHECK((*bound)[0].material == "Bark");
    CHECK((*bound)[0].file == kTexDir + "/Tree_Bark.jpg");
    CHECK((*bound)[0].from == "binding");
    CHECK((*bound)[1].material == "Tree_Leaves");
    CHECK((*bound)[1].file == kTexDir + "/Tree_Leaves.png");
    REQUIRE(scene.mesh.textures.size() == 2);
    CHECK(scene.mesh.textures[0].width == 768);
    CHECK(scene.mesh.textures[0].height == 768);
    CHECK(scene.mesh.textures[1].width == 512);
    CHECK(scene.mesh.materials[0].texture == 0);
    CHECK(scene.mesh.materials[0].alpha_cutoff == 0.0f); // JPEG: no alpha
    CHECK(scene.mesh.materials[1].texture == 1);
    CHECK(scene.mesh.materials[1].alpha_cutoff == 0.5f); // cut-out leaves
    CHECK(scene.mesh.materials[1].two_sided);

    // Pine and birch share the pattern; each file decoded once.
    auto pine = load("Pine_1");
    opt.bindings = {{"Bark", "Tree_Bark.jpg"}, {"Pine_Leaves", "Pine_Leaves.png"}};
    auto pb = io::resolve_textures(pine, opt, &warnings);
    REQUIRE(pb.ok());
    CHECK((*pb)[1].file == kTexDir + "/Pine_Leaves.png");
    auto birch = load("Birch_3");
    opt.bindings = {{"Birch_Bark", "Birch_Bark.png"}, {"Birch_Leaves", "Birch_Leaves_Green.png"}};
    auto bb = io::resolve_textures(birch, opt, &warnings);
    REQUIRE(bb.ok());
    CHECK((*bb)[0].file == kTexDir + "/Birch_Bark.png");
    CHECK((*bb)[1].file == kTexDir + "/Birch_Leaves_Green.png");
}

TEST_CASE("texture binding errors") {
    auto scene = load("Tree_1");
    io::TextureOptions opt;
    opt.obj_folder = kObjDir;
    opt.texture_dirs = {kTexDir};
    opt.bindings = {{"Leaves", "Tree_Leaves.png"}};
    auto r = io::resolve_textures(scene, opt, nullptr);
    REQUIRE(!r.ok());
    CHECK(r.error().message == "texture binding 'Leaves=Tree_Leaves.png': the mesh has no material 'Leaves' "
                               "(it has 'Bark', 'Tree_Leaves')");
    opt.bindings = {{"Bark", "missing.png"}};
    r = io::resolve_textures(scene, opt, nullptr);
    REQUIRE(!r.ok());
    CHECK(r.error().message == "texture binding 'Bark=missing.png': file not found");
    CHECK(!io::parse_texture_binding("Bark").ok());
    CHECK(io::parse_texture_binding("=x.png").error().message ==
          "texture binding '=x.png': expected MATERIAL=FILE with neither side empty");
    auto sp = io::parse_texture_binding("My Bark=a=b.png");
    REQUIRE(sp.ok());
    CHECK(sp->material == "My Bark=a");
    CHECK(sp->file == "b.png");
}

TEST_CASE("map_Kd and map_d bind without any binding") {
    const std::string mtl = "newmtl Leaf\nmap_Kd Tree_Leaves.png\nnewmtl Other\nmap_Kd nothere.png\n";
    const char* obj =
        "mtllib a.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl Leaf\nf 1 2 3\nusemtl Other\nf 1 3 2\n";
    auto scene = io::parse_obj(obj, "a.obj", [&](const std::string&) -> Result<std::string> { return mtl; });
    REQUIRE(scene.ok());
    io::TextureOptions opt;
    opt.texture_dirs = {kTexDir};
    std::vector<Error> warnings;
    auto r = io::resolve_textures(*scene, opt, &warnings);
    REQUIRE(r.ok());
    CHECK((*r)[0].from == "map_Kd");
    CHECK((*r)[0].file == kTexDir + "/Tree_Leaves.png");
    CHECK((*r)[1].file.empty());
    REQUIRE(warnings.size() == 1);
    CHECK(warnings[0].message == "material 'Other': map_Kd 'nothere.png' not found");
}

namespace {

// A cube [0, 2]^3 of leaf material, each face a 4 x 4 grid of quads (a crown
// modelled as one closed mass), over a bark stick; `hole` leaves one
// triangle out (the surface is then open, as cards are).
std::string crown_obj(bool hole) {
    std::string s =
        "usemtl Bark\nv 0.95 -2 1\nv 1.05 -2 1\nv 1 -2 1.05\nv 1 0 1\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";
    s += "usemtl Leaves\n";
    int base = 5, faces = 0;
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            for (int j = 0; j <= 4; ++j)
                for (int i = 0; i <= 4; ++i) {
                    double p[3];
                    p[axis] = side * 2.0;
                    p[(axis + 1) % 3] = i * 0.5;
                    p[(axis + 2) % 3] = j * 0.5;
                    s += "v " + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " +
                         std::to_string(p[2]) + "\n";
                }
            for (int j = 0; j < 4; ++j)
                for (int i = 0; i < 4; ++i) {
                    const int a = base + j * 5 + i, b = a + 1, c = a + 6, d = a + 5;
                    const bool out = side == 1; // wind each face outward
                    s += "f " + std::to_string(a) + " " + std::to_string(out ? b : d) + " " +
                         std::to_string(c) + "\n";
                    if (!(hole && ++faces == 1))
                        s += "f " + std::to_string(a) + " " + std::to_string(c) + " " +
                             std::to_string(out ? d : b) + "\n";
                }
            base += 25;
        }
    return s;
}

} // namespace

TEST_CASE("a crown modelled as one closed mass is cut into leaves; open cards are not") {
    auto closed = io::parse_obj(crown_obj(false), "crown.obj", {});
    REQUIRE(closed.ok());
    auto t = io::mesh_to_tree(*closed, {});
    REQUIRE(t.ok());
    // The cube spans more than half the mesh (4 high of 4, over its stick):
    // cells of 4 / 8 = 0.5, the size of its quads. Each quad's two triangles
    // share a cell; along the cube's edges and corners the quads of two or
    // three faces share one: 96 quads in 85 cells (counted apart), 85 leaves.
    CHECK(t->tree.leaves.size() == 85);
    std::vector<size_t> per_leaf(t->tree.leaves.size(), 0);
    for (int32_t l : t->triangle_leaf)
        if (l >= 0) ++per_leaf[size_t(l)];
    CHECK(std::count(per_leaf.begin(), per_leaf.end(), size_t(2)) == 75); // a quad alone
    CHECK(std::accumulate(per_leaf.begin(), per_leaf.end(), size_t(0)) == 192);
    // Each piece faces out of the cube.
    size_t outward = 0;
    for (const plant::Leaf& l : t->tree.leaves)
        outward += glm::dot(l.up, l.position - glm::dvec3(1, 1, 1)) > 0.0;
    CHECK(outward == 85);
    // One triangle out: the surface is open and stays one leaf.
    auto open = io::parse_obj(crown_obj(true), "open.obj", {});
    REQUIRE(open.ok());
    auto u = io::mesh_to_tree(*open, {});
    REQUIRE(u.ok());
    CHECK(u->tree.leaves.size() == 1);
    // Never cut when mass_fraction is 0.
    io::MeshTreeOptions never;
    never.mass_fraction = 0.0;
    CHECK(io::mesh_to_tree(*closed, never)->tree.leaves.size() == 1);
}
