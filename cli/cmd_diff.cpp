// canopy diff: are two images the same pixels? For CI (docs/ci.md): exit 0
// when equal, 1 when different (one line saying how, or --json), and a heat
// map of where they differ. The comparison is io/image_diff; this file only
// reads, prints and writes.
#include <cinttypes>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>

#include <toml++/toml.h>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/options.hpp"
#include "io/image_diff.hpp"
#include "io/image_io.hpp"

namespace canopy::cli {
namespace {

struct DiffArgs {
    std::string a, b, heatmap;
    int tolerance = 0;
    long long max_pixels = 0;
    bool json = false;
};

std::string size_text(const raster::ImageRGBA8& im) {
    return std::to_string(im.width) + "x" + std::to_string(im.height);
}

toml::table size_table(const raster::ImageRGBA8& im) {
    return toml::table{{"width", im.width}, {"height", im.height}};
}

void print_json(FILE* to, const DiffArgs& a, const raster::ImageRGBA8& ia, const raster::ImageRGBA8& ib,
                const io::ImageDiff& d) {
    toml::table root{{"a", a.a},
                     {"b", a.b},
                     {"equal", d.equal},
                     {"same_size", d.same_size},
                     {"size_a", size_table(ia)},
                     {"size_b", size_table(ib)},
                     {"tolerance", a.tolerance},
                     {"max_pixels", int64_t(a.max_pixels)}};
    if (d.same_size) {
        root.insert("pixels", int64_t(d.pixels));
        root.insert("differing_pixels", int64_t(d.differing));
        root.insert("changed_pixels", int64_t(d.changed));
        root.insert("max_difference", toml::table{{"r", d.max_diff[0]},
                                                  {"g", d.max_diff[1]},
                                                  {"b", d.max_diff[2]},
                                                  {"a", d.max_diff[3]}});
        root.insert("psnr", io::psnr_db(d)); // "Infinity" when nothing changed
        root.insert(
            "bounding_box",
            toml::table{{"x", d.box.x}, {"y", d.box.y}, {"width", d.box.width}, {"height", d.box.height}});
        if (!a.heatmap.empty()) root.insert("heatmap", a.heatmap);
    }
    std::ostringstream out;
    out << toml::json_formatter{root};
    std::fprintf(to, "%s\n", out.str().c_str());
}

void print_line(FILE* to, const DiffArgs& a, const raster::ImageRGBA8& ia, const raster::ImageRGBA8& ib,
                const io::ImageDiff& d) {
    if (!d.same_size) {
        std::fprintf(to, "different: %s is %s, %s is %s\n", a.a.c_str(), size_text(ia).c_str(), a.b.c_str(),
                     size_text(ib).c_str());
        return;
    }
    const std::string within =
        a.tolerance > 0 ? " by more than " + std::to_string(a.tolerance) : std::string();
    char counted[160];
    std::snprintf(counted, sizeof counted, "%lld of %lld pixels differ%s", d.differing, d.pixels,
                  within.c_str());
    if (d.equal) {
        if (d.changed == 0)
            std::fprintf(to, "equal: %s, identical pixels\n", size_text(ia).c_str());
        else
            std::fprintf(to, "equal: %s, %s (%lld allowed)\n", size_text(ia).c_str(), counted, a.max_pixels);
        return;
    }
    std::fprintf(to,
                 "different: %s, %s (max difference r %d g %d b %d a %d, PSNR %.2f dB, box %d,%d %dx%d)\n",
                 size_text(ia).c_str(), counted, d.max_diff[0], d.max_diff[1], d.max_diff[2], d.max_diff[3],
                 io::psnr_db(d), d.box.x, d.box.y, d.box.width, d.box.height);
}

int run_diff(const DiffArgs& a) {
    auto ia = io::read_image(a.a);
    if (!ia) return report(ia.error());
    auto ib = io::read_image(a.b);
    if (!ib) return report(ib.error());
    const io::DiffOptions opt{a.tolerance, a.max_pixels};
    const io::ImageDiff d = io::compare_images(*ia, *ib, opt);
    if (!a.heatmap.empty()) {
        if (!d.same_size) {
            std::fprintf(stderr, "canopy: %s: no heat map written: the images differ in size\n",
                         a.heatmap.c_str());
        } else if (Status s = io::write_png(a.heatmap, io::diff_heatmap(*ia, *ib, opt)); !s) {
            return report(s.error());
        }
    }
    // With the heat map on standard output (--heatmap -), the report goes to stderr.
    FILE* to = a.heatmap == "-" ? stderr : stdout;
    if (a.json)
        print_json(to, a, *ia, *ib, d);
    else
        print_line(to, a, *ia, *ib, d);
    return d.equal ? kExitOk : kExitDifferent;
}

} // namespace

Runner add_diff(CLI::App& app) {
    auto a = std::make_shared<DiffArgs>();
    CLI::App* sub =
        app.add_subcommand("diff", "Compare two images pixel by pixel (exit 0 equal, 1 different)");
    sub->footer(
        "Images are compared by their decoded RGBA pixels, never by file bytes: a PNG re-encoded "
        "differently\nis equal. Exit 0 equal, 1 different (different sizes included), 2 usage, 3 "
        "corrupt image,\n4 image over the size limit, 5 unreadable file or heat map not written, 6 not "
        "a PNG or JPEG.");
    sub->add_option("A", a->a, "The first image (PNG or JPEG), e.g. the reference")->required();
    sub->add_option("B", a->b, "The second image, e.g. the new render")->required();
    sub->add_option("--tolerance", a->tolerance,
                    "A channel (R, G, B or A) off by at most N counts as the same (0-255)")
        ->check(CLI::Range(0, 255))
        ->type_name("N")
        ->default_val(0);
    sub->add_option("--max-pixels", a->max_pixels, "Up to K pixels beyond the tolerance still count as equal")
        ->check(CLI::NonNegativeNumber)
        ->type_name("K")
        ->default_val(0);
    sub->add_option(
           "--heatmap", a->heatmap,
           "Write a PNG of the differences: unchanged pixels a faded grey of A, differing ones from "
           "blue (small) through magenta to red (large); - for standard output (the report then goes to "
           "stderr)")
        ->check(non_empty_path())
        ->type_name("FILE.png");
    sub->add_flag("--json", a->json,
                  "Print a JSON object instead of a line: pixels, differing_pixels, changed_pixels, "
                  "max_difference, psnr, bounding_box (docs/cli.md)");
    return [a] { return run_diff(*a); };
}

} // namespace canopy::cli
