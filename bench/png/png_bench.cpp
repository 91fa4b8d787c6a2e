// canopy_png_bench: PNG encoding of real renders, Canopy's libdeflate writer
// (io/png_encode) side by side with stb_image_write (the encoder before it),
// on one thread. For each frame: the median and fastest wall time over
// rounds (each round runs every encoder once), the median thread CPU time
// (what a loaded machine inflates least), the file size, and a check that stb_image decodes every file to
// the frame's pixels.
//
//   canopy_png_bench [--size N] [--rounds R] [--styles photo,blobs,regions]
//                    [--all-options] [FILE.png ...]
//
// Frames: `canopy render --style S --size NxN --threads 1` of the default
// tree, in-process, for each style; or the PNG files given. --all-options
// also times every filter at libdeflate levels 1 to 6 (how the default of
// io::PngEncodeOptions was chosen, docs/benchmarks.md; opaque frames as RGB,
// as the default writes them).
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include "bench/timing.hpp"
#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "io/image_io.hpp"
#include "io/png_encode.hpp"

namespace canopy::cli {
// main.cpp's, which this program does not link.
int report(const Error& e) {
    std::fprintf(stderr, "canopy: %s\n", e.to_string().c_str());
    return exit_code_for(e);
}
} // namespace canopy::cli

namespace {

using namespace canopy;
using bench::Clock;

double thread_cpu_ms() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

struct Frame {
    std::string name;
    raster::ImageRGBA8 image;
};

bool render_frame(const std::string& style, int size, Frame& out) {
    const std::string png = "/tmp/canopy-png-bench-" + std::to_string(::getpid()) + ".png";
    std::vector<std::string> words{
        "canopy",    "render", "--style", style, "--size", std::to_string(size) + "x" + std::to_string(size),
        "--threads", "1",      "-o",      png};
    std::vector<const char*> argv;
    for (const auto& w : words) argv.push_back(w.c_str());
    CLI::App app{"canopy", "canopy"};
    app.require_subcommand(1);
    cli::Runner run = cli::add_render(app);
    try {
        app.parse(int(argv.size()), argv.data());
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "canopy_png_bench: %s\n", e.what());
        return false;
    }
    if (run() != 0) return false;
    auto img = io::read_image(png);
    std::remove(png.c_str());
    if (!img) return cli::report(img.error()), false;
    out = {style + " " + std::to_string(size) + "x" + std::to_string(size), std::move(*img)};
    return true;
}

void append_bytes(void* ctx, void* data, int size) {
    static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), size_t(size));
}

struct Encoder {
    std::string name;
    std::function<std::string(const raster::ImageRGBA8&)> encode;
};

bool decodes_to(const std::string& png, const raster::ImageRGBA8& im) {
    int w = 0, h = 0, comp = 0;
    stbi_uc* d = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(png.data()), int(png.size()), &w, &h,
                                       &comp, 4);
    if (!d) return false;
    const bool same = w == im.width && h == im.height &&
                      std::equal(im.pixels.begin(), im.pixels.end(), reinterpret_cast<const uint8_t*>(d));
    stbi_image_free(d);
    return same;
}

const char* filter_name(io::PngFilter f) {
    static const char* names[] = {"none", "sub", "up", "average", "paeth"};
    return names[int(f)];
}

} // namespace

int main(int argc, char** argv) {
    int size = 1024, rounds = 15;
    std::string styles = "photo,blobs,regions";
    bool all_options = false;
    std::vector<std::string> files;
    CLI::App app{"canopy_png_bench: PNG encoding, libdeflate writer vs stb_image_write, one thread"};
    app.add_option("--size", size, "frame side in pixels")->check(CLI::Range(16, 4096));
    app.add_option("--rounds", rounds, "encodings of each frame per encoder")->check(CLI::Range(1, 1000));
    app.add_option("--styles", styles, "styles to render, comma-separated");
    app.add_flag("--all-options", all_options, "also every filter at levels 1-6");
    app.add_option("files", files, "PNG files to encode instead of renders");
    CLI11_PARSE(app, argc, argv);

    std::vector<Frame> frames;
    if (!files.empty()) {
        for (const auto& f : files) {
            auto img = io::read_image(f);
            if (!img) return cli::report(img.error());
            frames.push_back({f, std::move(*img)});
        }
    } else {
        std::stringstream ss(styles);
        for (std::string s; std::getline(ss, s, ',');) {
            Frame fr;
            if (!render_frame(s, size, fr)) return 1;
            frames.push_back(std::move(fr));
        }
    }

    std::vector<Encoder> encoders;
    encoders.push_back({"stb_image_write (level 8, per-row filter)", [](const raster::ImageRGBA8& im) {
                            std::string out;
                            stbi_write_png_to_func(append_bytes, &out, im.width, im.height, 4,
                                                   im.pixels.data(), im.width * 4);
                            return out;
                        }});
    const io::PngEncodeOptions def;
    encoders.push_back({std::string("canopy default (") + filter_name(def.filter) + ", libdeflate " +
                            std::to_string(def.level) + ")",
                        [](const raster::ImageRGBA8& im) { return *io::encode_png(im); }});
    encoders.push_back({"canopy default, opaque kept as RGBA", [](const raster::ImageRGBA8& im) {
                            io::PngEncodeOptions o;
                            o.opaque_as_rgb = false;
                            return *io::encode_png(im, o);
                        }});
    if (all_options)
        for (int f = 0; f <= 4; ++f)
            for (int level = 1; level <= 6; ++level) {
                const io::PngEncodeOptions o{io::PngFilter(f), level};
                encoders.push_back(
                    {std::string(filter_name(o.filter)) + ", libdeflate " + std::to_string(level),
                     [o](const raster::ImageRGBA8& im) { return *io::encode_png(im, o); }});
            }

    std::printf("PNG encoding on one thread, %d rounds; median and fastest wall ms, median thread CPU ms\n",
                rounds);
    int bad = 0;
    for (const Frame& fr : frames) {
        std::printf("\n%s (%zu bytes of RGBA)\n", fr.name.c_str(), fr.image.pixels.size());
        std::printf("  %-46s %9s %9s %9s %11s %8s\n", "encoder", "median", "fastest", "cpu", "bytes",
                    "decodes");
        // Round-robin: each round runs every encoder once, so a burst of load
        // on this shared machine lands on all of them alike.
        std::vector<std::vector<double>> wall(encoders.size()), cpu(encoders.size());
        std::vector<std::string> png(encoders.size());
        for (int r = 0; r < rounds; ++r)
            for (size_t i = 0; i < encoders.size(); ++i) {
                const double c0 = thread_cpu_ms();
                const auto t0 = Clock::now();
                png[i] = encoders[i].encode(fr.image);
                const auto t1 = Clock::now();
                cpu[i].push_back(thread_cpu_ms() - c0);
                wall[i].push_back(bench::ms_between(t0, t1));
            }
        for (size_t i = 0; i < encoders.size(); ++i) {
            const bool ok = decodes_to(png[i], fr.image);
            bad += !ok;
            std::printf("  %-46s %9.2f %9.2f %9.2f %11zu %8s\n", encoders[i].name.c_str(),
                        bench::median(wall[i]), bench::minimum(wall[i]), bench::median(cpu[i]), png[i].size(),
                        ok ? "yes" : "NO");
        }
        std::fflush(stdout);
    }
    return bad == 0 ? 0 : 1;
}
