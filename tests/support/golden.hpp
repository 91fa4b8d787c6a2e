// tests/support/golden: golden images compared by the SHA-256 of their
// pixels. tests/golden/HASHES holds every hash (tests/support/hashes.hpp);
// NAME.png is kept beside it for eyes. Run a test with CANOPY_UPDATE_GOLDEN=1
// to rewrite both (and say in the commit why the pixels moved), or `make
// update-goldens` for every golden at once, with a heat map of each that moved.
// Comparisons are of decoded pixels only, never of PNG bytes, so a different
// PNG encoder, zlib or libdeflate cannot break them. The golden
// runner (tests/golden_runner) checks the same HASHES on every SIMD target,
// arm64 and optimisation level (docs/determinism.md).
#pragma once

#include <cstdlib>
#include <string>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "io/image_io.hpp"
#include "raster/image.hpp"
#include "support/hashes.hpp"
#include "support/sha256.hpp"

namespace canopy::test {

inline std::string golden_path(const std::string& name, const char* ext) {
    return std::string(CANOPY_GOLDEN) + "/" + name + ext;
}

inline std::string hashes_file() {
    return std::string(CANOPY_GOLDEN) + "/HASHES";
}

inline std::string image_size(const raster::ImageRGBA8& img) {
    return std::to_string(img.width) + "x" + std::to_string(img.height);
}

// Returns "" when the image matches its line in HASHES, else a message.
inline std::string check_golden(const std::string& name, const raster::ImageRGBA8& img) {
    const std::string hash = sha256(img.pixels), size = image_size(img);
    const char* update = std::getenv("CANOPY_UPDATE_GOLDEN");
    if (update && std::string(update) == "1") {
        // ctest -j runs suites side by side: one writer at a time.
        const int lock = ::open((hashes_file() + ".lock").c_str(), O_CREAT | O_RDWR, 0644);
        if (lock >= 0) ::flock(lock, LOCK_EX);
        auto all = read_hashes(hashes_file());
        GoldenHash* h = nullptr;
        for (auto& e : all)
            if (e.name == name) h = &e;
        if (!h) {
            all.push_back({name, "-", "-", "", ""});
            h = &all.back();
        }
        h->size = size;
        h->sha256 = hash;
        write_hashes(hashes_file(), all);
        if (lock >= 0) ::close(lock);
        // NAME.png is rewritten only when its pixels moved: it is for eyes,
        // and re-encoding the same pixels (a new encoder or libdeflate) would
        // only churn the repository.
        auto old = io::read_image(golden_path(name, ".png"));
        if (!old || old->width != img.width || old->height != img.height || old->pixels != img.pixels)
            (void)io::write_png(golden_path(name, ".png"), img);
        return "";
    }
    const auto all = read_hashes(hashes_file());
    const GoldenHash* want = find_hash(all, name);
    if (!want)
        return name + ": no line in " + hashes_file() + " (run with CANOPY_UPDATE_GOLDEN=1 to add it, " +
               "and render it in tests/golden_runner)";
    if (want->sha256 == hash && want->size == size) return "";
    std::string got = std::string("/tmp/canopy-") + name + ".png";
    (void)io::write_png(got, img);
    return name + ": pixels differ from the golden image (want " + want->sha256 + " " + want->size +
           ", got " + hash + " " + size + "; wrote " + got + ")";
}

} // namespace canopy::test
