// B-spline, peaks, height field, combine formula, outline widths.
#include <catch2/catch.hpp>

#include "npr/blobs/blend_mask.hpp"
#include "npr/blobs/bspline.hpp"
#include "npr/blobs/height_field.hpp"
#include "npr/blobs/outline.hpp"
#include "npr/common/polygon.hpp"

#include <limits>
#include <vector>

#include "core/rng.hpp"
#include "raster/samples.hpp"

using namespace canopy::npr::blobs;

TEST_CASE("closed cubic B-spline against hand-computed points", "[blobs][bspline]") {
    const std::vector<glm::vec2> sq = {{0, 0}, {6, 0}, {6, 6}, {0, 6}};
    for (bool scalar : {true, false}) {
        const auto p = bspline_closed(sq, 2, scalar);
        REQUIRE(p.size() == 8);
        // t = 0 of span 0: (P3 + 4 P0 + P1) / 6 = (1, 1).
        CHECK(p[0].x == Approx(1.0f));
        CHECK(p[0].y == Approx(1.0f));
        // t = 1/2 of span 0: (P3 + 23 P0 + 23 P1 + P2) / 48 = (3, 0.25).
        CHECK(p[1].x == Approx(3.0f));
        CHECK(p[1].y == Approx(0.25f));
        // t = 0 of span 1: (P0 + 4 P1 + P2) / 6 = (5, 1).
        CHECK(p[2].x == Approx(5.0f));
        CHECK(p[2].y == Approx(1.0f));
        // Four-fold symmetry: span 2 mirrors span 0.
        CHECK(p[5].x == Approx(3.0f));
        CHECK(p[5].y == Approx(5.75f));
    }
    float w[4];
    for (float t : {0.0f, 0.25f, 0.5f, 0.9f}) {
        bspline_weights(t, w);
        CHECK(w[0] + w[1] + w[2] + w[3] == Approx(1.0f));
    }
    bspline_weights(0.5f, w);
    CHECK(w[0] == Approx(1.0f / 48));
    CHECK(w[1] == Approx(23.0f / 48));
}

TEST_CASE("peak centres: thirds of the control points, halfway to the centre", "[blobs][peaks]") {
    const std::vector<glm::vec2> cp = {{10, 0}, {10, 10}, {0, 10}, {-10, 10}, {-10, 0}, {0, -20}};
    const auto pk = peak_centres(cp, {0, 0});
    // thirds: {0,1}, {2,3}, {4,5}; means (10,5), (-5,10), (-5,-10); halved.
    CHECK(pk[0] == glm::vec2(5.0f, 2.5f));
    CHECK(pk[1] == glm::vec2(-2.5f, 5.0f));
    CHECK(pk[2] == glm::vec2(-2.5f, -5.0f));
    // 20 points: thirds of 7, 7 and 6 (point k in third floor(3k/20)).
    std::vector<glm::vec2> twenty(20, glm::vec2(0));
    for (int k = 7; k < 14; ++k) twenty[size_t(k)] = {14, 0};
    const auto p20 = peak_centres(twenty, {0, 0});
    CHECK(p20[0] == glm::vec2(0, 0));
    CHECK(p20[1] == glm::vec2(7, 0));
    CHECK(p20[2] == glm::vec2(0, 0));
}

TEST_CASE("height field: the peaks are the top, normalised to 1", "[blobs][peaks]") {
    const std::array<glm::vec2, 3> pk = {glm::vec2(5, 5), glm::vec2(5, 5), glm::vec2(5, 5)};
    const HeightField hf = height_field({0, 0}, {10, 10}, pk, 2.0f, 10);
    REQUIRE(hf.h.size() == 121);
    CHECK(hf.h[5 * 11 + 5] == 1.0f);
    CHECK(hf.h[0] < 0.01f);
    CHECK(hf.h[5 * 11 + 4] == Approx(std::exp(-1.0 / 8.0)).epsilon(1e-5));
    CHECK(hf.h[5 * 11 + 4] == hf.h[5 * 11 + 6]);
}

TEST_CASE("combine: abstract * a + detail * (1 - a) on known pixels", "[blobs][combine]") {
    const uint8_t A[8] = {200, 200, 200, 255, 0, 100, 255, 255};
    const uint8_t M[8] = {255, 0, 51, 255, 128, 128, 128, 255};
    const uint8_t D[8] = {10, 10, 10, 255, 255, 0, 0, 255};
    uint8_t out[8], out2[8];
    combine_scalar(A, M, D, 1.0f, out, 8);
    CHECK(out[0] == 200); // mask white: the wash
    CHECK(out[1] == 10);  // mask black: the detail
    CHECK(out[2] == 48);  // 200*0.2 + 10*0.8 = 48
    CHECK(out[3] == 255);
    CHECK(out[4] == 127); // 255 * (1 - 128/255) = 127
    CHECK(out[5] == 50);  // 100 * 128/255 = 50.2
    combine_simd(A, M, D, 1.0f, out2, 8);
    CHECK(std::equal(out, out + 8, out2));
    combine_scalar(A, M, D, 0.0f, out, 8); // no detail: the wash everywhere
    CHECK(std::equal(out, out + 8, A));
}

TEST_CASE("outline: wider on the side facing the direction", "[blobs][outline]") {
    // A 40x40 square polygon, counter-clockwise on screen, in a 60x60 image.
    const std::vector<glm::vec2> sq = {{10, 10}, {10, 50}, {50, 50}, {50, 10}};
    CHECK(canopy::npr::signed_area2(sq) > 0.0);
    std::vector<uint8_t> inside;
    canopy::npr::fill_polygon(sq, 60, 60, inside);
    CHECK(std::count(inside.begin(), inside.end(), 1) == 1600);
    OutlineStyle st;
    st.thin = 1.0f;
    st.wide = 4.0f;
    st.direction = {-1.0f, 0.0f}; // left
    const auto w = outline_widths(sq, st);
    // Edge 0 (10,10)->(10,50) is the left side: wide; the point widths average their two edges.
    CHECK(w[0] == Approx(2.5f));
    CHECK(w[1] == Approx(2.5f));
    CHECK(w[2] == Approx(1.0f));
    for (bool scalar : {true, false}) {
        std::vector<float> ink;
        outline_ink(sq, inside, 60, 60, st, ink, scalar);
        // Row 30: full ink for pixels whose centre is within w - 0.5 of an edge.
        int left = 0, right = 0;
        for (int x = 10; x < 30; ++x) left += ink[size_t(30 * 60 + x)] >= 1.0f;
        for (int x = 30; x < 50; ++x) right += ink[size_t(30 * 60 + x)] >= 1.0f;
        CHECK(left == 2);  // width 2.5 at the left edge's middle: centres at 0.5 and 1.5
        CHECK(right == 1); // width 1: the centre at 0.5
        // Outside: the soft fringe is 0.5 at a centre half a pixel away... zero beyond.
        CHECK(ink[size_t(30 * 60 + 9)] == 0.0f);
        CHECK(ink[size_t(30 * 60 + 50)] == 0.0f);
    }
}

TEST_CASE("fill_polygon_samples: each pixel counts the moved fills that hold it", "[blobs][polygon]") {
    // The definition: cover = the sum over the offsets of fill_polygon of the
    // polygon moved by minus the offset. Star polygons (self-intersecting,
    // so even-odd runs), some over the rectangle's edges, and a NaN vertex.
    canopy::Rng rng(9);
    canopy::npr::PolygonScratch scratch;
    std::vector<glm::vec2> moved;
    for (int trial = 0; trial < 40; ++trial) {
        const int w = 20 + int(rng.uniform(0.0, 60.0)), h = 20 + int(rng.uniform(0.0, 60.0));
        std::vector<glm::vec2> poly;
        const int n = 3 + int(rng.uniform(0.0, 30.0));
        for (int i = 0; i < n; ++i)
            poly.push_back({float(rng.uniform(-10.0, w + 10.0)), float(rng.uniform(-10.0, h + 10.0))});
        if (trial == 7) poly[1].x = std::numeric_limits<float>::quiet_NaN();
        for (int samples : {4, 8, 16}) {
            const auto offsets = canopy::raster::sample_pattern(samples);
            std::vector<uint8_t> want(size_t(w) * size_t(h), 0), mask, got;
            for (const canopy::raster::SampleOffset& o : offsets) {
                std::vector<glm::vec2> m = poly;
                for (glm::vec2& p : m) p -= glm::vec2(float(o.x) / 16.0f, float(o.y) / 16.0f);
                canopy::npr::fill_polygon(m, w, h, mask);
                for (size_t i = 0; i < want.size(); ++i) want[i] = uint8_t(want[i] + mask[i]);
            }
            canopy::npr::fill_polygon_samples(poly, w, h, offsets, got, moved, scratch);
            INFO("trial " << trial << ", " << samples << " samples");
            CHECK(got == want);
        }
    }
}
