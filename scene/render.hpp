// scene/render: one call per frame. render(scene) gives exactly the pixels
// `canopy render` writes for the same settings (the CLI calls it), so a
// program that embeds Canopy and a CI job that runs the command agree to
// the byte.
//
//     canopy::scene::Scene s;              // the defaults of `canopy render`
//     s.style = canopy::scene::Style::Blobs;
//     s.width = s.height = 512;
//     auto image = canopy::scene::render(s);   // Result<raster::ImageRGBA8>
//     if (!image) puts(image.error().to_string().c_str());
//
// Loading a tree costs more than drawing it; a program that draws one tree
// many times loads it once (load_scene) and calls the second form.
//
// Thread safety: render() touches no global state. Two threads may render
// at once with their own RenderOptions (each its own pool, or none: each
// call makes one); a LoadedScene is only read, so several threads may draw
// from one. A ThreadPool serves one render at a time. Errors are values:
// nothing is thrown out of these calls (an allocation failure is reported
// as ErrorKind::LimitExceeded).
#pragma once

#include <atomic>
#include <functional>
#include <memory>

#include "core/status.hpp"
#include "npr/blobs/render_blobs.hpp"
#include "npr/regions/render_regions.hpp"
#include "raster/image.hpp"
#include "raster/thread_pool.hpp"
#include "scene/draw.hpp"
#include "scene/load_scene.hpp"
#include "scene/scene.hpp"

namespace canopy::scene {

// What a render drew, for reports (`canopy render --json`).
struct RenderStats {
    size_t groups = 0;    // blobs: leaf groups drawn as blobs; regions: leaves painted; photo: 0
    size_t leaves = 0;    // the tree's leaves
    size_t segments = 0;  // the tree's branch segments
    size_t triangles = 0; // photo: the mesh's; regions: the frame's; blobs: 0
};

// Where a render is, for a progress display.
enum class Stage : uint8_t {
    Load, // reading or growing the tree and framing it (render(scene) only)
    Draw, // the style drawing the frame
};

// Called on the calling thread as each stage starts; false stops the render
// (ErrorKind::Cancelled, nothing drawn after it).
using ProgressFn = std::function<bool(Stage stage)>;

struct RenderOptions {
    // Worker threads when no pool is given: 0 = one per core. The pixels do
    // not depend on it.
    int threads = 0;
    raster::ThreadPool* pool = nullptr; // the caller's pool (then `threads` is unused)
    WarnFn warn;                        // warnings of the source and the style; empty = dropped
    // With the style's intermediate passes (only the matching one is filled).
    npr::blobs::BlobPasses* blob_passes = nullptr;
    npr::regions::RegionPasses* region_passes = nullptr;
    RenderStats* stats = nullptr; // filled when given
    ProgressFn progress;          // empty = none
    // Set from any thread to stop the render: it ends with
    // ErrorKind::Cancelled at its next draw (every draw checks before it
    // covers a pixel), and no partial image is returned.
    const std::atomic<bool>* cancel = nullptr;
};

// One scene drawn again and again (a preview, a server answering the same
// request, a benchmark): the Renderer keeps what a frame derives from the
// scene (the photo style's mesh, the blob groups, the region geometry) and
// the memory every draw works in, so that from the second frame on, with
// the same pool and an image of the frame's size, a frame allocates nothing
// on the heap (tests/scene/alloc_test.cpp counts). Its pixels are render()'s.
//
//     auto loaded = canopy::scene::load_scene(s);      // once
//     canopy::scene::Renderer r(s, **loaded);
//     canopy::raster::ImageRGBA8 image;
//     for (;;) if (!r.render(image, options)) ...       // each frame
//
// Thread safety: one render() at a time per Renderer; the LoadedScene is
// only read and must outlive it.
class Renderer {
  public:
    Renderer(const Scene& scene, const LoadedScene& loaded);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    const Scene& scene() const;
    // Draws the scene into `image` (made the scene's size; its storage is
    // reused when it has it already).
    [[nodiscard]] Status render(raster::ImageRGBA8& image, const RenderOptions& options = {});

    struct State; // opaque: what the frames keep

  private:
    std::unique_ptr<State> state_;
};

// Loads, frames and draws the scene.
[[nodiscard]] Result<raster::ImageRGBA8> render(const Scene& scene, const RenderOptions& options = {});

// Draws an already loaded scene (load_scene(scene), the same scene's tree,
// size and camera).
[[nodiscard]] Result<raster::ImageRGBA8> render(const Scene& scene, const LoadedScene& loaded,
                                                const RenderOptions& options = {});

} // namespace canopy::scene
