// examples/embed: a program that links Canopy and draws one frame, the way
// `canopy render --style blobs --size 320x240 --azimuth 30` (the default tree)
// draws it (make test-install checks that the two give the same pixels).
// Usage: embed OUT.png
#include <canopy/core/hash.hpp>
#include <canopy/io/files.hpp>
#include <canopy/io/manifest.hpp>
#include <canopy/io/png_encode.hpp>
#include <canopy/scene/render.hpp>
#include <cstdio>

int main(int argc, char** argv) {
    if (argc != 2) return std::fprintf(stderr, "usage: embed OUT.png\n"), 2;
    canopy::scene::Scene scene; // canopy render's defaults, field for field
    scene.style = canopy::scene::Style::Blobs;
    scene.width = 320;
    scene.height = 240;
    scene.camera.azimuth = 30.0;
    canopy::scene::RenderOptions options;
    options.warn = [](std::string_view w) {
        std::fprintf(stderr, "warning: %.*s\n", int(w.size()), w.data());
    };
    auto image = canopy::scene::render(scene, options);
    if (!image) return std::fprintf(stderr, "embed: %s\n", image.error().to_string().c_str()), 1;
    auto png = canopy::io::encode_png(*image); // in memory: a host may send it anywhere
    if (!png) return std::fprintf(stderr, "embed: %s\n", png.error().to_string().c_str()), 1;
    if (auto st = canopy::io::write_file_atomic(argv[1], *png); !st)
        return std::fprintf(stderr, "embed: %s\n", st.error().to_string().c_str()), 1;
    // The pixel hash `canopy hash OUT.png` prints.
    std::printf("%s  %s\n", canopy::hex64(canopy::io::pixel_hash(*image)).c_str(), argv[1]);
}
