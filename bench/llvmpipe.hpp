// bench/llvmpipe: the peer renderer, Mesa's llvmpipe through OSMesa.
//
// The benchmark's yardstick is a mature, JIT-compiled, multi-threaded CPU
// rasterizer doing the same job: the same Mesh and the same camera
// matrices, per-pixel Phong in GLSL, geometry uploaded once, depth test on,
// no culling, glFinish inside the timed frame. LP_NUM_THREADS is read once,
// when the first context is created, so each thread count needs a fresh
// process: see peer_process.hpp.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/status.hpp"
#include "raster/camera.hpp"
#include "raster/mesh.hpp"

namespace canopy::bench {

// Per-pixel Phong in world space, white light; the defaults are the
// benchmark's rig (the same as raster::default_lights()).
struct PhongRig {
    glm::vec3 to_light{0.5f, 0.5f, 1.0f}; // normalised by the shader setup
    float ambient = 0.1f;
    float diffuse = 0.8f;
    float specular = 0.3f;
    float shininess = 32.0f;
};

enum class PeerShading : uint8_t {
    Phong, // mesh needs normals
    Flat,  // one colour, for the fill-rate test
};

struct PeerRun {
    std::vector<double> frame_ms; // every timed frame, in order
    std::vector<double> cpu_ms;   // process CPU time of each timed frame (all threads)
    uint64_t covered = 0;         // pixels drawn in the last frame
    std::string renderer;         // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
};

// True when this build has OSMesa (CANOPY_HAVE_OSMESA).
bool llvmpipe_built();

// Draws one untimed warm-up frame, then `frames` timed ones (clear, draw,
// glFinish), at the camera's width x height. If `rgba` is given it receives
// the last frame, top row first (as raster::ImageRGBA8). Call it at most once
// per process. With `samples` > 1 the frame is drawn into a multisampled
// framebuffer object of that many samples and resolved into the OSMesa
// buffer by glBlitFramebuffer inside the timed frame (MSAA as an
// application does it).
Result<PeerRun> llvmpipe_draw(const raster::Mesh& mesh, const raster::Camera& camera, PeerShading shading,
                              const PhongRig& rig, int frames, std::vector<uint8_t>* rgba = nullptr,
                              int samples = 1);

} // namespace canopy::bench
