// The SIMD binning (bin_simd) makes bin_triangle's decisions on every target:
// a dense sphere of sub-pixel triangles, every cull mode, a region and a
// scissor, against the scalar reference path.
#include <catch2/catch.hpp>

#include <hwy/highway.h>
#include <hwy/targets.h>

#include "raster/camera.hpp"
#include "raster/primitives.hpp"
#include "raster/rasterizer.hpp"
#include "support/sha256.hpp"

using namespace canopy;
using namespace canopy::raster;
using canopy::test::sha256;

namespace {

std::string draw_hash(const ClipMesh& cm, DrawOptions opt, bool scalar) {
    ThreadPool pool(2);
    opt.scalar_reference = scalar;
    GBuffer g;
    REQUIRE(rasterize(cm, opt, g, pool).ok());
    return sha256(g.depth) + sha256(g.prim) + sha256(g.b1) + sha256(g.b2) + sha256(g.id);
}

} // namespace

TEST_CASE("SIMD binning matches the scalar reference on every target", "[raster][simd][bin]") {
    const Mesh mesh = uv_sphere(150, 300, 1.0f); // ~90k triangles on ~100x100 pixels
    ThreadPool pool(1);
    // Close enough that some triangles need clipping at the near plane, too.
    for (const Camera& cam :
         {frame_bounds({-1, -1, -1}, {1, 1, 1}, {0, 0, -1}, {0, 1, 0}, 35.0f, 120, 110),
          look_at({0.2f, 0.1f, 1.3f}, {0, 0, 0}, {0, 1, 0}, 60.0f, 97, 83, 0.5f, 10.0f)}) {
        const ClipMesh cm = transform(mesh, cam, pool);
        for (Cull cull : {Cull::None, Cull::Back, Cull::Front}) {
            DrawOptions a;
            a.cull = cull;
            DrawOptions b = a;
            b.region = {7, 5, 90, 70};
            b.scissor = {20, 11, 41, 37};
            for (const DrawOptions& opt : {a, b}) {
                const std::string ref = draw_hash(cm, opt, true);
                for (int64_t target : hwy::SupportedAndGeneratedTargets()) {
                    hwy::SetSupportedTargetsForTest(target);
                    INFO("target " << hwy::TargetName(target) << ", cull " << int(cull));
                    CHECK(draw_hash(cm, opt, false) == ref);
                }
                hwy::SetSupportedTargetsForTest(0);
            }
        }
    }
}
