// io/obj and io/mtl from memory: statements, triangulation, normals, names,
// materials, and the exact error messages.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <string>

#include "io/limits.hpp"
#include "io/obj.hpp"
#include "raster/image.hpp"

using canopy::ErrorKind;
using canopy::Result;
using canopy::io::ObjScene;
using canopy::io::parse_obj;

namespace {

ObjScene must_parse(const std::string& text, const canopy::io::MtlReader& mtl = {}) {
    Result<ObjScene> r = parse_obj(text, "t.obj", mtl);
    if (!r) FAIL("unexpected error: " << r.error().to_string());
    return std::move(r).value();
}

std::string error_of(const std::string& text, const canopy::io::MtlReader& mtl = {}) {
    Result<ObjScene> r = parse_obj(text, "t.obj", mtl);
    if (r) return "(no error)";
    return r.error().to_string();
}

canopy::io::MtlReader reader_of(std::map<std::string, std::string> files) {
    return [files](const std::string& name) -> Result<std::string> {
        auto it = files.find(name);
        if (it == files.end()) return canopy::make_error(ErrorKind::Io, "not found", name);
        return it->second;
    };
}

// Signed area of a triangle projected on the polygon's plane normal n.
double tri_area(const ObjScene& s, size_t t, glm::dvec3 n) {
    glm::dvec3 a = s.mesh.positions[s.mesh.indices[3 * t]];
    glm::dvec3 b = s.mesh.positions[s.mesh.indices[3 * t + 1]];
    glm::dvec3 c = s.mesh.positions[s.mesh.indices[3 * t + 2]];
    return 0.5 * glm::dot(glm::cross(b - a, c - a), n);
}

} // namespace

TEST_CASE("obj: a triangle, a quad, negative indices", "[obj]") {
    ObjScene s = must_parse("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf -4 -3 -2 -1\n");
    CHECK(s.position_count == 4);
    CHECK(s.face_count == 2);
    CHECK(s.mesh.positions.size() == 4);
    REQUIRE(s.mesh.triangle_count() == 3);
    CHECK(s.mesh.indices == std::vector<uint32_t>{0, 1, 2, 0, 1, 2, 0, 2, 3});
    CHECK(s.mesh.normals.empty()); // no vn, smoothing off: flat shading by the rasterizer
    CHECK(s.mesh.uvs.empty());
    CHECK(s.triangle_face == std::vector<uint32_t>{0, 1, 1});
    CHECK(s.group_names == std::vector<std::string>{""});
    CHECK(s.materials.size() == 1);
    CHECK(s.materials[0].mtl.name.empty());
    CHECK(s.warnings.empty());
}

TEST_CASE("obj: corners unified per (v, vt, vn)", "[obj]") {
    ObjScene s = must_parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvt 0.5 0.5\nvn 0 0 1\n"
                            "f 1/1/1 2/2/1 3/3/1\nf 1/4/1 3/3/1 2/2/1\n");
    CHECK(s.mesh.positions.size() == 4); // 1/1/1 and 1/4/1 differ
    CHECK(s.mesh.indices == std::vector<uint32_t>{0, 1, 2, 3, 2, 1});
    CHECK(s.mesh.uvs[3] == glm::vec2(0.5f, 0.5f));
    CHECK(s.mesh.normals.size() == 4);
    // A corner without vt gets (0,0) when others have one.
    ObjScene m = must_parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.25 0.75\nf 1/1 2 3\n");
    CHECK(m.mesh.uvs == std::vector<glm::vec2>{{0.25f, 0.75f}, {0.0f, 0.0f}, {0.0f, 0.0f}});
}

TEST_CASE("obj: numbers are read exactly, w and vertex colours", "[obj]") {
    ObjScene s = must_parse("v 0.1 +2. -3e-2 1.0\nv 1e2 2.5E1 .5 1 0.5 0\nv 3 4 5\nf 1 2 3\n");
    CHECK(s.mesh.positions[0] == glm::vec3(0.1f, 2.0f, -0.03f));
    CHECK(s.mesh.positions[1] == glm::vec3(100.0f, 25.0f, 0.5f));
    REQUIRE(s.colors.size() == 3);
    CHECK(s.colors[0] == glm::vec3(1.0f)); // no colour given: white
    CHECK(s.colors[1] == glm::vec3(1.0f, 0.5f, 0.0f));
    // Too small for a float reads as 0, as an IEEE conversion gives (it used
    // to be refused as malformed).
    ObjScene u = must_parse("v 1e-50 -1e-400 2\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    CHECK(u.mesh.positions[0] == glm::vec3(0.0f, 0.0f, 2.0f));
}

TEST_CASE("obj: concave polygons are ear-clipped in their plane", "[obj]") {
    // An arrow (concave at vertex 4); a fan from vertex 0 would cover the notch.
    const char* arrow = "v 0 0 0\nv 4 0 0\nv 4 4 0\nv 2 1 0\nv 0 4 0\nf 1 2 3 4 5\n";
    ObjScene s = must_parse(arrow);
    REQUIRE(s.mesh.triangle_count() == 3);
    double total = 0;
    for (size_t t = 0; t < 3; ++t) {
        double a = tri_area(s, t, {0, 0, 1});
        CHECK(a > 0.0); // same winding as the polygon, none flipped
        total += a;
    }
    CHECK(total == Approx(16.0 - 6.0)); // square minus the notch (triangle 4-wide, 3 deep)

    // The same arrow tilted out of every axis plane.
    std::string tilted;
    const double p[5][2] = {{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}};
    const glm::dvec3 u = glm::normalize(glm::dvec3(1, 1, 0)), w = glm::normalize(glm::dvec3(-1, 1, 2));
    for (auto& q : p) {
        glm::dvec3 x = q[0] * u + q[1] * w;
        tilted += "v " + std::to_string(x.x) + " " + std::to_string(x.y) + " " + std::to_string(x.z) + "\n";
    }
    tilted += "f 1 2 3 4 5\n";
    ObjScene t = must_parse(tilted);
    REQUIRE(t.mesh.triangle_count() == 3);
    glm::dvec3 n = glm::cross(u, w);
    double sum = 0;
    for (size_t i = 0; i < 3; ++i) {
        CHECK(tri_area(t, i, n) > 0.0);
        sum += tri_area(t, i, n);
    }
    CHECK(sum == Approx(10.0).epsilon(1e-5));
}

TEST_CASE("obj: degenerate and hostile polygons finish with n-2 triangles", "[obj]") {
    // Collinear corners and repeated corners.
    ObjScene a = must_parse("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nf 1 2 3 4\nf 1 1 1 2 2\n");
    CHECK(a.mesh.triangle_count() == 2 + 3);
    // A self-intersecting 1000-gon (a star walking round 7 times).
    std::string s;
    const int n = 1000;
    for (int i = 0; i < n; ++i) {
        double ang = 2.0 * 3.141592653589793 * 7.0 * i / n;
        double r = (i % 2) ? 1.0 : 0.3;
        s += "v " + std::to_string(r * std::cos(ang)) + " " + std::to_string(r * std::sin(ang)) + " 0\n";
    }
    s += "f";
    for (int i = 1; i <= n; ++i) {
        s += ' ';
        s += std::to_string(i);
    }
    s += "\n";
    ObjScene b = must_parse(s);
    CHECK(b.mesh.triangle_count() == size_t(n - 2));
}

TEST_CASE("obj: normals — given, smooth per smoothing group, flat", "[obj]") {
    // Two triangles sharing an edge, folded; smoothing group 1: shared corners share one normal.
    const std::string fold = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
    ObjScene s = must_parse(fold + "s 1\nf 1 2 3\nf 1 4 2\n");
    CHECK(s.mesh.positions.size() == 4);
    REQUIRE(s.mesh.normals.size() == 4);
    glm::vec3 shared = s.mesh.normals[0];
    CHECK(shared.x == Approx(0.0));
    CHECK(shared.y == Approx(std::sqrt(0.5)));
    CHECK(shared.z == Approx(std::sqrt(0.5)));
    CHECK(s.mesh.normals[2] == glm::vec3(0, 0, 1)); // only in the first triangle
    // s off once normals exist: flat, corners not shared between faces.
    ObjScene f = must_parse(fold + "vn 1 0 0\ns off\nf 1 2 3\nf 1 4 2//1\n");
    CHECK(f.mesh.positions.size() == 6);
    CHECK(f.mesh.normals[0] == glm::vec3(0, 0, 1));
    CHECK(f.mesh.normals[3] == glm::vec3(0, 1, 0));
    CHECK(f.mesh.normals[5] == glm::vec3(1, 0, 0)); // the given one
    // Different smoothing groups do not share.
    ObjScene g = must_parse(fold + "s 1\nf 1 2 3\ns 2\nf 1 4 2\n");
    CHECK(g.mesh.positions.size() == 6);
}

TEST_CASE("obj: groups, objects, materials per triangle", "[obj]") {
    const std::string mtl =
        "newmtl bark\nKd 0.5 0.25 0.125\nKs 0.1\nNs 12\nmap_Kd -o 0.1 0.2 -clamp on bark tex.png\n"
        "newmtl  leaf green \nd 0.5\nmap_d -bm 2 alpha.png\nnewmtl tr\nTr 0.25\n";
    ObjScene s =
        must_parse("mtllib trees.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                   "o tree\ng front cube\nusemtl bark\nf 1 2 3\n"
                   "usemtl leaf green\nf 1 2 3\ng back\nf 1 2 3\no other\nusemtl nope\nf 1 2 3\nusemtl tr\n",
                   reader_of({{"trees.mtl", mtl}}));
    CHECK(s.object_names == std::vector<std::string>{"tree", "other"});
    CHECK(s.group_names == std::vector<std::string>{"front cube", "back"});
    CHECK(s.triangle_group == std::vector<uint32_t>{0, 0, 1, 1});
    CHECK(s.triangle_object == std::vector<uint32_t>{0, 0, 0, 1});
    CHECK(s.mesh.material_ids == std::vector<uint16_t>{0, 1, 1, 2});
    REQUIRE(s.materials.size() == 3); // "tr" is never used by a face
    CHECK(s.materials[0].defined);
    CHECK(s.materials[0].mtl.diffuse == glm::vec3(0.5f, 0.25f, 0.125f));
    CHECK(s.materials[0].mtl.specular == glm::vec3(0.1f));
    CHECK(s.materials[0].mtl.shininess == 12.0f);
    CHECK(s.materials[0].mtl.map_kd == "bark tex.png");
    CHECK(s.materials[1].mtl.name == "leaf green");
    CHECK(s.materials[1].mtl.opacity == 0.5f);
    CHECK(s.materials[1].mtl.map_d == "alpha.png");
    CHECK_FALSE(s.materials[2].defined);
    CHECK(s.mesh.materials.size() == 3);
    CHECK(s.mesh.materials[0].diffuse == glm::vec3(0.5f, 0.25f, 0.125f));
    CHECK(s.libraries == std::vector<std::string>{"trees.mtl"});
    REQUIRE(s.warnings.size() == 2);
    // What a peer renderer would apply and Canopy does not is said (-bm, a bump
    // multiplier, changes nothing here).
    CHECK(s.warnings[0].to_string() == "trees.mtl:5: map_Kd options '-o 0.1 0.2 -clamp on' are not "
                                       "supported; the texture is drawn without them");
    CHECK(s.warnings[1].to_string() ==
          "t.obj:15: material 'nope' is not defined by any material library; defaults used");
}

TEST_CASE("obj: mtllib lists, escaped spaces, missing libraries", "[obj]") {
    const std::string body = "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m\nf 1 2 3\n";
    ObjScene s =
        must_parse("mtllib a.mtl my\\ lib.mtl\n" + body, reader_of({{"my lib.mtl", "newmtl m\nKd 1 0 0\n"}}));
    CHECK(s.libraries == std::vector<std::string>{"my lib.mtl"});
    CHECK(s.materials[0].defined);
    REQUIRE(s.warnings.size() == 1);
    CHECK(s.warnings[0].to_string() == "t.obj:1: cannot read material library 'a.mtl': a.mtl: not found");
    ObjScene w = must_parse("mtllib my lib file\n" + body, reader_of({{"my lib file", "newmtl m\n"}}));
    CHECK(w.libraries == std::vector<std::string>{"my lib file"});
    // An MTL error is the OBJ's error, naming the MTL file and line.
    CHECK(error_of("mtllib x.mtl\n" + body, reader_of({{"x.mtl", "newmtl m\nKd 1 zero 0\n"}})) ==
          "x.mtl:2: Kd: expected 1 or 3 numbers, got '1 zero 0'");
}

TEST_CASE("obj: l and p are counted and skipped; unknown statements warn once", "[obj]") {
    ObjScene s =
        must_parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3 1\np 1\np -1\np 2\nvp 0.5\nvp 0.2\nf 1 2 3\n");
    CHECK(s.line_statements == 2);
    CHECK(s.point_statements == 3);
    CHECK(s.mesh.triangle_count() == 1);
    REQUIRE(s.warnings.size() == 1);
    CHECK(s.warnings[0].to_string() == "t.obj:9: unsupported statement 'vp' skipped");
}

TEST_CASE("obj: text forms — BOM, CRLF, continuation, comments, no final newline", "[obj]") {
    ObjScene s = must_parse("\xEF\xBB\xBFv 0 0 0\r\nv 1 0 0 # a comment\r\n# whole line\r\n\r\nv 0 \\\r\n 1 "
                            "0\r\nf 1 \\\n2 \\\n3");
    CHECK(s.position_count == 3);
    CHECK(s.mesh.positions[2] == glm::vec3(0, 1, 0));
    CHECK(s.mesh.triangle_count() == 1);
    // The line of a joined statement is its first line.
    CHECK(error_of("v 0 0 0\nf 1 \\\n 2 \\\n 7\n") ==
          "t.obj:2: vertex index 2 is out of range (1 vertex defined so far)");
    // A long face line (900 corners) is fine up to the polygon limit.
    std::string longline = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf";
    for (int i = 0; i < 300; ++i) longline += " 1 2 3";
    longline += "\n";
    CHECK(must_parse(longline).mesh.triangle_count() == 898);
}

TEST_CASE("obj: uv and normal indices out of range are dropped with one warning per face", "[obj]") {
    ObjScene s = must_parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//5 3//0\n");
    REQUIRE(s.warnings.size() == 1);
    CHECK(s.warnings[0].to_string() ==
          "t.obj:5: normal index 5 is out of range (1 normal defined so far) (and 1 "
          "more in this face); those uv/normal indices are ignored");
    CHECK(s.mesh.normals.size() == 3);
}

TEST_CASE("obj: errors name the file, the line and what was wrong", "[obj]") {
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    CHECK(error_of(tri + "f 1 2 4\n") ==
          "t.obj:4: vertex index 4 is out of range (3 vertices defined so far)");
    CHECK(error_of(tri + "f 1 2 -4\n") ==
          "t.obj:4: vertex index -4 is out of range (3 vertices defined so far)");
    CHECK(error_of(tri + "f 0 1 2\n") == "t.obj:4: vertex index 0 is invalid (OBJ indices start at 1)");
    CHECK(error_of(tri + "f 1 2\n") == "t.obj:4: face needs at least 3 corners, got 2");
    CHECK(error_of(tri + "f 1 2 x\n") == "t.obj:4: malformed vertex index 'x'");
    CHECK(error_of(tri + "f 1 2 3/1/1/1\n") ==
          "t.obj:4: malformed face corner '3/1/1/1' (expected v, v/vt, v//vn or v/vt/vn)");
    CHECK(error_of(tri + "f 1 2 3/\n") ==
          "t.obj:4: malformed face corner '3/' (expected v, v/vt, v//vn or v/vt/vn)");
    CHECK(error_of(tri + "f 1 2 3/a\n") == "t.obj:4: malformed texture coordinate index 'a'");
    CHECK(error_of("v 1 2\n") == "t.obj:1: v needs x y z, x y z w or x y z r g b, got 2 numbers");
    CHECK(error_of("v 1 2 3.1+e2\n") == "t.obj:1: v: '3.1+e2' is not a number");
    CHECK(error_of("v 1 2 nan\n") == "t.obj:1: v: 'nan' is not a finite number");
    CHECK(error_of("v 1 2 1e39\n") == "t.obj:1: v: '1e39' is out of float range");
    CHECK(error_of("vn 1 2\n") == "t.obj:1: vn needs 3 numbers, got 2");
    CHECK(error_of("vt\n") == "t.obj:1: vt needs 1 to 3 numbers, got none");
    CHECK(error_of("s smooth\n") == "t.obj:1: s needs a smoothing group number or 'off', got 'smooth'");
    CHECK(error_of(std::string("v 0 0 0\nv 1\0 0 0\n", 18)) ==
          "t.obj:2: NUL byte in a text line (binary file?)");
    Result<ObjScene> u = parse_obj("\xFE\xFF\0v", "u.obj", {});
    REQUIRE_FALSE(u);
    CHECK(u.error().kind == ErrorKind::Unsupported);
    CHECK(u.error().to_string() == "u.obj:1: UTF-16 text is not supported; save the file as UTF-8 or ASCII");
}

TEST_CASE("obj: another tool's mesh format is named in the refusal", "[obj]") {
    const std::string tail =
        " file, not OBJ: canopy reads Wavefront OBJ; convert it first (e.g. `assimp export "
        "FILE out.obj`, Debian's assimp-utils)";
    std::string stl(84 + 50, '\0');
    stl.replace(0, 5, "model");
    stl[80] = 1; // one triangle
    const std::vector<std::pair<std::string, std::string>> cases = {
        {std::string("glTF\x02\0\0\0", 8), "a glTF binary (.glb)"},
        {"{\n  \"asset\": {\"version\": \"2.0\"}\n}\n", "a glTF (JSON)"},
        {"Kaydara FBX Binary  \0\x1a\0", "an FBX"},
        {"; FBX 7.4.0 project file\n", "an FBX (ASCII)"},
        {"ply\r\nformat ascii 1.0\n", "a PLY"},
        {"BLENDER-v293", "a Blender (.blend)"},
        {"<?xml version=\"1.0\"?>\n<COLLADA xmlns=\"x\">\n", "a COLLADA (.dae)"},
        {"solid tree\n facet normal 0 0 1\n", "an STL (ASCII)"},
        {stl, "a binary STL"}};
    for (const auto& [text, name] : cases) {
        Result<ObjScene> r = parse_obj(text, "m.obj", {});
        REQUIRE_FALSE(r);
        CHECK(r.error().kind == ErrorKind::Unsupported);
        CHECK(r.error().to_string() == "m.obj:1: this is " + name + tail);
    }
    // Not another format: refused as before (a one-byte-longer binary STL is not one).
    Result<ObjScene> odd = parse_obj(stl + "x", "m.obj", {});
    REQUIRE_FALSE(odd);
    CHECK(odd.error().to_string().find("this is") == std::string::npos);
    // An OBJ that names these formats in a comment is read.
    CHECK(parse_obj("# from <COLLADA> via glTF, solid facet\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "m.obj",
                    {}));
}

TEST_CASE("obj: limits are LimitExceeded", "[obj]") {
    std::string big = "v 0 0 0\nf";
    for (int i = 0; i <= canopy::io::limits::kMaxPolygonVertices; ++i) big += " 1";
    Result<ObjScene> r = parse_obj(big, "t.obj", {});
    REQUIRE_FALSE(r);
    CHECK(r.error().kind == ErrorKind::LimitExceeded);
    CHECK(r.error().to_string() == "t.obj:2: face has more than 1024 corners");
    std::string line = "# " + std::string(canopy::io::limits::kMaxLineBytes, 'x') + "\n";
    Result<ObjScene> l = parse_obj("v 0 0 0\n" + line, "t.obj", {});
    REQUIRE_FALSE(l);
    CHECK(l.error().kind == ErrorKind::LimitExceeded);
    CHECK(l.error().to_string() == "t.obj:2: line longer than 1048576 bytes");
}

TEST_CASE("mtl: statements, options, repeats, errors", "[mtl]") {
    using canopy::io::parse_mtl;
    auto lib = parse_mtl(
        "Kd 1 1 1\nnewmtl a\nKd 0.5\nTr 0.25\nmap_Kd -s 1 2 3 -texres 512 C:\\tex\\a b.jpg\nillum 2\n"
        "Kq 1\nKq 2\nnewmtl a\nKd 0 0 0\nnewmtl b\nKd spectral x.rfl\nd -halo 0.5\n",
        "m.mtl");
    REQUIRE(lib);
    REQUIRE(lib->materials.size() == 2);
    CHECK(lib->materials[0].diffuse == glm::vec3(0.5f));
    CHECK(lib->materials[0].opacity == 0.75f);
    CHECK(lib->materials[0].map_kd == "C:\\tex\\a b.jpg");
    CHECK(lib->materials[1].opacity == 0.5f);
    REQUIRE(lib->warnings.size() == 5);
    CHECK(lib->warnings[0].to_string() == "m.mtl:1: Kd before any newmtl is ignored");
    CHECK(lib->warnings[1].to_string() ==
          "m.mtl:5: map_Kd option '-s 1 2 3' is not supported; the texture is drawn without it");
    CHECK(lib->warnings[2].to_string() == "m.mtl:7: unknown statement 'Kq' skipped");
    CHECK(lib->warnings[3].to_string() ==
          "m.mtl:9: material 'a' defined again; the first definition is kept");
    CHECK(lib->warnings[4].to_string() == "m.mtl:12: Kd spectral is not supported; the default is kept");
    // Identity options, and those that change nothing here, are not remarked on.
    auto quiet = parse_mtl("newmtl a\nmap_Kd -s 1 1 1 -o 0 0 -blendu off -texres 512 -bm 2 -clamp off a.png\n"
                           "map_d -colorspace sRGB -boost 2 -cc off a.png\n",
                           "q.mtl");
    REQUIRE(quiet);
    CHECK(quiet->materials[0].map_kd == "a.png");
    CHECK(quiet->materials[0].map_d == "a.png");
    CHECK(quiet->warnings.empty());
    auto loud = parse_mtl("newmtl a\nmap_d -t 0 0.5 -mm 0.1 2 -type sphere -imfchan r a b.png\n", "l.mtl");
    REQUIRE(loud);
    CHECK(loud->materials[0].map_d == "a b.png");
    REQUIRE(loud->warnings.size() == 1);
    CHECK(loud->warnings[0].to_string() ==
          "l.mtl:2: map_d options '-t 0 0.5 -mm 0.1 2 -type sphere -imfchan r' "
          "are not supported; the texture is drawn without them");
    auto bad = parse_mtl("newmtl a\nNs 1 2\n", "m.mtl");
    REQUIRE_FALSE(bad);
    CHECK(bad.error().to_string() == "m.mtl:2: Ns: expected one number, got '1 2'");
}

TEST_CASE("mtl: Blender's linear Kd is sRGB-encoded for display; others are drawn as written", "[mtl]") {
    using canopy::io::detect_kd_space;
    using canopy::io::display_diffuse;
    using canopy::io::KdSpace;
    CHECK(detect_kd_space("# Blender MTL File: 'CommonTree_1.blend'\n# Material Count: 2\n") ==
          KdSpace::Linear);
    CHECK(detect_kd_space("# Blender v2.79 (sub 0) MTL File: 'x.blend'\n") == KdSpace::Linear);
    CHECK(detect_kd_space("\xEF\xBB\xBF# Blender 3.6.0 MTL File: 'None'\r\n") == KdSpace::Linear);
    CHECK(
        detect_kd_space("# File produced by Open Asset Import Library (http://www.assimp.sf.net)\n# (assimp "
                        "v5.2.0)\n") == KdSpace::Linear);
    CHECK(detect_kd_space("# File produced by Open Asset Import Library\n") ==
          KdSpace::Display); // not its line
    CHECK(detect_kd_space("# 3ds Max Wavefront OBJ Exporter\n") == KdSpace::Display);
    CHECK(detect_kd_space("newmtl a\n# Blender MTL File\n") == KdSpace::Display); // not the first line
    CHECK(detect_kd_space("") == KdSpace::Display);
    // The sRGB transfer function: its linear toe, its knee, 0.5 and the ends.
    CHECK(display_diffuse(glm::vec3(0.5f), KdSpace::Display) == glm::vec3(0.5f));
    const glm::vec3 d = display_diffuse(glm::vec3(0.0f, 0.002f, 0.5f), KdSpace::Linear);
    CHECK(d.x == 0.0f);
    CHECK(d.y == float(12.92 * double(0.002f)));
    CHECK(d.z == Approx(0.735356983).epsilon(1e-6));
    CHECK(display_diffuse(glm::vec3(1.0f, -1.0f, 0.0031308f), KdSpace::Linear).x == Approx(1.0f));
    CHECK(display_diffuse(glm::vec3(1.0f, -1.0f, 0.0031308f), KdSpace::Linear).y == 0.0f);
    // CommonTree_1's leaf green (Quaternius, written by Blender 2.79) as the
    // renderer gets it: a mid green, not the near-black of the raw values.
    ObjScene s = must_parse("mtllib t.mtl\nusemtl Green\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
                            reader_of({{"t.mtl", "# Blender MTL File: 'CommonTree_1.blend'\nnewmtl Green\n"
                                                 "Kd 0.069954 0.121857 0.047888\n"}}));
    REQUIRE(s.mesh.materials.size() == 1);
    CHECK(s.materials[0].mtl.kd_space == KdSpace::Linear);
    CHECK(s.materials[0].mtl.diffuse == glm::vec3(0.069954f, 0.121857f, 0.047888f)); // as written
    CHECK(canopy::raster::to_u8(s.mesh.materials[0].diffuse.r) == 0x4b);
    CHECK(canopy::raster::to_u8(s.mesh.materials[0].diffuse.g) == 0x62);
    CHECK(canopy::raster::to_u8(s.mesh.materials[0].diffuse.b) == 0x3e);
}
