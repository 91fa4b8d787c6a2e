// canopy_memory_bench: what a repeated frame costs an embedder in heap: for
// each style and size, one scene loaded once (scene::load_scene) and drawn
// twice by one scene::Renderer on one thread; the second frame's heap
// allocations (calls to operator new and their bytes, counted by the
// replacement below) and this process's peak RSS so far. docs/embedding.md.
// tests/scene_alloc holds the counts to zero at a small size; this prints
// them at 512^2 and 1024^2, beside the process's peak RSS.
#include <sys/resource.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>

#include "scene/render.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<uint64_t> g_calls{0}, g_bytes{0};
} // namespace

void* operator new(std::size_t n) {
    if (g_counting.load(std::memory_order_relaxed)) {
        g_calls.fetch_add(1, std::memory_order_relaxed);
        g_bytes.fetch_add(n, std::memory_order_relaxed);
    }
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}

int main() {
    using namespace canopy;
    std::printf("style    size | allocations  MB allocated (the second frame of a loaded scene, 1 thread)\n");
    for (int size : {512, 1024})
        for (scene::Style style : {scene::Style::Photo, scene::Style::Blobs, scene::Style::Regions}) {
            scene::Scene s;
            s.style = style;
            s.width = s.height = size;
            auto loaded = scene::load_scene(s);
            if (!loaded) return std::fprintf(stderr, "%s\n", loaded.error().to_string().c_str()), 1;
            raster::ThreadPool pool(1);
            scene::RenderOptions o;
            o.pool = &pool;
            scene::Renderer renderer(s, **loaded);
            raster::ImageRGBA8 image;
            if (Status first = renderer.render(image, o); !first) return 1;
            g_calls = 0;
            g_bytes = 0;
            g_counting = true;
            Status second = renderer.render(image, o);
            g_counting = false;
            if (!second) return 1;
            std::printf("%-8s %4d | %11llu %11.1f\n", scene::style_name(style), size,
                        static_cast<unsigned long long>(g_calls.load()), double(g_bytes.load()) / 1048576.0);
        }
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    std::printf("peak RSS of this process (every case above): %.1f MB\n", double(ru.ru_maxrss) / 1024.0);
}
