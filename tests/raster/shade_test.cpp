// Phong shading: the SIMD path gives the scalar reference's bytes on every
// target, also where it may skip powf (exponents 0, fractional, huge, NaN) and
// with several point lights.
#include <catch2/catch.hpp>

#include <limits>

#include <hwy/highway.h>
#include <hwy/targets.h>

#include "scenes.hpp"
#include "support/sha256.hpp"

using namespace canopy;
using namespace canopy::test;

TEST_CASE("shade_phong SIMD matches the scalar reference for unusual exponents", "[raster][simd][shade]") {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (float shin : {0.0f, 0.5f, 1.0f, 200.0f, -3.0f, nan}) {
        Scene s = lit_sphere(96);
        s.mesh.materials[0].shininess = shin;
        raster::Light point;
        point.kind = raster::Light::Kind::Point;
        point.vector = {0.5f, -2.0f, 3.0f};
        point.specular = 0.9f;
        s.lights.lights.push_back(point);
        const Rendered ref = render(s, 1, true);
        for (int64_t target : hwy::SupportedAndGeneratedTargets()) {
            hwy::SetSupportedTargetsForTest(target);
            INFO("target " << hwy::TargetName(target) << ", shininess " << shin);
            CHECK(sha256(render(s, 2, false).image.pixels) == sha256(ref.image.pixels));
        }
        hwy::SetSupportedTargetsForTest(0);
    }
}

TEST_CASE("shade_phong SIMD matches the scalar reference on two-sided back faces", "[raster][simd][shade]") {
    // From inside a two-sided sphere every visible pixel is a back face, so
    // the normal is flipped toward the eye (the table interpolation's Flip).
    Scene s = lit_sphere(90);
    s.mesh.materials[0].two_sided = true;
    s.camera =
        raster::look_at({0.1f, 0.0f, 0.2f}, {0.0f, 0.2f, -1.0f}, {0, 1, 0}, 80.0f, 90, 90, 0.05f, 5.0f);
    const Rendered ref = render(s, 1, true);
    size_t back = 0;
    for (uint32_t p : ref.g.prim) back += (p & raster::kBackFaceBit) != 0;
    REQUIRE(back == 90 * 90);
    for (int64_t target : hwy::SupportedAndGeneratedTargets()) {
        hwy::SetSupportedTargetsForTest(target);
        INFO("target " << hwy::TargetName(target));
        CHECK(sha256(render(s, 2, false).image.pixels) == sha256(ref.image.pixels));
    }
    hwy::SetSupportedTargetsForTest(0);
    s.mesh.materials[0].two_sided = false; // the flip matters: unflipped, the picture differs
    CHECK(sha256(render(s, 1, true).image.pixels) != sha256(ref.image.pixels));
}
