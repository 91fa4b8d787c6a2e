// npr/blobs/blend_mask: the colour wash and the alpha mask, both lit renders
// of the blob mesh (Dudley & Grimm §4.1, §4.2.2, Fig. 4e-f), and the formula
// that mixes the wash with the detail: abstract * a + detail * (1 - a).
//
// The mask is the blob mesh in white under the blend lights (one light,
// given relative to the viewer, with its own diffuse and ambient shares), so
// a = ambient + diffuse * max(0, n . l) (times strength), clamped to [0, 1]:
// light parts of the blob show the wash, shadowed parts the leaves. The mix
// works on bytes channel by channel; the SIMD kernel gives the scalar bits.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/status.hpp"
#include "npr/blobs/blob_options.hpp"
#include "raster/camera.hpp"
#include "raster/gbuffer.hpp"
#include "raster/image.hpp"
#include "raster/mesh.hpp"
#include "raster/rasterizer.hpp"
#include "raster/shade.hpp"

namespace canopy::npr::blobs {

// The blend light as a world-space light set.
raster::LightSet blend_lights(const BlendLight& light, const raster::Camera& camera);
// The same into `out`, its list's storage reused.
void blend_lights(const BlendLight& light, const raster::Camera& camera, raster::LightSet& out);

// The colour wash and the mask in one pass over the blob mesh's G-buffer
// (both are diffuse only, so one normal fetch serves both):
//   wash = colour * (ambient + sum_l diffuse_l * colour_l * max(0, n . l))
//   mask = ambient_b + sum_b diffuse_b * colour_b.r * max(0, n . l_b)
// with n the interpolated vertex normal (flipped on back faces), l toward
// each light (directional, or from the pixel's position to a point light).
// Empty pixels, and with `only` the pixels where only[i] == 0 (a mask of
// the images' size, e.g. the billboard's inside), get wash = colour, mask =
// white. The images cover the frame rectangle `out` (width 0: g's own);
// their pixels outside g are empty too. Their buffers are reused when big
// enough. The lighting runs a row of pixels at a time in SIMD lanes, or in
// the scalar reference (the same float operations in the same order).
struct WashScratch;
struct WashOptions {
    const uint8_t* only = nullptr;
    raster::Rect out;
    bool scalar_reference = false;
    WashScratch* scratch = nullptr; // kept row buffers and lights (below); nullptr = the call's own
};
void shade_wash_and_mask(const raster::Mesh& blob, const raster::GBuffer& g, glm::vec3 colour,
                         const raster::LightSet& scene, const raster::LightSet& blend,
                         raster::ImageRGBA8& wash, raster::ImageRGBA8& mask, const WashOptions& options = {});

namespace detail {

// A light with what does not change over the pixels worked out once.
struct WashLight {
    bool point = false;
    float x = 0, y = 0, z = 0; // directional: toward the light; point: its position
    float len = 0;             // directional: |(x, y, z)|
    float dc[3] = {0, 0, 0};   // diffuse share times colour, per channel
};
struct WashLights {
    float ambient[3] = {0, 0, 0};
    std::vector<WashLight> lights;
};
WashLights prepare_wash_lights(const raster::LightSet& set);
void prepare_wash_lights(const raster::LightSet& set, WashLights& out);

// One row of shaded pixels, structure of arrays, n used and room for n
// rounded up to 16 (the SIMD kernel reads whole vectors; padding lanes hold
// harmless values). In: the interpolated, not yet normalised normal (nx, ny,
// nz), the side sign s (+1 front, -1 back face) and the position (px, py, pz;
// read only with point lights). Out: the wash bytes r, g, b and the mask a.
struct WashRow {
    float *nx, *ny, *nz, *s, *px, *py, *pz;
    uint8_t *r, *g, *b, *a;
};
// Per pixel: len = |n|; n = (len > 0 ? n / len : (0, 0, 1)) * s; then
// wash_c = to_u8(colour_c * light(scene, c)), a = to_u8(light(blend, 0)),
// light(L, c) = ambient_c + sum over lights with l_len > 0 and
// n.l / l_len > 0 of dc_c * (n.l / l_len).
void wash_row_scalar(const WashLights& scene, const WashLights& blend, glm::vec3 colour, const WashRow& row,
                     int n);
void wash_row_simd(const WashLights& scene, const WashLights& blend, glm::vec3 colour, const WashRow& row,
                   int n);

} // namespace detail

// What shade_wash_and_mask works in, kept by a caller shading blob after
// blob so that it allocates nothing once the buffers have grown.
struct WashScratch {
    detail::WashLights scene, blend;
    std::vector<float> floats;
    std::vector<uint8_t> bytes;
    std::vector<int> where;
};

// The wash, the mask and their mix with the detail in one pass over the blob
// mesh's tiles (raster::rasterize_tiles), for a caller that needs only the
// mix: no G-buffer of the blob, no image of the wash or of the mask (about
// 28 bytes per region pixel less). `out` is the frame rectangle of `need`,
// `covered` and `detail`. Where need[i] == 1 and the blob is drawn, the
// wash and the mask are what shade_wash_and_mask gives there and detail[i]
// becomes combine(wash, mask, covered[i] ? detail[i] : wash); need[i] is
// then 2. mix_unshaded then mixes the other pixels of a row: those
// shade_wash_and_mask leaves empty (wash = colour, mask = white). Together
// they give the bytes of shade_wash_and_mask(only = need), the detail
// filled with the wash where not covered, and combine.
struct WashMix {
    glm::vec3 colour{0.0f};
    const raster::LightSet* scene = nullptr;
    const raster::LightSet* blend = nullptr;
    raster::Rect out;
    uint8_t* need = nullptr;
    const uint8_t* covered = nullptr;
    float amount = 1.0f; // BlobOptions::detail
    raster::ImageRGBA8* detail = nullptr;
    // The detail is multisampled, its coverage in alpha: it is laid over
    // the wash by its alpha instead of taken where `covered`.
    bool detail_alpha = false;
    bool scalar_reference = false;
    WashScratch* scratch = nullptr; // required (its lights; the rows are on the stack)
};
Status wash_and_mix(const raster::ClipMesh& blob_clip, const raster::Mesh& blob,
                    const raster::DrawOptions& draw, const WashMix& mix, raster::ThreadPool& pool);
// Row y of `out` (region pixels), columns [x0, x1): the pixels with need != 2.
void mix_unshaded(const WashMix& mix, int y, int x0, int x1);

// out[i] = to_u8(A*a + D*(1 - a)) per byte i, with A = abstract[i]/255,
// D = detail[i]/255, a = 1 - amount * (1 - mask[i]/255); all channels alike
// (the mask is grey with alpha 255, so alpha is the abstract's).
void combine_scalar(const uint8_t* abstract, const uint8_t* mask, const uint8_t* detail, float amount,
                    uint8_t* out, size_t bytes);
void combine_simd(const uint8_t* abstract, const uint8_t* mask, const uint8_t* detail, float amount,
                  uint8_t* out, size_t bytes);

} // namespace canopy::npr::blobs
