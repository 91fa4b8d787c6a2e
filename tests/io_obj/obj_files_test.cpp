// io/obj on real files (tests/data/obj, copied from /work/shared/data; see
// its README): exact counts for files checked by hand, and every file read
// or refused with a clear error.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "io/mesh_source.hpp"
#include "io/mtl.hpp"
#include "raster/image.hpp"

using canopy::ErrorKind;
using canopy::Result;
using canopy::io::load_obj;
using canopy::io::ObjScene;

namespace {

const std::string kData = std::string(CANOPY_TEST_DATA) + "/obj/";

ObjScene must_load(const std::string& rel) {
    Result<ObjScene> r = load_obj(kData + rel);
    if (!r) FAIL("unexpected error: " << r.error().to_string());
    return std::move(r).value();
}

std::string refusal(const std::string& rel) {
    Result<ObjScene> r = load_obj(kData + rel);
    if (r) return "(read)";
    std::string s = r.error().to_string();
    return s.substr(kData.size()); // relative to the data folder
}

std::vector<std::string> material_names(const ObjScene& s) {
    std::vector<std::string> v;
    for (const auto& m : s.materials) v.push_back(m.mtl.name);
    return v;
}

} // namespace

TEST_CASE("obj files: Quaternius trees (leaf + bark)", "[obj][files]") {
    // Tree_1: 388 polygons = 380 quads, 4 pentagons, 4 decagons -> 760 + 12 + 32 triangles.
    ObjScene t = must_load("meshes/quaternius-trees/OBJ/Tree_1.obj");
    CHECK(t.position_count == 515);
    CHECK(t.texcoord_count == 607);
    CHECK(t.normal_count == 543);
    CHECK(t.face_count == 388);
    CHECK(t.mesh.triangle_count() == 804);
    CHECK(t.mesh.positions.size() == 655); // distinct v/vt/vn triples (checked with sort -u)
    CHECK(t.mesh.normals.size() == 655);
    CHECK(t.mesh.uvs.size() == 655);
    CHECK(t.object_names == std::vector<std::string>{"Tree_1_Cylinder.037"});
    CHECK(t.group_names == std::vector<std::string>{""});
    CHECK(material_names(t) == std::vector<std::string>{"Bark", "Tree_Leaves"});
    CHECK(t.materials[0].defined);
    CHECK(t.materials[1].mtl.diffuse == glm::vec3(0.64f));
    CHECK(t.materials[1].mtl.shininess == 96.078431f);
    CHECK(t.materials[1].mtl.map_kd.empty()); // these MTLs name no textures
    CHECK(t.warnings.empty());
    // Every triangle of a polygon keeps its material.
    size_t leaves = std::count(t.mesh.material_ids.begin(), t.mesh.material_ids.end(), uint16_t(1));
    CHECK(leaves > 0);
    CHECK(leaves < t.mesh.triangle_count());

    ObjScene p = must_load("meshes/quaternius-nature/OBJ/PalmTree_1.obj");
    CHECK(p.face_count == 914);
    CHECK(p.mesh.triangle_count() == 60 + 2 * 852 + 4 * 2);
    CHECK(p.mesh.uvs.empty());
    CHECK(material_names(p) == std::vector<std::string>{"Wood", "Green", "DarkGreen"});
    ObjScene b = must_load("meshes/quaternius-nature/OBJ/BushBerries_1.obj");
    CHECK(b.mesh.triangle_count() == 892); // 446 quads (the GLB twin has 891)
}

TEST_CASE("obj files: edge-case suites, counted by hand", "[obj][files]") {
    ObjScene cube = must_load("obj-edge-cases/tinyobjloader/models/cube.obj");
    CHECK(cube.mesh.triangle_count() == 12);
    CHECK(cube.group_names.size() == 6);
    CHECK(cube.group_names[0] == "front cube");
    CHECK(material_names(cube) == std::vector<std::string>{"white", "red", "green"});

    // Cornell box: 9 "o", but front_wall has no face, so blue is never used.
    ObjScene cb = must_load("obj-edge-cases/tinyobjloader/models/cornell_box.obj");
    CHECK(cb.mesh.triangle_count() == 36);
    CHECK(cb.object_names.size() == 8);
    CHECK(material_names(cb) == std::vector<std::string>{"white", "light", "green", "red"});

    ObjScene mixed = must_load("obj-edge-cases/assimp/OBJ/testmixed.obj");
    CHECK(mixed.mesh.triangle_count() == 12);
    CHECK(mixed.line_statements == 6);
    CHECK(mixed.point_statements == 6);

    // CRLF, negative indices in f/l/p.
    ObjScene prim = must_load("obj-edge-cases/rapidobj/primitives/primitives.obj");
    CHECK(prim.mesh.triangle_count() == 4);
    CHECK(prim.line_statements == 2);
    CHECK(prim.point_statements == 3);

    // A 936-corner face on a line of more than 1024 characters.
    ObjScene ll = must_load("obj-edge-cases/assimp/OBJ/box_longline.obj");
    CHECK(ll.face_count == 6);
    CHECK(ll.mesh.triangle_count() == 5 * 2 + 934);

    // Concave 66-gon (LightWave export), one material with spaces in its name.
    ObjScene sp = must_load("obj-edge-cases/assimp/OBJ/space_in_material_name.obj");
    CHECK(sp.mesh.triangle_count() == 64);
    CHECK(material_names(sp) == std::vector<std::string>{"Hard Shiny Plastic White"});
    CHECK(sp.materials[0].defined);

    ObjScene spider = must_load("obj-edge-cases/assimp/OBJ/spider.obj");
    CHECK(spider.mesh.triangle_count() == 1368);
    CHECK(spider.group_names.size() == 19);
    CHECK(spider.materials.size() == 4);
    CHECK(spider.materials[0].mtl.name == "HLeibTex");
    CHECK(spider.materials[0].mtl.map_kd == ".\\SpiderTex.jpg"); // as written

    // Vertex colours on some vertices only.
    ObjScene vc = must_load("obj-edge-cases/assimp/OBJ/only_a_part_of_vertexcolors.obj");
    CHECK(vc.colors.size() == vc.mesh.positions.size());

    // Material library in a sub-folder; mtllib with escaped spaces.
    CHECK(must_load("obj-edge-cases/assimp/OBJ/mtl_different_folder.obj").materials[0].mtl.map_kd ==
          "image.jpg");
    ObjScene ws = must_load("obj-edge-cases/tinyobjloader/models/mtl filename with whitespace issue46.obj");
    CHECK(ws.libraries == std::vector<std::string>{"mtl filename with whitespace issue46.mtl"});
    CHECK(ws.materials[0].defined);

    // Smoothing groups without normals: computed.
    ObjScene sm = must_load("obj-edge-cases/tinyobjloader/models/smoothing-normal.obj");
    CHECK(sm.mesh.normals.size() == sm.mesh.positions.size());
    CHECK(sm.mesh.triangle_count() == 6);

    // Missing library: a warning, defaults.
    ObjScene miss = must_load("obj-edge-cases/rapidobj/mtllib/cube_mtllib_missing.obj");
    CHECK(miss.libraries.empty());
    CHECK(miss.materials.size() == 3);
    CHECK_FALSE(miss.materials[0].defined);
    CHECK(miss.warnings.size() == 4);

    ObjScene pts = must_load("obj-edge-cases/assimp/OBJ/point_cloud.obj");
    CHECK(pts.position_count == 3);
    CHECK(pts.mesh.triangle_count() == 0);
}

TEST_CASE("obj files: malformed files are refused with file, line and reason", "[obj][files]") {
    const std::string t = "obj-edge-cases/tinyobjloader/models/";
    const std::string a = "obj-edge-cases/assimp/OBJ/";
    CHECK(refusal(a + "number_formats.obj") == a + "number_formats.obj:11: v: '3.1+e2' is not a number");
    CHECK(refusal(t + "test-nan.obj") == t + "test-nan.obj:12: v: 'nan' is not a finite number");
    CHECK(refusal(t + "invalid-face-definition.obj") ==
          t + "invalid-face-definition.obj:15: face needs at least 3 corners, got 1");
    CHECK(refusal(t + "issue-140-zero-face-idx.obj") ==
          t + "issue-140-zero-face-idx.obj:16: vertex index 0 is invalid (OBJ indices start at 1)");
    CHECK(refusal(t + "invalid-relative-vertex-index.obj") ==
          t + "invalid-relative-vertex-index.obj:1: vertex index -4 is out of range (0 vertices defined so "
              "far)");
    CHECK(refusal(a + "box_UTF16BE.obj") ==
          a + "box_UTF16BE.obj:1: UTF-16 text is not supported; save the file as UTF-8 or ASCII");
    Result<ObjScene> none = load_obj(kData + "no/such.obj");
    REQUIRE_FALSE(none);
    CHECK(none.error().kind == ErrorKind::Io);
}

TEST_CASE("obj files: a glTF model converted by assimp has its linear colours; the .glb is named",
          "[obj][files]") {
    // Quaternius' Bush_1 as GLB (FBX2glTF) and as assimp 5.2.0 wrote it to
    // OBJ: its leaf green is the Blender OBJ's (#4b623e), not near-black.
    const std::string dir = kData + "meshes/quaternius-nature-assimp/";
    Result<ObjScene> r = load_obj(dir + "Bush_1.obj");
    REQUIRE(r);
    CHECK(r->mesh.triangle_count() == 364);
    REQUIRE(r->materials.size() == 1);
    CHECK(r->materials[0].mtl.name == "Green");
    CHECK(r->materials[0].mtl.kd_space == canopy::io::KdSpace::Linear);
    CHECK(canopy::raster::to_u8(r->mesh.materials[0].diffuse.r) == 0x4b);
    CHECK(canopy::raster::to_u8(r->mesh.materials[0].diffuse.g) == 0x62);
    CHECK(canopy::raster::to_u8(r->mesh.materials[0].diffuse.b) == 0x3e);
    Result<ObjScene> glb = load_obj(dir + "Bush_1.glb");
    REQUIRE_FALSE(glb);
    CHECK(glb.error().kind == ErrorKind::Unsupported);
    CHECK(glb.error().to_string() == dir +
                                         "Bush_1.glb:1: this is a glTF binary (.glb) file, not OBJ: canopy "
                                         "reads Wavefront OBJ; convert it "
                                         "first (e.g. `assimp export FILE out.obj`, Debian's assimp-utils)");
}

TEST_CASE("obj files: every file is read or refused cleanly, and deterministically", "[obj][files]") {
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::recursive_directory_iterator(kData))
        if (e.is_regular_file() && e.path().extension() == ".obj") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    CHECK(files.size() == 89);
    size_t read = 0, refused = 0;
    for (const std::string& f : files) {
        INFO(f);
        Result<ObjScene> r = load_obj(f);
        if (!r) {
            ++refused;
            CHECK(r.error().file == f);
            CHECK(r.error().line > 0);
            CHECK(!r.error().message.empty());
            continue;
        }
        ++read;
        const ObjScene& s = *r;
        const size_t tris = s.mesh.triangle_count();
        CHECK(s.mesh.indices.size() == 3 * tris);
        CHECK(s.mesh.material_ids.size() == tris);
        CHECK(s.triangle_group.size() == tris);
        CHECK(s.triangle_object.size() == tris);
        CHECK(s.mesh.materials.size() == s.materials.size());
        for (uint32_t i : s.mesh.indices) REQUIRE(i < s.mesh.positions.size());
        for (size_t t = 0; t < tris; ++t) {
            REQUIRE(s.mesh.material_ids[t] < s.materials.size());
            REQUIRE(s.triangle_group[t] < s.group_names.size());
            REQUIRE(s.triangle_object[t] < s.object_names.size());
        }
        CHECK((s.mesh.normals.empty() || s.mesh.normals.size() == s.mesh.positions.size()));
        CHECK((s.mesh.uvs.empty() || s.mesh.uvs.size() == s.mesh.positions.size()));
        Result<ObjScene> again = load_obj(f);
        REQUIRE(again);
        CHECK(again->mesh.indices == s.mesh.indices);
        CHECK(again->mesh.positions == s.mesh.positions);
        CHECK(again->mesh.normals == s.mesh.normals);
    }
    CHECK(refused == 7);
    CHECK(read + refused == files.size());
}
