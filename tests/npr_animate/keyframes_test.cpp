// Paper A §5: control points on a cubic B-spline over keyframes (against
// values worked by hand), fades of blobs that appear, and the Fig. 6 depth
// cross-fade of two blobs that swap order between keyframes.
#include <catch2/catch.hpp>

#include "npr/animate/keyframes.hpp"
#include "npr/blobs/composite.hpp"

using namespace canopy::npr;

namespace {

blobs::BlobShape shape(uint32_t id, glm::vec2 p, float depth) {
    blobs::BlobShape s;
    s.id = id;
    s.visible = true;
    s.points = {p, p + glm::vec2(4, 0), p + glm::vec2(0, 4)};
    s.centre = p + glm::vec2(1, 1);
    s.peaks = {s.centre, s.centre, s.centre};
    s.depth = depth;
    return s;
}

} // namespace

TEST_CASE("key spans: four keyframes around the frame", "[animate]") {
    const animate::KeySpan a = animate::key_span(0, 8);
    CHECK(a.keys == std::array<int, 4>{0, 0, 1, 2});
    CHECK(a.u == 0.0f);
    const animate::KeySpan b = animate::key_span(21, 8);
    CHECK(b.keys == std::array<int, 4>{1, 2, 3, 4});
    CHECK(b.u == 0.625f);
    CHECK(animate::key_span(5, 1).keys == std::array<int, 4>{4, 5, 6, 7});
}

TEST_CASE("control points follow the uniform cubic B-spline over keyframes", "[animate]") {
    const blobs::BlobShape k0 = shape(7, {0, 0}, 0.2f), k1 = shape(7, {6, 0}, 0.4f),
                           k2 = shape(7, {12, 6}, 0.4f), k3 = shape(7, {18, 0}, 1.0f);
    // u = 0: (K0 + 4 K1 + K2) / 6 = (6, 1); depth (0.2 + 1.6 + 0.4) / 6.
    blobs::BlobShape s = animate::interpolate_shape({&k0, &k1, &k2, &k3}, 0.0f);
    REQUIRE(s.visible);
    CHECK(s.id == 7);
    CHECK(s.points[0].x == Approx(6.0f));
    CHECK(s.points[0].y == Approx(1.0f));
    CHECK(s.depth == Approx(2.2f / 6.0f));
    CHECK(s.alpha == 1.0f);
    // u = 1/2: weights 1/48, 23/48, 23/48, 1/48 -> x = (6*23 + 12*23 + 18) / 48 = 9, y = 6*23/48.
    s = animate::interpolate_shape({&k0, &k1, &k2, &k3}, 0.5f);
    CHECK(s.points[0].x == Approx(9.0f));
    CHECK(s.points[0].y == Approx(2.875f));
    CHECK(s.points[1].x == Approx(13.0f));
    CHECK(s.centre.x == Approx(10.0f));
    // A keyframe where the group is off screen: the others renormalised,
    // their weight as opacity (it fades out instead of popping).
    blobs::BlobShape gone;
    gone.id = 7;
    s = animate::interpolate_shape({&k0, &k1, &k2, &gone}, 0.5f);
    CHECK(s.alpha == Approx(47.0f / 48.0f));
    CHECK(s.points[0].x == Approx((6.0f * 23 + 12.0f * 23) / 47.0f));
    s = animate::interpolate_shape({&gone, &gone, &gone, &gone}, 0.5f);
    CHECK_FALSE(s.visible);
}

TEST_CASE("regional centres stay fixed relative to the blob's size", "[animate]") {
    blobs::BlobShape a = shape(1, {0, 0}, 0.5f);
    a.peaks = {a.centre + glm::vec2(1, 0), a.centre, a.centre};
    blobs::BlobShape b = a; // the same blob twice the size
    for (glm::vec2& p : b.points) p = a.centre + (p - a.centre) * 2.0f;
    b.peaks[0] = a.centre + glm::vec2(2, 0);
    const blobs::BlobShape s = animate::interpolate_shape({&a, &a, &b, &b}, 0.0f);
    // Interpolated size r: the peak lies at the same share of it.
    double r = 0;
    for (const glm::vec2& p : s.points) r += glm::length(p - s.centre);
    r /= 3.0;
    double ra = 0;
    for (const glm::vec2& p : a.points) ra += glm::length(p - a.centre);
    ra /= 3.0;
    CHECK(glm::length(s.peaks[0] - s.centre) == Approx(r / ra).epsilon(1e-4));
}

TEST_CASE("Fig. 6: two blobs that swap depth between keyframes cross-fade over n frames", "[animate]") {
    // Keyframe i: A (id 1) in front of B (id 2); keyframe i+1: B in front.
    const std::vector<blobs::BlobShape> before = {shape(1, {0, 0}, 0.3f), shape(2, {2, 0}, 0.5f)};
    const std::vector<blobs::BlobShape> after = {shape(1, {0, 0}, 0.6f), shape(2, {2, 0}, 0.4f)};
    constexpr int n = 8;
    // Two overlapping opaque billboards: A red, B blue.
    std::vector<blobs::Billboard> bb(2);
    for (int k = 0; k < 2; ++k) {
        bb[size_t(k)].id = uint32_t(k + 1);
        bb[size_t(k)].region = {k * 2, 0, 4, 1};
        bb[size_t(k)].image = canopy::raster::ImageRGBA8(4, 1);
        for (int x = 0; x < 4; ++x) {
            uint8_t* p = bb[size_t(k)].image.at(x, 0);
            p[0] = k == 0 ? 255 : 0;
            p[2] = k == 0 ? 0 : 255;
            p[3] = 255;
        }
    }
    canopy::raster::ThreadPool pool(1);
    int last_red = 256;
    for (int j = 0; j <= n; ++j) {
        const float u = float(j) / float(n);
        blobs::FramePlan plan = animate::plan_frame({&before, &before, &after, &after}, u);
        // The new order (B drawn last) and one fade of B over A with s = u.
        REQUIRE(plan.order == std::vector<uint32_t>{0, 1});
        REQUIRE(plan.fades.size() == 1);
        CHECK(plan.fades[0].front == 1);
        CHECK(plan.fades[0].under == 0);
        CHECK(plan.fades[0].s == u);
        for (auto& b : bb) b.fade_under.clear();
        bb[1].fade_under.push_back({0, plan.fades[0].s});
        canopy::raster::ImageRGBA8 frame(6, 1);
        blobs::composite(bb, std::vector<size_t>{0, 1}, nullptr, frame, pool);
        // Outside the overlap nothing changes; in it red gives way to blue steadily.
        CHECK(frame.at(0, 0)[0] == 255);
        CHECK(frame.at(5, 0)[2] == 255);
        const int red = frame.at(3, 0)[0], blue = frame.at(3, 0)[2];
        CHECK(red + blue == Approx(255).margin(1));
        CHECK(red < last_red);
        if (j == 0) CHECK(red == 255);
        if (j == n) CHECK(blue == 255);
        if (j > 0) CHECK(last_red - red == Approx(255.0 / n).margin(1.5));
        last_red = red;
    }
    // Without a swap there is no fade.
    blobs::FramePlan same = animate::plan_frame({&before, &before, &before, &before}, 0.5f);
    CHECK(same.fades.empty());
    CHECK(same.order == std::vector<uint32_t>{1, 0});
}
