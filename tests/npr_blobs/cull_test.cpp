// The group render culls back faces when every leaf is a closed solid
// (TreeMesh::closed_leaves): the G-buffer must be the one the whole draw
// gives, every byte, for every group, from eyes all round the tree and
// through the SIMD kernels and the scalar reference.
#include <catch2/catch.hpp>

#include <cstring>

#include "blob_scene.hpp"
#include "npr/blobs/group_render.hpp"
#include "raster/rasterizer.hpp"

using namespace canopy;

namespace {

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

} // namespace

TEST_CASE("group render: culling a closed tree's back faces changes only pixels a back face won",
          "[blobs][cull]") {
    for (const char* preset : {"broadleaf", "bush"}) {
        npr::blobs::BlobOptions bo;
        bo.division_diameter = plant::find_preset(preset)->division_diameter;
        auto scene = npr::blobs::build_blob_scene(test::grown(preset).model, bo);
        REQUIRE(scene.ok());
        REQUIRE(scene->mesh.closed_leaves);
        const plant::Bounds b = plant::bounds_of(test::grown(preset).model);
        const glm::vec3 lo(b.min), hi(b.max);
        raster::ThreadPool one(1);
        int groups = 0;
        size_t culled_pixels = 0, back_won = 0;
        for (const glm::vec3 dir :
             {glm::vec3(0, -0.2f, -1), glm::vec3(1, 0.3f, 0.2f), glm::vec3(-0.4f, -0.9f, 0.6f)}) {
            const raster::Camera cam =
                raster::frame_bounds(lo, hi, dir, glm::vec3(0, 1, 0), 35.0f, 192, 160, 1.05f);
            const raster::ClipMesh cm = raster::transform(scene->mesh.mesh, cam, one);
            REQUIRE(cm.status.ok());
            for (size_t k = 0; k < scene->leafy.size(); ++k) {
                const raster::Rect region = npr::blobs::screen_rect(cm, scene->triangles[k], 3);
                if (region.width <= 0) continue;
                raster::GBuffer all, culled;
                REQUIRE(
                    npr::blobs::group_render(cm, scene->triangles[k], region, all, one, nullptr, false).ok());
                REQUIRE(npr::blobs::group_render(cm, scene->triangles[k], region, culled, one, nullptr, true)
                            .ok());
                // Equal everywhere but where a back face won the depth test
                // against its own solid's front face by rounding (a pixel lit
                // from inside the leaf): there the culled draw shows a front face.
                size_t n = all.prim.size(), other = 0;
                for (size_t i = 0; i < n; ++i) {
                    if (all.prim[i] & raster::kBackFaceBit) {
                        ++back_won;
                        other += culled.prim[i] == 0 || (culled.prim[i] & raster::kBackFaceBit) != 0;
                        continue;
                    }
                    other += all.prim[i] != culled.prim[i] || all.id[i] != culled.id[i] ||
                             std::memcmp(&all.depth[i], &culled.depth[i], 4) != 0 ||
                             std::memcmp(&all.b1[i], &culled.b1[i], 4) != 0 ||
                             std::memcmp(&all.b2[i], &culled.b2[i], 4) != 0;
                }
                CHECK(other == 0);
                ++groups;
                for (uint32_t p : all.prim) culled_pixels += p != 0;
            }
        }
        INFO(preset << ": " << back_won << " of " << culled_pixels << " pixels showed a back face");
        CHECK(groups > 10);
        CHECK(culled_pixels > 5000);            // the groups cover real pixels
        CHECK(back_won * 2000 < culled_pixels); // rare: 1 in 12 514 pixels here
    }
}

TEST_CASE("group render: the scalar reference culls the same way", "[blobs][cull]") {
    npr::blobs::BlobOptions bo;
    bo.division_diameter = plant::find_preset("broadleaf")->division_diameter;
    auto scene = npr::blobs::build_blob_scene(test::grown("broadleaf").model, bo);
    REQUIRE(scene.ok());
    const raster::Camera cam = test::preset_camera("broadleaf", 160, 160);
    raster::ThreadPool one(1);
    const raster::ClipMesh cm = raster::transform(scene->mesh.mesh, cam, one);
    for (size_t k = 0; k < scene->leafy.size(); ++k) {
        const raster::Rect region = npr::blobs::screen_rect(cm, scene->triangles[k], 3);
        if (region.width <= 0) continue;
        raster::DrawOptions d;
        d.region = region;
        d.triangles = scene->triangles[k];
        d.scalar_reference = true;
        raster::GBuffer ref, culled;
        REQUIRE(raster::rasterize(cm, d, ref, one).ok());
        d.cull = raster::Cull::Back;
        REQUIRE(raster::rasterize(cm, d, culled, one).ok());
        CHECK(same_bytes(ref.depth, culled.depth));
        CHECK(same_bytes(ref.prim, culled.prim));
        CHECK(same_bytes(ref.b1, culled.b1));
    }
}

TEST_CASE("a group's screen box from its vertices is the box from its triangles", "[blobs][screen-rect]") {
    npr::blobs::BlobOptions bo;
    bo.division_diameter = plant::find_preset("broadleaf")->division_diameter;
    auto scene = npr::blobs::build_blob_scene(test::grown("broadleaf").model, bo);
    REQUIRE(scene.ok());
    REQUIRE(scene->vertices.size() == scene->triangles.size());
    const plant::Bounds b = plant::bounds_of(test::grown("broadleaf").model);
    const glm::vec3 lo(b.min), hi(b.max), mid = (lo + hi) * 0.5f;
    raster::ThreadPool one(1);
    size_t fewer = 0, all = 0;
    int whole = 0;
    for (int view = 0; view < 4; ++view) {
        // Three framed views, and an eye inside the crown (vertices behind it:
        // the whole frame).
        raster::Camera cam = view < 3
                                 ? raster::frame_bounds(lo, hi, glm::vec3(float(view) - 1.0f, -0.3f, -1.0f),
                                                        glm::vec3(0, 1, 0), 35.0f, 200, 150, 1.05f)
                                 : raster::look_at(mid, mid + glm::vec3(0, 0, 1), glm::vec3(0, 1, 0), 60.0f,
                                                   200, 150, 0.01f, 100.0f);
        const raster::ClipMesh cm = raster::transform(scene->mesh.mesh, cam, one);
        REQUIRE(cm.status.ok());
        for (size_t k = 0; k < scene->leafy.size(); ++k) {
            const raster::Rect a = npr::blobs::screen_rect(cm, scene->triangles[k], 5);
            const raster::Rect v = npr::blobs::screen_rect_of_vertices(cm, scene->vertices[k], 5);
            CHECK(a.x == v.x);
            CHECK(a.y == v.y);
            CHECK(a.width == v.width);
            CHECK(a.height == v.height);
            whole += a.width == 200 && a.height == 150;
            fewer += scene->vertices[k].size();
            all += scene->triangles[k].size() * 3;
        }
    }
    CHECK(whole > 0);       // the inside eye sees some group's vertices behind it
    CHECK(fewer * 2 < all); // and the vertex list is the cheaper walk
}
