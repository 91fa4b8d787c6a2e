// Every compiled SIMD target gives the scalar references' bytes: the
// shrink-wrap, the B-spline, the mask blend, the wash and mask lighting, the
// outline, and a whole frame.
#include <catch2/catch.hpp>

#include <algorithm>

#include <hwy/highway.h>
#include <hwy/targets.h>

#include "blob_scene.hpp"
#include "core/rng.hpp"
#include "npr/blobs/blend_mask.hpp"
#include "npr/blobs/bspline.hpp"
#include "npr/blobs/outline.hpp"
#include "npr/blobs/render_blobs.hpp"
#include "npr/blobs/shrink_wrap.hpp"
#include "npr/common/polygon.hpp"

using namespace canopy;
using namespace canopy::npr::blobs;

TEST_CASE("blob kernels: each SIMD target matches the scalar reference bit for bit", "[blobs][simd]") {
    CoverageMask m{64, 48, std::vector<uint8_t>(64 * 48)};
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x)
            m.covered[size_t(y * 64 + x)] = ((x * 7 + y * 3) % 11 == 0) || (x < 9 && y > 30);
    const glm::vec2 c = coverage_centroid(m);
    const float r = enclosing_radius(m, c);
    const ShrinkWrap sw_ref = shrink_wrap(m, c, r, 37, 0.2f, true);
    const auto spline_ref = bspline_closed(sw_ref.points, 7, true);
    const auto through_ref = bspline_closed(sw_ref.points, 7, true, OutlineCurve::ThroughPoints);
    std::vector<uint8_t> inside;
    npr::fill_polygon(spline_ref, 64, 48, inside);
    OutlineStyle st{1.0f, 3.5f, {-0.6f, 0.8f}};
    std::vector<float> ink_ref;
    outline_ink(spline_ref, inside, 64, 48, st, ink_ref, true);
    Rng rng(7);
    std::vector<uint8_t> A(1003), M(1003), D(1003), mix_ref(1003);
    for (size_t i = 0; i < A.size(); ++i) {
        A[i] = uint8_t(rng.next_u64());
        M[i] = uint8_t(rng.next_u64());
        D[i] = uint8_t(rng.next_u64());
    }
    combine_scalar(A.data(), M.data(), D.data(), 0.8f, mix_ref.data(), A.size());

    // Wash and mask lighting: random normals (some zero, some back faces),
    // a directional and a point scene light, a blend light; 203 pixels, so
    // the last vector is partial.
    raster::LightSet scene_ls;
    scene_ls.ambient = glm::vec3(0.3f, 0.25f, 0.2f);
    scene_ls.lights.push_back(
        {raster::Light::Kind::Directional, {0.6f, 0.8f, 0.6f}, {1.0f, 0.9f, 0.8f}, 0.8f, 0.0f});
    scene_ls.lights.push_back(
        {raster::Light::Kind::Point, {0.5f, 2.0f, 1.0f}, {0.5f, 0.5f, 1.0f}, 0.6f, 0.0f});
    raster::LightSet blend_ls;
    blend_ls.lights.push_back(
        {raster::Light::Kind::Directional, {0.7f, 0.7f, 1.0f}, glm::vec3(1.2f), 0.7f, 0.0f});
    const auto wl_scene = detail::prepare_wash_lights(scene_ls),
               wl_blend = detail::prepare_wash_lights(blend_ls);
    const int wn = 203, wcap = 208;
    std::vector<float> wf(size_t(wcap) * 7);
    for (int i = 0; i < wcap; ++i) {
        for (int k = 0; k < 3; ++k)
            wf[size_t(k * wcap + i)] = float(int(rng.next_u64() % 2001) - 1000) / 500.0f;
        wf[size_t(3 * wcap + i)] = rng.next_u64() % 3 == 0 ? -1.0f : 1.0f;
        for (int k = 4; k < 7; ++k)
            wf[size_t(k * wcap + i)] = float(int(rng.next_u64() % 2001) - 1000) / 700.0f;
        if (i % 17 == 0) wf[size_t(i)] = wf[size_t(wcap + i)] = wf[size_t(2 * wcap + i)] = 0.0f;
        if (i % 23 == 0)
            wf[size_t(4 * wcap + i)] = 0.5f, wf[size_t(5 * wcap + i)] = 2.0f, wf[size_t(6 * wcap + i)] = 1.0f;
    }
    auto wash_row = [&](std::vector<uint8_t>& bytes) {
        bytes.assign(size_t(wcap) * 4, 0);
        float* f = wf.data();
        uint8_t* b = bytes.data();
        return detail::WashRow{
            f, f + wcap, f + 2 * wcap, f + 3 * wcap, f + 4 * wcap, f + 5 * wcap, f + 6 * wcap,
            b, b + wcap, b + 2 * wcap, b + 3 * wcap};
    };
    const glm::vec3 wash_colour(0.3f, 0.5f, 0.2f);
    std::vector<uint8_t> wash_ref, wash_bytes;
    detail::wash_row_scalar(wl_scene, wl_blend, wash_colour, wash_row(wash_ref), wn);

    const auto& tree = test::grown("broadleaf");
    const raster::Camera cam = test::preset_camera("broadleaf", 160, 160);
    BlobOptions o;
    o.silhouettes = true;
    o.scalar_reference = true;
    raster::ThreadPool pool(2);
    auto frame_ref = render_blobs(tree.model, o, cam, pool);
    REQUIRE(frame_ref.ok());
    o.scalar_reference = false;

    const auto targets = hwy::SupportedAndGeneratedTargets();
    for (int64_t target : targets) {
        hwy::SetSupportedTargetsForTest(target);
        (void)hwy::SupportedTargets();
        INFO("target " << hwy::TargetName(target));
        const ShrinkWrap sw = shrink_wrap(m, c, r, 37, 0.2f, false);
        CHECK(sw.points == sw_ref.points);
        CHECK(sw.steps == sw_ref.steps);
        CHECK(sw.landed == sw_ref.landed);
        CHECK(bspline_closed(sw_ref.points, 7, false) == spline_ref);
        CHECK(bspline_closed(sw_ref.points, 7, false, OutlineCurve::ThroughPoints) == through_ref);
        std::vector<float> ink;
        outline_ink(spline_ref, inside, 64, 48, st, ink, false);
        CHECK(ink == ink_ref);
        std::vector<uint8_t> mix(A.size());
        combine_simd(A.data(), M.data(), D.data(), 0.8f, mix.data(), A.size());
        CHECK(mix == mix_ref);
        detail::wash_row_simd(wl_scene, wl_blend, wash_colour, wash_row(wash_bytes), wn);
        for (int c = 0; c < 4; ++c)
            CHECK(std::equal(wash_bytes.begin() + c * wcap, wash_bytes.begin() + c * wcap + wn,
                             wash_ref.begin() + c * wcap));
        auto f = render_blobs(tree.model, o, cam, pool);
        REQUIRE(f.ok());
        CHECK(f->image.pixels == frame_ref->image.pixels);
    }
    hwy::SetSupportedTargetsForTest(0);
    CHECK(targets.size() >= 2);
}
