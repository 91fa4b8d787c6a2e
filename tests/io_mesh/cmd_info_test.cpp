// canopy info, run as a program: the text and --json reports on a
// Quaternius tree, and the error for a binding to a missing material.
#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <string>

#include <sys/wait.h>

namespace {

struct Run {
    int code = -1;
    std::string out;
};

Run run(const std::string& args) {
    std::string cmd = std::string(CANOPY_BINARY) + " " + args + " 2>&1";
    Run r;
    FILE* p = popen(cmd.c_str(), "r");
    REQUIRE(p != nullptr);
    std::array<char, 4096> buf;
    size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
    int status = pclose(p);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

const std::string kTree1 = std::string(CANOPY_TEST_DATA) + "/obj/meshes/quaternius-trees/OBJ/Tree_1.obj";
const std::string kTex = std::string(CANOPY_TEST_DATA) + "/meshes/quaternius-trees/Textures";

} // namespace

TEST_CASE("canopy info: text") {
    Run r = run("info " + kTree1 + " --textures-dir " + kTex +
                " --texture Bark=Tree_Bark.jpg --texture Tree_Leaves=Tree_Leaves.png");
    REQUIRE(r.code == 0);
    CHECK(r.out.find("vertices:   515 positions, 607 texcoords, 543 normals -> 655 unified\n") !=
          std::string::npos);
    CHECK(r.out.find("triangles:  804 (from 388 faces)\n") != std::string::npos);
    // Blender wrote Kd 0.64 (linear): drawn as #d1d1d1 times the texture.
    CHECK(r.out.find("  'Bark' colour #d1d1d1 (Kd linear) texture " + kTex + "/Tree_Bark.jpg (binding)\n") !=
          std::string::npos);
    CHECK(r.out.find("leaves:     15 (360 triangles)\n") != std::string::npos);
    CHECK(r.out.find("warnings:   0\n") != std::string::npos);
}

TEST_CASE("canopy info: --json") {
    Run r = run("info --json " + kTree1);
    REQUIRE(r.code == 0);
    CHECK(r.out.front() == '{');
    CHECK(r.out.find("\"leaves\" : 15,") != std::string::npos);
    CHECK(r.out.find("\"triangles\" : 804,") != std::string::npos);
    CHECK(r.out.find("\"bark_parts\" : 8,") != std::string::npos);
    CHECK(r.out.find("\"name\" : \"Tree_Leaves\"") != std::string::npos);
}

TEST_CASE("canopy info: a binding to a material the mesh lacks") {
    Run r = run("info " + kTree1 + " --texture Leaf=x.png");
    CHECK(r.code == 3);
    CHECK(r.out == "canopy: texture binding 'Leaf=x.png': the mesh has no material 'Leaf' (it has 'Bark', "
                   "'Tree_Leaves')\n");
}
