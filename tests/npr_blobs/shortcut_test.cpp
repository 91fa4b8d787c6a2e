// The frame's shortcuts (wash, mask and detail shaded only where the
// billboard shows them, buffers reused across blobs, the structure drawn as
// a job beside the blobs) against the full path: asking for the passes makes
// every blob shade all of its pixels, so the frames must be byte-equal.
#include <catch2/catch.hpp>

#include "blob_scene.hpp"
#include "npr/blobs/render_blobs.hpp"

using namespace canopy;
using namespace canopy::npr::blobs;

TEST_CASE("blob frame: the shaded-only-where-shown path gives the full path's bytes", "[blobs][frame]") {
    const auto& t = test::grown("broadleaf");
    const raster::Camera cam = test::preset_camera("broadleaf", 200, 180);
    std::vector<BlobOptions> variants(5);
    variants[4].outline_fit = OutlineFit::Leaves; // regions grown in place around fitted outlines
    variants[1].silhouettes = true;
    variants[1].detail = 0.4f;
    variants[2].outline_width = 0.0f; // no ink over the inside: nothing skipped for it
    variants[2].outline_wide_width = 6.0f;
    variants[2].scalar_reference = true;
    raster::Light point;
    point.kind = raster::Light::Kind::Point;
    point.vector = glm::vec3(2.0f, 6.0f, 4.0f);
    point.specular = 0.0f;
    variants[3].scene_lights.lights.push_back(point); // point lights need the positions
    variants[3].detail = 0.0f;
    for (size_t v = 0; v < variants.size(); ++v) {
        INFO("variant " << v);
        raster::ThreadPool p1(1), p2(2);
        BlobPasses passes;
        auto full = render_blobs(t.model, variants[v], cam, p1, &passes);
        REQUIRE(full.ok());
        auto fast1 = render_blobs(t.model, variants[v], cam, p1);
        auto fast2 = render_blobs(t.model, variants[v], cam, p2);
        REQUIRE(fast1.ok());
        REQUIRE(fast2.ok());
        CHECK(fast1->image.pixels == full->image.pixels);
        CHECK(fast2->image.pixels == full->image.pixels);
        REQUIRE(fast2->blobs.size() == full->blobs.size());
        for (size_t k = 0; k < full->blobs.size(); ++k) {
            CHECK(fast2->blobs[k].id == full->blobs[k].id);
            CHECK(fast2->blobs[k].control_points == full->blobs[k].control_points);
        }
    }
}

TEST_CASE("multisampled blob frame: the shortcut path gives the full path's bytes", "[blobs][frame][msaa]") {
    const auto& t = test::grown("broadleaf");
    const raster::Camera cam = test::preset_camera("broadleaf", 200, 180);
    std::vector<BlobOptions> variants(3);
    variants[1].silhouettes = true;
    variants[1].detail = 0.4f;
    variants[2].outline_fit = OutlineFit::Leaves;
    variants[2].scalar_reference = true;
    auto scene = build_blob_scene(t.model, variants[0]);
    REQUIRE(scene.ok());
    for (size_t v = 0; v < variants.size(); ++v) {
        INFO("variant " << v);
        auto sc = build_blob_scene(t.model, variants[v]);
        REQUIRE(sc.ok());
        raster::ThreadPool p1(1), p2(2);
        const auto draw = [&](raster::ThreadPool& pool, BlobPasses* passes) {
            BlobFrame f;
            BlobRenderOptions how;
            how.samples = 4;
            how.passes = passes;
            REQUIRE(render_blobs_into(*sc, variants[v], cam, pool, f, how));
            return f;
        };
        BlobPasses passes;
        const BlobFrame full = draw(p1, &passes), fast1 = draw(p1, nullptr), fast2 = draw(p2, nullptr);
        CHECK(fast1.image.pixels == full.image.pixels);
        CHECK(fast2.image.pixels == full.image.pixels);
    }
}
