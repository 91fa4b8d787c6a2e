// What a mesh, a scene file or an L-system may read: only inside its own
// folder (symbolic links resolved), unless --allow-outside-paths or the
// scene key says otherwise; a file that is not of the expected kind is
// refused before any of it is echoed (docs/security.md).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/cli_run.hpp"

namespace fs = std::filesystem;
using canopy::test::run_canopy;
using canopy::test::tmp;

namespace {

const char* kSecret = "root:$6$s3cr3t-hash:19000:0:99999:7:::\n";

void write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
}

// <base>/in holds the inputs, <base>/out what they must not reach.
struct Layout {
    fs::path base, in, out;
    explicit Layout(const std::string& name) {
        base = fs::weakly_canonical(fs::path(tmp("confine-" + name)));
        fs::remove_all(base);
        in = base / "in";
        out = base / "out";
        write(out / "secret.txt", kSecret);
        write(out / "real.mtl", "newmtl Leaf\nKd 0 1 0\n");
        fs::copy_file(fs::path(CANOPY_TEST_DATA) / "images/pngsuite/png/basn2c08.png", out / "pic.png");
        fs::create_directories(in);
    }
    ~Layout() { fs::remove_all(base); }
    // A one-triangle OBJ naming `mtllib`, using material Leaf.
    std::string obj(const std::string& name, const std::string& mtllib) const {
        const fs::path p = in / name;
        write(p, "v 0 0 0\nv 1 0 0\nv 0 1 0\nmtllib " + mtllib + "\nusemtl Leaf\nf 1 2 3\n");
        return p.string();
    }
};

} // namespace

TEST_CASE("confine: mtllib outside the mesh's folder is refused, naming file and line", "[cli][security]") {
    Layout l("mtllib");
    std::string err;
    const std::string png = (l.base / "t.png").string();
    const std::string abs = l.obj("abs.obj", (l.out / "real.mtl").string());
    CHECK(run_canopy("render " + abs + " --size 32x32 -o " + png, &err) == 3);
    CHECK(err == "canopy: " + abs + ":4: mtllib '" + (l.out / "real.mtl").string() +
                     "' is outside the mesh's folder; --allow-outside-paths reads it\n");
    const std::string up = l.obj("up.obj", "../out/real.mtl");
    CHECK(run_canopy("info " + up, &err) == 3);
    CHECK(err == "canopy: " + up +
                     ":4: mtllib '../out/real.mtl' is outside the mesh's folder; "
                     "--allow-outside-paths reads it\n");
    // The user's own choice: allowed.
    CHECK(run_canopy("info " + up + " --allow-outside-paths", &err) == 0);
    // A symbolic link inside the folder that leads out of it is outside.
    fs::create_symlink(l.out / "real.mtl", l.in / "link.mtl");
    const std::string link = l.obj("link.obj", "link.mtl");
    CHECK(run_canopy("render " + link + " --size 32x32 -o " + png, &err) == 3);
    CHECK(err == "canopy: " + link +
                     ":4: mtllib 'link.mtl' is outside the mesh's folder; "
                     "--allow-outside-paths reads it\n");
    // A library inside the folder (and a link that stays inside) is read.
    write(l.in / "sub/inside.mtl", "newmtl Leaf\nKd 0 1 0\n");
    fs::create_symlink(l.in / "sub/inside.mtl", l.in / "inner.mtl");
    CHECK(run_canopy("info " + l.obj("inner.obj", "inner.mtl"), &err) == 0);
    CHECK(err.empty());
    CHECK(!fs::exists(png));
}

TEST_CASE("confine: a library that is not MTL text is refused without echoing it", "[cli][security]") {
    Layout l("not-mtl");
    std::string err, out;
    const std::string obj = l.obj("t.obj", "../out/secret.txt");
    CHECK(run_canopy("info --json " + obj + " --allow-outside-paths", &err, &out) == 3);
    CHECK(err == "canopy: ../out/secret.txt:1: not an MTL file: its first statement is not one MTL has\n");
    CHECK(out.empty());
    CHECK(err.find("s3cr3t") == std::string::npos);
}

TEST_CASE("confine: map_Kd outside the mesh's folders is refused", "[cli][security]") {
    Layout l("map-kd");
    std::string err;
    write(l.in / "t.mtl", "newmtl Leaf\nKd 0 1 0\nmap_Kd ../out/pic.png\n");
    const std::string obj = l.obj("t.obj", "t.mtl");
    const std::string png = (l.base / "t.png").string();
    CHECK(run_canopy("render " + obj + " --size 32x32 -o " + png, &err) == 3);
    CHECK(err == "canopy: t.mtl:3: map_Kd '../out/pic.png' is outside the mesh's folder and texture folders; "
                 "--allow-outside-paths reads it\n");
    CHECK(!fs::exists(png));
    // A --textures-dir given by the user is a folder the mesh may use.
    write(l.in / "t.mtl", "newmtl Leaf\nKd 0 1 0\nmap_Kd pic.png\n");
    CHECK(run_canopy("info " + obj + " --textures-dir " + l.out.string(), &err) == 0);
    // So is a binding given on the command line, from anywhere.
    write(l.in / "t.mtl", "newmtl Leaf\nKd 0 1 0\n");
    CHECK(run_canopy("info " + obj + " --texture Leaf=" + (l.out / "pic.png").string(), &err) == 0);
    CHECK(err.empty());
}

TEST_CASE("confine: a scene file reads only inside its folder unless it says so", "[cli][security]") {
    Layout l("scene");
    std::string err;
    const std::string secret = (l.out / "secret.txt").string();
    const fs::path scene = l.in / "scene.toml";
    const std::string png = (l.base / "t.png").string();
    write(scene, "size = [32, 32]\n[tree]\nmesh = \"" + secret + "\"\n");
    CHECK(run_canopy("render " + scene.string() + " -o " + png, &err) == 3);
    CHECK(err == "canopy: " + scene.string() + ":3:1: tree.mesh: '" + secret +
                     "' is outside the scene file's folder; allow_outside_paths = true under [tree] or "
                     "--allow-outside-paths reads it\n");
    write(scene, "[tree]\nlsystem = \"../out/x.l\"\n");
    CHECK(run_canopy("render " + scene.string() + " -o " + png, &err) == 3);
    CHECK(err == "canopy: " + scene.string() + ":2:1: tree.lsystem: '" + (l.out / "x.l").string() +
                     "' is outside the scene file's folder; allow_outside_paths = true under [tree] or "
                     "--allow-outside-paths reads it\n");
    // The key lets it out; the file, not being an OBJ, is then refused unread.
    write(scene, "size = [32, 32]\n[tree]\nallow_outside_paths = true\nmesh = \"" + secret + "\"\n");
    CHECK(run_canopy("render " + scene.string() + " -o " + png, &err) == 3);
    CHECK(err == "canopy: " + secret + ":1: not an OBJ file: its first statement is not one OBJ has\n");
    CHECK(err.find("s3cr3t") == std::string::npos);
    // The command line pins it off: the file cannot lift it then.
    CHECK(run_canopy("render " + scene.string() + " --allow-outside-paths=false -o " + png, &err) == 3);
    CHECK(err.find("is outside the scene file's folder") != std::string::npos);
    CHECK(!fs::exists(png));
}

TEST_CASE("confine: #include outside the L-system file's folder is refused", "[cli][security]") {
    Layout l("include");
    std::string err, out;
    write(l.out / "defs.l", "#define N 2\n");
    const fs::path lsys = l.in / "t.l";
    write(lsys, "#include \"../out/defs.l\"\nAxiom: F\nderivation length: 1\nF --> FF\nendlsystem\n");
    CHECK(run_canopy("lsystem " + lsys.string(), &err, &out) == 3);
    CHECK(err == "canopy: " + lsys.string() +
                     ":1:10: #include \"../out/defs.l\": is outside the L-system file's folder; "
                     "--allow-outside-paths reads it\n");
    CHECK(run_canopy("lsystem " + lsys.string() + " --allow-outside-paths", &err, &out) == 0);
    // An include inside the folder (nested folders too) is read.
    write(l.in / "inc/defs.l", "#define N 2\n");
    write(lsys, "#include \"inc/defs.l\"\nAxiom: F\nderivation length: 1\nF --> FF\nendlsystem\n");
    CHECK(run_canopy("lsystem " + lsys.string(), &err, &out) == 0);
}

TEST_CASE("confine: a binary file given as a mesh is refused before any of it is echoed", "[cli][security]") {
    Layout l("binary");
    std::string err, out;
    const fs::path obj = l.in / "b.obj";
    write(obj, std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
    CHECK(run_canopy("info --json " + obj.string(), &err, &out) == 3);
    CHECK(err == "canopy: " + obj.string() + ":2: control byte 0x1a in a text line (binary file?)\n");
    CHECK(out.empty());
}
