// canopy hash: the pixel hash of images, the one `canopy animate` writes in
// its manifests (io::pixel_hash: FNV-1a 64 of the width, height and decoded
// RGBA8 pixels). It depends on the pixels only, never on how the PNG was
// compressed, so a CI job can keep a list of hashes instead of images.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "core/hash.hpp"
#include "io/image_io.hpp"
#include "io/manifest.hpp"

namespace canopy::cli {
namespace {

struct HashArgs {
    std::vector<std::string> files;
};

int run_hash(const HashArgs& a) {
    int code = kExitOk;
    for (const std::string& f : a.files) {
        auto img = io::read_image(f);
        if (!img) {
            const int c = report(img.error());
            if (code == kExitOk) code = c;
            continue;
        }
        std::printf("%s  %s\n", hex64(io::pixel_hash(*img)).c_str(), f.c_str());
    }
    return code;
}

} // namespace

Runner add_hash(CLI::App& app) {
    auto a = std::make_shared<HashArgs>();
    CLI::App* sub =
        app.add_subcommand("hash", "Print the pixel hash of images (independent of PNG encoding)");
    sub->footer(
        "One line per file: 16 hex digits, two spaces, the file name. The hash is FNV-1a 64 of the "
        "width,\nheight and decoded RGBA8 pixels, as in `canopy animate` manifests. A file that cannot "
        "be read\nis reported on stderr and the others are still hashed; the exit code is the first "
        "error's\n(3 corrupt, 4 over the size limit, 5 unreadable, 6 not a PNG or JPEG).");
    sub->add_option("FILE", a->files, "Images (PNG or JPEG)")->required();
    return [a] { return run_hash(*a); };
}

} // namespace canopy::cli
