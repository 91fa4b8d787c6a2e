// A scene drawn again by one scene::Renderer allocates nothing on the heap
// from its second frame on (issue 16 item 4, docs/embedding.md), in every
// style (photo, regions, blobs, the blobs also with the leaf-fitted outline
// and silhouettes): every operator new of this executable is replaced by
// one that counts while a frame is drawn. Its own executable, so the
// counting new serves no other suite. bench/memory prints the same counts
// at larger sizes.
#include <atomic>
#include <cstdlib>
#include <new>

#include <catch2/catch.hpp>

#include "npr/blobs/blob_options.hpp"
#include "npr/regions/palette.hpp"
#include "scene/render.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<uint64_t> g_calls{0};

void* counted(std::size_t n, std::size_t align) {
    if (g_counting.load(std::memory_order_relaxed)) g_calls.fetch_add(1, std::memory_order_relaxed);
    if (n == 0) n = 1;
    void* p = align > alignof(std::max_align_t) ? std::aligned_alloc(align, (n + align - 1) / align * align)
                                                : std::malloc(n);
    if (!p) throw std::bad_alloc();
    return p;
}
} // namespace

void* operator new(std::size_t n) {
    return counted(n, 0);
}
void* operator new[](std::size_t n) {
    return counted(n, 0);
}
void* operator new(std::size_t n, std::align_val_t a) {
    return counted(n, std::size_t(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
    return counted(n, std::size_t(a));
}
// The nothrow forms too: every new of this executable must pair with the
// free() below (ASan checks that it does).
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
    try {
        return counted(n, 0);
    } catch (...) {
        return nullptr;
    }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
    try {
        return counted(n, 0);
    } catch (...) {
        return nullptr;
    }
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    try {
        return counted(n, std::size_t(a));
    } catch (...) {
        return nullptr;
    }
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    try {
        return counted(n, std::size_t(a));
    } catch (...) {
        return nullptr;
    }
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
    std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
    std::free(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
    std::free(p);
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete[](void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
    std::free(p);
}

using namespace canopy;

namespace {

// The heap allocations of a Renderer's second frame,
// and that frame's pixels.
uint64_t allocations_of_repeat(const scene::Scene& s, int threads, raster::ImageRGBA8& image) {
    auto loaded = scene::load_scene(s);
    REQUIRE(loaded);
    raster::ThreadPool pool(threads);
    scene::RenderOptions o;
    o.pool = &pool;
    scene::Renderer renderer(s, **loaded);
    REQUIRE(renderer.render(image, o));
    g_calls = 0;
    g_counting = true;
    const Status second = renderer.render(image, o);
    g_counting = false;
    REQUIRE(second);
    return g_calls.load();
}

} // namespace

TEST_CASE("the counting operator new counts", "[scene][alloc]") {
    g_calls = 0;
    g_counting = true;
    auto* v = new std::vector<int>(100);
    g_counting = false;
    delete v;
    CHECK(g_calls.load() == 2); // the vector and its elements
}

TEST_CASE("a repeated photo or regions frame allocates nothing", "[scene][alloc]") {
    for (scene::Style style : {scene::Style::Photo, scene::Style::Regions})
        for (int threads : {1, 2}) {
            CAPTURE(scene::style_name(style), threads);
            scene::Scene s;
            s.style = style;
            s.width = 256;
            s.height = 192;
            raster::ImageRGBA8 image;
            CHECK(allocations_of_repeat(s, threads, image) == 0);
            // The same pixels as a one-off render.
            auto once = scene::render(s);
            REQUIRE(once);
            CHECK(image.width == 256);
            CHECK(image.height == 192);
            CHECK(image.pixels == once->pixels);
        }
}

TEST_CASE("a repeated frame over a regions preset with layers of its own allocates nothing",
          "[scene][alloc]") {
    scene::Scene s;
    s.style = scene::Style::Regions;
    s.width = s.height = 128;
    auto paper = npr::regions::region_preset("paper");
    REQUIRE(paper);
    s.regions.options = *paper;
    raster::ImageRGBA8 image;
    CHECK(allocations_of_repeat(s, 1, image) == 0);
    auto once = scene::render(s);
    REQUIRE(once);
    CHECK(image.pixels == once->pixels);
}

TEST_CASE("a repeated blob frame allocates nothing", "[scene][alloc]") {
    // The paper's outline, then the outline fitted to the leaves with the
    // leaves' silhouettes (`--blobs-outline-fit leaves --blobs-silhouettes`): its
    // regions grow while a frame is drawn, and its worker buffers trade places.
    for (bool fitted : {false, true})
        for (int threads : {1, 2}) {
            CAPTURE(fitted, threads);
            scene::Scene s;
            s.style = scene::Style::Blobs;
            s.width = 256;
            s.height = 192;
            if (fitted) {
                s.blobs.options.outline_fit = npr::blobs::OutlineFit::Leaves;
                s.blobs.options.silhouettes = true;
            }
            raster::ImageRGBA8 image;
            CHECK(allocations_of_repeat(s, threads, image) == 0);
            auto once = scene::render(s);
            REQUIRE(once);
            CHECK(image.width == 256);
            CHECK(image.height == 192);
            CHECK(image.pixels == once->pixels);
        }
}
