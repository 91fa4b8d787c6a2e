// The coverage kernels never touch memory past the tile buffer, not even
// with masked-out lanes (which some CPUs fault on when the compiler turns a
// masked store into vextract to memory): a tile buffer ends right at an
// inaccessible page, and small triangles on the tile's last rows are covered
// on every SIMD target.
#include <catch2/catch.hpp>

#include <sys/mman.h>
#include <unistd.h>

#include <hwy/highway.h>
#include <hwy/targets.h>

#include <algorithm>
#include <limits>
#include <new>
#include <vector>

#include "raster/pipeline.hpp"
#include "support/raster_fixtures.hpp"

using namespace canopy;
using namespace canopy::raster;

TEST_CASE("coverage stays inside the tile buffer on its last rows", "[raster][simd][bounds]") {
    const size_t page = size_t(sysconf(_SC_PAGESIZE));
    const size_t body = (sizeof(detail::TileBuffer) + page - 1) / page * page;
    void* region = mmap(nullptr, body + page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    REQUIRE(region != MAP_FAILED);
    char* guard = static_cast<char*>(region) + body;
    REQUIRE(mprotect(guard, page, PROT_NONE) == 0);
    // The buffer's last byte is the byte before the guard page.
    auto* tile = new (guard - sizeof(detail::TileBuffer)) detail::TileBuffer;

    // Triangles 1 to 3 pixels tall ending on rows 61 to 63, 1 to 4 wide, in
    // every column band: boxes whose stamp has rows past the tile.
    Mesh m;
    for (int h = 1; h <= 3; ++h)
        for (int w = 1; w <= 4; ++w)
            for (int x = 0; x + w <= 64; x += 9) {
                const float y1 = 64.0f - float(h) * 0.3f, y0 = y1 - float(h);
                const uint32_t b = uint32_t(m.positions.size());
                m.positions.push_back({float(x) + 0.1f, y0, 0.1f});
                m.positions.push_back({float(x + w) - 0.1f, y0, 0.1f});
                m.positions.push_back({float(x) + 0.1f, y1, 0.1f});
                m.indices.insert(m.indices.end(), {b, b + 1, b + 2});
            }
    ThreadPool pool(1);
    const ClipMesh cm = transform(m, test::pixel_camera(64, 64), pool);
    DrawOptions opt;
    const detail::DrawContext dc = detail::make_draw_context(cm, opt, {0, 0, 64, 64});
    std::vector<uint32_t> items(m.triangle_count());
    for (uint32_t t = 0; t < items.size(); ++t) items[t] = t;
    detail::CoverContext ctx{&m, 0, 0, 64, 64};
    const auto count = [&](bool scalar) {
        std::fill_n(tile->depth, 64 * detail::kTileStride, std::numeric_limits<float>::infinity());
        std::fill_n(tile->prim, 64 * detail::kTileStride, 0u);
        detail::cover_items(dc, items.data(), items.size(), nullptr, ctx, *tile, scalar);
        size_t n = 0;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) n += tile->prim[y * detail::kTileStride + x] != 0;
        return n;
    };
    const size_t covered = count(true);
    CHECK(covered > 50);
    for (int64_t target : hwy::SupportedAndGeneratedTargets()) {
        hwy::SetSupportedTargetsForTest(target);
        INFO("target " << hwy::TargetName(target));
        CHECK(count(false) == covered);
    }
    hwy::SetSupportedTargetsForTest(0);
    munmap(region, body + page);
}
