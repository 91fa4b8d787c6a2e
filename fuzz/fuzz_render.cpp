// Fuzz target: the whole `canopy render` path on a mesh, as users run it.
//
// Input: OBJ text, optionally followed by a line "#MTL" and MTL text, and
// optionally by a line "#PNG" and the bytes of an image. They are written to
// a private temporary folder as t.obj, t.mtl and tex.png (a part that is
// absent is removed), so the OBJ's "mtllib t.mtl" and the MTL's
// "map_Kd tex.png" find them through the real file-system layer (io/
// mesh_source, texture search, confinement). Every input is rendered in each
// style (photo, blobs, regions) by the real command (cli/cmd_render) at
// 64x64 on one thread with the default work budget, so no input can take
// long. The
// command must return one of the documented exit codes, and any PNG it
// writes must be 64x64. Messages go to stderr (cli's report is replaced by a
// quiet one below, warnings still print).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <unistd.h>
#include <vector>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/options.hpp"

namespace canopy::cli {

// The command's "canopy: message" line, without the printing: the fuzzer
// checks the exit code.
int report(const Error& e) {
    return exit_code_for(e);
}

} // namespace canopy::cli

namespace {

std::string folder() {
    static const std::string dir = [] {
        char t[] = "/tmp/canopy-fuzz-render-XXXXXX";
        const char* d = mkdtemp(t);
        if (!d) std::abort();
        return std::string(d);
    }();
    return dir;
}

void put(const std::string& path, std::string_view bytes, bool present) {
    if (!present) {
        std::remove(path.c_str());
        return;
    }
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    if (!out) std::abort();
}

int render(const std::string& dir, const char* style) {
    using namespace canopy::cli;
    CLI::App app{"canopy", "canopy"};
    Runner run = add_render(app);
    require_finite_numbers(app); // as main() does
    const std::string obj = dir + "/t.obj", out = dir + "/out.png";
    std::vector<std::string> args = {"render", obj,         "--style", style, "--size",
                                     "64x64",  "--threads", "1",       "-o",  out};
    std::vector<const char*> argv = {"canopy"};
    for (const auto& a : args) argv.push_back(a.c_str());
    try {
        app.parse(int(argv.size()), argv.data());
    } catch (const CLI::ParseError&) {
        std::abort(); // the arguments are fixed: they must parse
    }
    std::remove(out.c_str());
    const int code = run();
    switch (code) {
    case kExitOk: {
        // A 64x64 PNG: the IHDR's width and height.
        std::ifstream in(out, std::ios::binary);
        std::string head(24, '\0');
        in.read(head.data(), 24);
        if (!in || head.compare(1, 3, "PNG") != 0 ||
            head.compare(16, 8, std::string("\0\0\0\x40\0\0\0\x40", 8)) != 0)
            std::abort();
        break;
    }
    case kExitInvalidInput:
    case kExitLimit:
    case kExitIo:
    case kExitUnsupported:
        break;
    default:
        std::abort(); // an internal error (70) or a code the command never gives
    }
    return code;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string_view all(reinterpret_cast<const char*>(data), size);
    std::string_view obj = all, mtl, png;
    bool has_mtl = false, has_png = false;
    const size_t p = all.find("\n#PNG\n");
    if (p != std::string_view::npos) {
        png = all.substr(p + 6);
        all = all.substr(0, p + 1);
        has_png = true;
    }
    obj = all;
    const size_t m = all.find("\n#MTL\n");
    if (m != std::string_view::npos) {
        obj = all.substr(0, m + 1);
        mtl = all.substr(m + 6);
        has_mtl = true;
    }
    const std::string dir = folder();
    put(dir + "/t.obj", obj, true);
    put(dir + "/t.mtl", mtl, has_mtl);
    put(dir + "/tex.png", png, has_png);
    for (const char* style : {"photo", "blobs", "regions"}) render(dir, style);
    return 0;
}
