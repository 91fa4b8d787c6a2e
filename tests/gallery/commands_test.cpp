// Every still of the gallery shows the command that makes it, and that
// command makes it: each `canopy render` line under a figure is run with the
// built program, and its image (or the --passes file the line names after
// "# passes/...") has the figure's pixels; a figure of panels is its
// panels' images side by side. Lines that say in words how the gallery made
// a figure (no single command does) are counted, and must stay few.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>
#include <vector>

#include "gallery/blob_figures.hpp"
#include "gallery/figure.hpp"
#include "gallery/region_figures.hpp"
#include "io/image_io.hpp"
#include "io/manifest.hpp"
#include "raster/thread_pool.hpp"
#include "support/cli_run.hpp"

using namespace canopy;

namespace {

struct Kept {
    std::string name, command;
    uint64_t hash = 0;
    std::vector<gallery::Figure::Input> inputs; // written beside, as `canopy gallery` does
};

std::vector<std::string> lines_of(const std::string& s) {
    std::vector<std::string> out;
    size_t at = 0;
    while (at <= s.size()) {
        size_t end = s.find('\n', at);
        if (end == std::string::npos) end = s.size();
        if (end > at) out.push_back(s.substr(at, end - at));
        at = end + 1;
    }
    return out;
}

// Runs one command line in `dir` and returns the image it stands for: the
// file after -o, or the passes/ file named after "# ". Empty when the line
// is not a command that names its image.
Result<raster::ImageRGBA8> image_of(std::string line, const std::string& dir) {
    if (line.size() > 4 && line[0] == '(' && line[2] == ')') line = line.substr(4); // "(a) "
    if (line.rfind("canopy render ", 0) != 0) return make_error(ErrorKind::Unsupported, "not a command");
    std::string file;
    const size_t hash = line.find("  # ");
    std::string cmd = line.substr(0, hash);
    if (hash != std::string::npos) {
        const std::string how = line.substr(hash + 4);
        if (how.rfind("passes/", 0) != 0 || how.find(' ') != std::string::npos)
            return make_error(ErrorKind::Unsupported, "made by the gallery: " + how);
        file = how;
    } else {
        const size_t o = cmd.rfind(" -o ");
        REQUIRE(o != std::string::npos);
        file = cmd.substr(o + 4);
    }
    cmd = "cd " + dir + " && " + std::string(CANOPY_BINARY) + cmd.substr(6) + " -q >out.txt 2>err.txt";
    INFO(cmd);
    REQUIRE(std::system(cmd.c_str()) == 0);
    return io::read_image(dir + "/" + file);
}

} // namespace

TEST_CASE("every gallery still's command makes its pixels", "[gallery][commands]") {
    raster::ThreadPool pool(2);
    std::vector<Kept> kept;
    const gallery::FigureSink sink = [&](gallery::Figure&& f) -> Status {
        REQUIRE(f.images.size() == 1);
        kept.push_back({f.name, f.command, io::pixel_hash(f.images.front()), std::move(f.inputs)});
        return {};
    };
    REQUIRE(gallery::blob_figures(pool, sink));
    REQUIRE(gallery::region_figures(pool, sink));
    test::TmpDir dir("gallery-commands");
    size_t checked = 0, described = 0;
    for (const Kept& k : kept) {
        INFO(k.name << ": " << k.command);
        REQUIRE_FALSE(k.command.empty());
        for (const gallery::Figure::Input& in : k.inputs)
            REQUIRE(io::write_png(dir.path + "/" + in.name, in.image));
        std::vector<raster::ImageRGBA8> panels;
        bool all = true;
        for (const std::string& line : lines_of(k.command)) {
            auto img = image_of(line, dir.path);
            if (!img) {
                all = false;
                continue;
            }
            panels.push_back(std::move(*img));
        }
        if (!all) {
            ++described;
            continue;
        }
        const raster::ImageRGBA8 whole = panels.size() == 1 ? panels.front() : gallery::side_by_side(panels);
        CHECK(io::pixel_hash(whole) == k.hash);
        ++checked;
    }
    // 40 stills proven by their commands (with the antialiasing panels); 7
    // made by the gallery alone, each saying how: Fig. 3 (its textures
    // panel), Fig. 1's centre tree (a grammar edited here) and its paints,
    // and Fig. 5's four sphere views.
    CHECK(checked == 40);
    CHECK(described == 7);
}
