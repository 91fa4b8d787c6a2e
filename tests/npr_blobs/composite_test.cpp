// Painter's order with crossing depths, against z-buffered structure.
#include <catch2/catch.hpp>

#include "npr/blobs/composite.hpp"
#include "raster/samples.hpp"

using namespace canopy;
using namespace canopy::npr::blobs;

namespace {
Billboard square(uint32_t id, int x, int y, int size, float depth, uint8_t r, uint8_t g, uint8_t b) {
    Billboard bb;
    bb.id = id;
    bb.region = {x, y, size, size};
    bb.depth = depth;
    bb.image = raster::ImageRGBA8(size, size);
    for (size_t i = 0; i < bb.image.pixels.size(); i += 4) {
        bb.image.pixels[i] = r;
        bb.image.pixels[i + 1] = g;
        bb.image.pixels[i + 2] = b;
        bb.image.pixels[i + 3] = 255;
    }
    return bb;
}
} // namespace

TEST_CASE("painter's order: far to near, ties by id", "[blobs][composite]") {
    std::vector<Billboard> b = {square(1, 0, 0, 1, 0.5f, 0, 0, 0), square(2, 0, 0, 1, 0.3f, 0, 0, 0),
                                square(3, 0, 0, 1, 0.7f, 0, 0, 0), square(4, 0, 0, 1, 0.5f, 0, 0, 0)};
    CHECK(painter_order(b) == std::vector<size_t>{2, 0, 3, 1});
}

TEST_CASE("composite: blobs cross in depth, a branch lies between them", "[blobs][composite]") {
    // Red (near, 0.3) at x 0..5, blue (far, 0.6) at x 3..8, listed near first;
    // a branch at depth 0.45 covers column 4 and column 7.
    std::vector<Billboard> b = {square(1, 0, 0, 6, 0.3f, 255, 0, 0), square(2, 3, 0, 6, 0.6f, 0, 0, 255)};
    raster::GBuffer sg;
    sg.resize(10, 6);
    raster::ImageRGBA8 frame(10, 6);
    for (int y = 0; y < 6; ++y)
        for (int x : {4, 7}) {
            sg.depth[sg.index(x, y)] = 0.45f;
            frame.at(x, y)[1] = 255; // the branch is green
            frame.at(x, y)[3] = 255;
        }
    for (int threads : {1, 2}) {
        raster::ImageRGBA8 f = frame;
        raster::ThreadPool pool(threads);
        composite(b, painter_order(b), &sg, f, pool);
        auto px = [&](int x) { return std::vector<int>{f.at(x, 2)[0], f.at(x, 2)[1], f.at(x, 2)[2]}; };
        CHECK(px(1) == std::vector<int>{255, 0, 0}); // red alone
        CHECK(px(3) == std::vector<int>{255, 0, 0}); // red over blue
        CHECK(px(4) == std::vector<int>{255, 0, 0}); // red in front of the branch
        CHECK(px(6) == std::vector<int>{0, 0, 255}); // blue alone
        CHECK(px(7) == std::vector<int>{0, 255, 0}); // the branch in front of blue
        CHECK(px(9) == std::vector<int>{0, 0, 0});   // nothing
    }
}

TEST_CASE("composite: billboards with row spans give the bytes of whole rows", "[blobs][composite]") {
    // Ragged, partly transparent billboards overlapping each other and a branch.
    std::vector<Billboard> b;
    for (uint32_t k = 0; k < 4; ++k) {
        Billboard bb = square(k + 1, int(k) * 5 - 3, int(k) * 3 - 2, 17, 0.2f + 0.15f * float(k),
                              uint8_t(60 * k), uint8_t(200 - 40 * k), 90);
        for (int y = 0; y < 17; ++y)
            for (int x = 0; x < 17; ++x) {
                uint8_t* p = bb.image.at(x, y);
                const int d = (x - 8) * (x - 8) + (y - 8) * (y - 8);
                p[3] = d > 64 ? 0 : d > 49 ? uint8_t(40 * (k + 1)) : 255;
                if (y == 5 && x > 10) p[3] = 0; // a gap inside a row
            }
        b.push_back(bb);
    }
    raster::GBuffer sg;
    sg.resize(30, 20);
    raster::ImageRGBA8 frame(30, 20);
    for (int y = 0; y < 20; ++y) {
        sg.depth[sg.index(12, y)] = 0.4f;
        frame.at(12, y)[1] = 255;
        frame.at(12, y)[3] = 255;
    }
    raster::ThreadPool pool(2);
    raster::ImageRGBA8 whole = frame, spanned = frame;
    composite(b, painter_order(b), &sg, whole, pool);
    for (Billboard& bb : b) {
        set_spans(bb);
        REQUIRE(bb.span_begin.size() == 17);
        CHECK(bb.span_begin[8] == 0);
        CHECK(bb.span_end[8] == 17);
        CHECK(bb.span_begin[0] == 8); // only the disc's top pixel
        CHECK(bb.span_end[0] == 9);
    }
    composite(b, painter_order(b), &sg, spanned, pool);
    CHECK(spanned.pixels == whole.pixels);
}

TEST_CASE("clip_to_outline: its row spans hold every pixel with alpha", "[blobs][composite]") {
    const int W = 40, H = 30;
    raster::ImageRGBA8 combined(W, H);
    std::vector<uint8_t> inside(size_t(W * H), 0);
    std::vector<float> ink(size_t(W * H), 0.0f);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const size_t i = size_t(y * W + x);
            const int d = (x - 20) * (x - 20) + (y - 15) * (y - 15);
            inside[i] = d < 100;
            ink[i] = d < 100 ? (d > 80 ? 1.0f : 0.0f) : d < 130 ? 0.5f : d < 140 ? 0.001f : 0.0f;
            combined.pixels[i * 4] = uint8_t(x * 6);
        }
    Billboard b;
    std::vector<int32_t> x0, x1;
    clip_to_outline(combined, inside, ink, glm::vec3(0.1f), b.image, &x0, &x1);
    raster::ImageRGBA8 plain;
    clip_to_outline(combined, inside, ink, glm::vec3(0.1f), plain);
    CHECK(plain.pixels == b.image.pixels);
    set_spans(b);
    REQUIRE(x0.size() == size_t(H));
    for (int y = 0; y < H; ++y) {
        INFO("row " << y);
        if (b.span_end[size_t(y)] > b.span_begin[size_t(y)]) {
            CHECK(x0[size_t(y)] <= b.span_begin[size_t(y)]);
            CHECK(x1[size_t(y)] >= b.span_end[size_t(y)]);
        }
    }
    CHECK(b.span_begin[15] == 9); // ink 0.5 reaches d < 130: x = 20 - 11
}

TEST_CASE("composite with a structure layer: hidden blobs under it, then it, then blobs in front",
          "[blobs][composite][msaa]") {
    // The same scene, the branch now a layer over a white frame: column 4
    // fully covered, column 7 half covered (a multisampled edge).
    std::vector<Billboard> b = {square(1, 0, 0, 6, 0.3f, 255, 0, 0), square(2, 3, 0, 6, 0.6f, 0, 0, 255)};
    raster::GBuffer sg;
    sg.resize(10, 6);
    StructureLayer layer;
    layer.rect = {0, 0, 10, 6};
    layer.image = raster::ImageRGBA8(10, 6);
    for (int y = 0; y < 6; ++y) {
        for (int x : {4, 7}) {
            sg.depth[sg.index(x, y)] = 0.45f;
            uint8_t* p = layer.image.at(x, y);
            p[1] = 255;
            p[3] = x == 4 ? 255 : 128;
        }
    }
    raster::ImageRGBA8 frame(10, 6);
    for (size_t i = 0; i < frame.pixels.size(); ++i) frame.pixels[i] = 255;
    for (int threads : {1, 2}) {
        raster::ImageRGBA8 f = frame;
        raster::ThreadPool pool(threads);
        composite(b, painter_order(b), &sg, f, pool, &layer);
        auto px = [&](int x) { return std::vector<int>{f.at(x, 2)[0], f.at(x, 2)[1], f.at(x, 2)[2]}; };
        CHECK(px(4) == std::vector<int>{255, 0, 0}); // red in front of the branch
        CHECK(px(6) == std::vector<int>{0, 0, 255}); // blue alone
        // Blue lies under the half-covered branch edge: half blue, half green.
        CHECK(px(7) == std::vector<int>{0, 128, 127});
        CHECK(px(9) == std::vector<int>{255, 255, 255}); // the frame's background
    }
    // Without coverage (every layer pixel opaque) it is the frame that holds
    // the structure already.
    for (int y = 0; y < 6; ++y) layer.image.at(7, y)[3] = 255;
    raster::ImageRGBA8 with = frame, without = frame;
    raster::ThreadPool pool(1);
    composite(b, painter_order(b), &sg, with, pool, &layer);
    for (int y = 0; y < 6; ++y)
        for (int x = 0; x < 10; ++x)
            if (layer.image.at(x, y)[3] != 0) raster::over_straight(layer.image.at(x, y), without.at(x, y));
    composite(b, painter_order(b), &sg, without, pool);
    CHECK(with.pixels == without.pixels);
}

TEST_CASE("clip_to_outline with sample coverage: partly covered pixels take their share", "[blobs][msaa]") {
    raster::ImageRGBA8 combined(4, 1);
    for (int x = 0; x < 4; ++x) {
        uint8_t* p = combined.at(x, 0);
        p[0] = 200, p[1] = 100, p[2] = 50, p[3] = 255;
    }
    const std::vector<uint8_t> inside = {1, 1, 0, 0};
    const std::vector<uint8_t> cover = {4, 2, 1, 0};
    const std::vector<float> ink = {0.0f, 0.0f, 0.0f, 0.5f};
    raster::ImageRGBA8 out, centres;
    clip_to_outline(combined, inside, ink, glm::vec3(0.0f), out, nullptr, nullptr, nullptr, &cover, 4);
    clip_to_outline(combined, inside, ink, glm::vec3(0.0f), centres);
    CHECK(std::vector<int>(out.pixels.begin(), out.pixels.begin() + 4) ==
          std::vector<int>(centres.pixels.begin(), centres.pixels.begin() + 4)); // all four samples
    CHECK(std::vector<int>(out.pixels.begin() + 4, out.pixels.begin() + 8) ==
          std::vector<int>{200, 100, 50, 128});
    CHECK(std::vector<int>(out.pixels.begin() + 8, out.pixels.begin() + 12) ==
          std::vector<int>{200, 100, 50, 64});
    CHECK(std::vector<int>(out.pixels.begin() + 12, out.pixels.end()) ==
          std::vector<int>(centres.pixels.begin() + 12, centres.pixels.end())); // ink alone
}
