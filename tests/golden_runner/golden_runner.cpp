// canopy_golden: renders every golden scene of every style and checks the
// pixel hashes against tests/golden/HASHES, on each Highway target in turn.
// One program for every leg of docs/determinism.md: x86-64 and arm64 (under
// qemu), gcc and clang, -O0 to -O3 and -Os. The library scenes are built as
// the golden tests build them; the mesh scenes run `canopy render` and the
// animation frames `canopy animate` in-process (the canopy_cli library), so a
// forced target reaches the CLI's path too.
//
//   canopy_golden [--targets all|best|NAME,NAME...] [--scene SUBSTRING]
//                 [--golden DIR] [--data DIR] [--list-targets] [--print]
//
// Exit 0 when every scene on every chosen target gives its HASHES line; 1
// on any difference (each one named, its image written to /tmp), on a scene
// HASHES lacks or a HASHES line no scene renders; 2 on bad usage.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>
#ifndef CANOPY_GOLDEN_CONSUMER
#include <hwy/highway.h>
#include <hwy/targets.h>
#endif

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "io/image_io.hpp"
#include "npr/blobs/render_blobs.hpp"
#include "npr/regions/palette.hpp"
#include "npr/regions/render_regions.hpp"
#include "plant/presets.hpp"
#include "raster/scenes.hpp"
#include "support/hashes.hpp"
#include "support/sha256.hpp"

namespace canopy::cli {
// main.cpp's, which this program does not link.
int report(const Error& e) {
    std::fprintf(stderr, "canopy: %s\n", e.to_string().c_str());
    return exit_code_for(e);
}
} // namespace canopy::cli

namespace {

// The Highway targets to walk. A consumer's build (canopy_golden_consumer in
// tests/CMakeLists.txt: -O3 -march=native -ffp-contract=fast, or -ffast-math)
// includes only Canopy's headers, not Highway's, and takes the one target
// the library dispatches to, as a consumer's program would.
#ifndef CANOPY_GOLDEN_CONSUMER
std::vector<int64_t> target_list() {
    return hwy::SupportedAndGeneratedTargets();
}
void force_target(int64_t t) {
    hwy::SetSupportedTargetsForTest(t);
    (void)hwy::SupportedTargets();
}
const char* target_name(int64_t t) {
    return hwy::TargetName(t);
}
#else
std::vector<int64_t> target_list() {
    return {0};
}
void force_target(int64_t) {}
const char* target_name(int64_t) {
    return "dispatch";
}
#endif

using namespace canopy;
using Image = raster::ImageRGBA8;

std::string g_data = CANOPY_TEST_DATA;
std::string g_error; // why the last render failed

struct Scene {
    std::string name;
    std::function<bool(Image&)> render;
};

// --- the library scenes, as tests/raster, tests/npr_blobs, tests/npr_regions draw them

const plant::TreeModel& broadleaf() {
    static const plant::TreeModel m = [] {
        auto t = plant::grow_preset(*plant::find_preset("broadleaf"));
        if (!t) {
            std::fprintf(stderr, "canopy_golden: %s\n", t.error().to_string().c_str());
            std::exit(1);
        }
        return t->model;
    }();
    return m;
}

bool raster_scene(const test::Scene& s, bool ids, Image& out) {
    test::Rendered r = test::render(s, 1, false);
    if (ids)
        raster::shade_ids(r.g, {}, out);
    else
        out = std::move(r.image);
    return true;
}

// tests/npr_blobs/blob_scene.hpp's preset_camera.
raster::Camera blob_camera(int size) {
    const plant::Bounds b = plant::bounds_of(broadleaf());
    return raster::frame_bounds(glm::vec3(b.min), glm::vec3(b.max),
                                -glm::vec3(plant::find_preset("broadleaf")->camera_direction),
                                glm::vec3(0, 1, 0), 35.0f, size, size, 1.05f);
}

bool blobs_scene(bool edges, Image& out, int samples = 1) {
    npr::blobs::BlobOptions o;
    if (edges) {
        o.silhouettes = true;
        o.silhouette_tone = 1.0f;
        o.outline_color = glm::vec3(1.0f);
        o.control_points = 10;
    }
    raster::ThreadPool pool(edges ? 2 : 1);
    if (samples > 1) { // tests/npr_blobs/frame_test.cpp's multisampled frame
        auto scene = npr::blobs::build_blob_scene(broadleaf(), o);
        if (!scene) return g_error = scene.error().to_string(), false;
        npr::blobs::BlobFrame f;
        npr::blobs::BlobRenderOptions how;
        how.samples = samples;
        if (Status s = npr::blobs::render_blobs_into(*scene, o, blob_camera(256), pool, f, how); !s)
            return g_error = s.error().to_string(), false;
        out = std::move(f.image);
        return true;
    }
    auto f = npr::blobs::render_blobs(broadleaf(), o, blob_camera(256), pool);
    if (!f) return g_error = f.error().to_string(), false;
    out = std::move(f->image);
    return true;
}

// tests/npr_regions/frame_test.cpp's camera and frame.
bool regions_scene(const char* preset, Image& out, int samples = 1) {
    auto o = npr::regions::region_preset(preset);
    if (!o) return g_error = o.error().to_string(), false;
    const plant::Bounds b = plant::bounds_of(broadleaf());
    const raster::Camera cam = raster::frame_bounds(
        glm::vec3(b.min), glm::vec3(b.max), glm::vec3(plant::find_preset("broadleaf")->camera_direction),
        {0, 1, 0}, 35.0f, 160, 160);
    raster::ThreadPool pool(1);
    npr::regions::RegionRenderOptions ro;
    ro.samples = samples;
    auto f = npr::regions::render_regions(broadleaf(), *o, cam, pool, nullptr, ro);
    if (!f) return g_error = f.error().to_string(), false;
    out = std::move(f->image);
    return true;
}

// --- `canopy render ARGS -o TMP` in-process, as tests/io_mesh runs it

// `canopy COMMAND ARGS` in-process; `written` is the file it writes.
bool cli_run(const std::string& command, const std::string& args, const std::string& written, Image& out) {
    std::vector<std::string> words{"canopy"};
    std::istringstream ss(command + " " + args);
    for (std::string w; ss >> w;) words.push_back(w);
    std::vector<const char*> argv;
    for (const auto& w : words) argv.push_back(w.c_str());
    CLI::App app{"canopy", "canopy"};
    app.require_subcommand(1);
    cli::Runner run = command == "animate" ? cli::add_animate(app) : cli::add_render(app);
    try {
        app.parse(int(argv.size()), argv.data());
    } catch (const CLI::ParseError& e) {
        return g_error = std::string("bad arguments: ") + e.what(), false;
    }
    if (int code = run(); code != 0)
        return g_error = "canopy " + command + " exited " + std::to_string(code), false;
    auto img = io::read_image(written);
    if (!img) return g_error = img.error().to_string(), false;
    out = std::move(*img);
    return true;
}

bool cli_scene(const std::string& args, Image& out) {
    const std::string png = "/tmp/canopy-golden-" + std::to_string(::getpid()) + ".png";
    const bool ok = cli_run("render", args + " -o " + png, png, out);
    std::remove(png.c_str());
    return ok;
}

// Frame `frame` of tests/cli_animate's golden turntable (scene
// "cli:animate"), rendered alone: a frame alone is the same frame of a
// whole run (tests/cli_animate proves it), so each golden is one run.
bool animate_scene(int frame, Image& out) {
    const std::string dir = "/tmp/canopy-golden-anim-" + std::to_string(::getpid());
    char file[32];
    std::snprintf(file, sizeof file, "/f_%03d.png", frame);
    const bool ok = cli_run("animate",
                            "--style blobs --size 128x128 --frame-count 12 --keyframe-every 4 --quiet "
                            "--threads 1 --frames " +
                                std::to_string(frame) + " -o " + dir + "/f_%03d.png",
                            dir + file, out);
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
    return ok;
}

// The scene drawn by render_phong at `samples` per pixel (raster/samples.hpp).
bool msaa_scene(const test::Scene& s, int samples, Image& out) {
    raster::ThreadPool pool(1);
    const raster::ClipMesh cm = raster::transform(s.mesh, s.camera, pool);
    raster::DrawOptions d;
    d.samples = samples;
    if (Status st = raster::render_phong(cm, d, s.lights, {}, out, pool); !st) {
        g_error = st.error().to_string();
        return false;
    }
    return true;
}

std::string mesh_args(const char* tree, bool bark) {
    std::string a = g_data + "/obj/meshes/quaternius-trees/OBJ/" + tree + ".obj --textures-dir " + g_data +
                    "/meshes/quaternius-trees/Textures --size 128x128 --threads 1";
    if (bark) a += " --texture Bark=Tree_Bark.jpg";
    return a;
}

std::vector<Scene> scenes() {
    std::vector<Scene> s;
    s.push_back(
        {"raster_lit_sphere", [](Image& o) { return raster_scene(test::lit_sphere(128), false, o); }});
    s.push_back(
        {"raster_cutout_quad", [](Image& o) { return raster_scene(test::cutout_quad(128), false, o); }});
    s.push_back({"raster_interpenetrating",
                 [](Image& o) { return raster_scene(test::interpenetrating(128), false, o); }});
    s.push_back({"raster_interpenetrating_ids",
                 [](Image& o) { return raster_scene(test::interpenetrating(128), true, o); }});
    s.push_back({"raster_lit_sphere_4x", [](Image& o) { return msaa_scene(test::lit_sphere(128), 4, o); }});
    s.push_back(
        {"raster_cutout_quad_16x", [](Image& o) { return msaa_scene(test::cutout_quad(128), 16, o); }});
    s.push_back({"blobs_broadleaf_256", [](Image& o) { return blobs_scene(false, o); }});
    s.push_back({"blobs_broadleaf_256_edges", [](Image& o) { return blobs_scene(true, o); }});
    s.push_back({"blobs_broadleaf_256_4x", [](Image& o) { return blobs_scene(false, o, 4); }});
    for (const char* p : {"paper", "oil", "watercolor"})
        s.push_back({std::string("regions_") + p + "_160", [p](Image& o) { return regions_scene(p, o); }});
    s.push_back({"regions_oil_160_4x", [](Image& o) { return regions_scene("oil", o, 4); }});
    // tests/io_mesh/render_mesh_test.cpp's trees (Birch_3 binds no Bark).
    for (const char* t : {"Tree_1", "Tree_3", "Pine_1", "Birch_3", "DeadTree_1"}) {
        const bool bark = std::strcmp(t, "Birch_3") != 0;
        s.push_back({std::string("mesh_photo_") + t + "_128",
                     [t, bark](Image& o) { return cli_scene(mesh_args(t, bark), o); }});
    }
    s.push_back({"mesh_photo_Tree_1_128_8x",
                 [](Image& o) { return cli_scene(mesh_args("Tree_1", true) + " --samples 8", o); }});
    for (const char* t : {"Tree_1", "Birch_3"})
        for (const char* style : {"regions", "blobs"}) {
            const bool bark = std::strcmp(t, "Birch_3") != 0;
            s.push_back({std::string("mesh_") + style + "_" + t + "_128", [t, bark, style](Image& o) {
                             return cli_scene(mesh_args(t, bark) + " --style " + style, o);
                         }});
        }
    for (int f : {0, 5, 11})
        s.push_back({"anim_blobs_turntable_128_f" + std::to_string(f),
                     [f](Image& o) { return animate_scene(f, o); }});
    return s;
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : s) {
        if (c == sep) {
            if (!cur.empty()) out.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) out.push_back(cur);
    return out;
}

bool same_name(const char* a, const std::string& b) {
    if (std::strlen(a) != b.size()) return false;
    for (size_t i = 0; i < b.size(); ++i)
        if (std::tolower((unsigned char)a[i]) != std::tolower((unsigned char)b[i])) return false;
    return true;
}

} // namespace

int main(int argc, char** argv) {
    std::string golden = CANOPY_GOLDEN, targets_arg = "all", only;
    bool list_targets = false, print = false;
    CLI::App app{"canopy_golden: every golden scene on every Highway target against tests/golden/HASHES"};
    app.add_option("--targets", targets_arg, "all, best, or comma-separated Highway target names");
    app.add_option("--scene", only, "only scenes whose name contains this");
    app.add_option("--golden", golden, "folder holding HASHES");
    app.add_option("--data", g_data, "tests/data");
    app.add_flag("--list-targets", list_targets, "print the targets this binary and CPU run, then exit");
    app.add_flag("--print", print, "print each scene's hash line as rendered (no check)");
    CLI11_PARSE(app, argc, argv);

    const std::vector<int64_t> all_targets = target_list();
    if (list_targets) {
        for (int64_t t : all_targets) std::printf("%s\n", target_name(t));
        return 0;
    }
    std::vector<int64_t> targets;
    if (targets_arg == "all") {
        targets = all_targets;
    } else if (targets_arg == "best") {
        targets = {all_targets.front()};
    } else {
        for (const std::string& want : split(targets_arg, ',')) {
            int64_t found = 0;
            for (int64_t t : all_targets)
                if (same_name(target_name(t), want)) found = t;
            if (!found) {
                std::fprintf(
                    stderr,
                    "canopy_golden: target %s is not compiled in or not supported here; have:", want.c_str());
                for (int64_t t : all_targets) std::fprintf(stderr, " %s", target_name(t));
                std::fprintf(stderr, "\n");
                return 2;
            }
            targets.push_back(found);
        }
    }

    const std::vector<test::GoldenHash> want = test::read_hashes(golden + "/HASHES");
    const std::vector<Scene> all = scenes();
    int failures = 0;
    if (!print) {
        if (want.empty()) {
            std::fprintf(stderr, "canopy_golden: no hashes in %s/HASHES\n", golden.c_str());
            return 1;
        }
        for (const auto& h : want) { // a golden no leg would check
            bool rendered = false;
            for (const auto& s : all) rendered |= s.name == h.name;
            if (!rendered) {
                std::printf("MISSING %s: in HASHES but canopy_golden does not render it\n", h.name.c_str());
                ++failures;
            }
        }
    }
    for (int64_t target : targets) {
        force_target(target);
        int checked = 0, equal = 0;
        for (const Scene& s : all) {
            if (!only.empty() && s.name.find(only) == std::string::npos) continue;
            Image img;
            g_error.clear();
            if (!s.render(img)) {
                std::printf("FAIL %s %s: %s\n", target_name(target), s.name.c_str(), g_error.c_str());
                ++failures;
                continue;
            }
            const std::string hash = test::sha256(img.pixels);
            const std::string size = std::to_string(img.width) + "x" + std::to_string(img.height);
            if (print) {
                std::printf("%s %s %s %s\n", target_name(target), s.name.c_str(), size.c_str(), hash.c_str());
                continue;
            }
            ++checked;
            const test::GoldenHash* h = test::find_hash(want, s.name);
            if (!h) {
                std::printf("FAIL %s %s: no line in HASHES (got %s %s)\n", target_name(target),
                            s.name.c_str(), size.c_str(), hash.c_str());
                ++failures;
            } else if (h->sha256 != hash || h->size != size) {
                const std::string png =
                    std::string("/tmp/canopy-golden-") + target_name(target) + "-" + s.name + ".png";
                (void)io::write_png(png, img);
                std::printf("DIFF %s %s: want %s %s, got %s %s (wrote %s)\n", target_name(target),
                            s.name.c_str(), h->size.c_str(), h->sha256.c_str(), size.c_str(), hash.c_str(),
                            png.c_str());
                ++failures;
            } else {
                ++equal;
            }
        }
        if (!print)
            std::printf("target %-8s %d of %d scenes equal to HASHES\n", target_name(target), equal, checked);
        std::fflush(stdout);
    }
    force_target(0);
    return failures == 0 ? 0 : 1;
}
