// The SIMD transform gives the scalar reference's bytes, on every target,
// hostile vertices included.
#include <catch2/catch.hpp>

#include <cstring>
#include <limits>
#include <vector>

#include <hwy/highway.h>
#include <hwy/targets.h>

#include "core/rng.hpp"
#include "raster/camera.hpp"
#include "raster/pipeline.hpp"

using namespace canopy;
using namespace canopy::raster;

TEST_CASE("transform_simd matches transform_scalar bit for bit on every target",
          "[raster][simd][transform]") {
    Rng rng(7);
    std::vector<glm::vec3> pos;
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    const float specials[] = {0.0f, -0.0f, 1e-30f, 1e30f, -1e30f, 3e38f, inf, -inf, nan, 0.5f, 2.0f, -7.0f};
    for (int i = 0; i < 5000; ++i) {
        glm::vec3 p(float(rng.uniform() * 6.0 - 3.0), float(rng.uniform() * 6.0 - 3.0),
                    float(rng.uniform() * 6.0 - 3.0));
        if (i % 7 == 0) p[i % 3] = specials[(i / 7) % 12];
        if (i % 11 == 0) p *= float(rng.uniform() * 1e6);
        pos.push_back(p);
    }
    for (const Camera& cam : {look_at({0.3f, 0.2f, 1.2f}, {0, 0, 0}, {0, 1, 0}, 70.0f, 640, 480, 0.5f, 10.0f),
                              look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 20.0f, 16384, 16384, 0.01f, 100.0f),
                              look_at_ortho({0, 0, 4}, {0, 0, 0}, {0, 1, 0}, 2.0f, 300, 200, 0.1f, 10.0f)}) {
        detail::TransformParams tp;
        const glm::mat4 m = cam.view_proj();
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) tp.m[c * 4 + r] = m[c][r];
        tp.gx = 1.0f + 2.0f * float(limits::kGuardBand) / float(cam.width);
        tp.gy = 1.0f + 2.0f * float(limits::kGuardBand) / float(cam.height);
        tp.width = cam.width;
        tp.height = cam.height;
        const size_t n = pos.size();
        std::vector<glm::vec4> ref_clip(n), clip(n);
        std::vector<ClipMesh::Screen> ref_screen(n), screen(n);
        detail::transform_scalar(tp, pos.data(), 0, n, ref_clip.data(), ref_screen.data());
        for (int64_t target : hwy::SupportedAndGeneratedTargets()) {
            hwy::SetSupportedTargetsForTest(target);
            INFO("target " << hwy::TargetName(target));
            std::memset(static_cast<void*>(clip.data()), 0xAB, n * sizeof(glm::vec4));
            std::memset(static_cast<void*>(screen.data()), 0xAB, n * sizeof(ClipMesh::Screen));
            size_t done = detail::transform_simd(tp, pos.data(), n, clip.data(), screen.data());
            CHECK(done + 64 > n);
            detail::transform_scalar(tp, pos.data(), done, n, clip.data(), screen.data());
            CHECK(std::memcmp(clip.data(), ref_clip.data(), n * sizeof(glm::vec4)) == 0);
            CHECK(std::memcmp(screen.data(), ref_screen.data(), n * sizeof(ClipMesh::Screen)) == 0);
        }
        hwy::SetSupportedTargetsForTest(0);
    }
}

TEST_CASE("transform names the first bad index of a big mesh, whatever the thread count",
          "[raster][transform]") {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.indices.assign(3 * 400000, 1);
    m.indices[700001] = 3;
    m.indices[900000] = 7;
    const Camera cam = look_at({0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 45.0f, 64, 64, 0.5f, 10.0f);
    for (int threads : {1, 2, 3}) {
        ThreadPool pool(threads);
        ClipMesh cm = transform(m, cam, pool);
        REQUIRE(!cm.status.ok());
        CHECK(cm.status.error().to_string() == "mesh: index 700001 is out of range");
    }
}
