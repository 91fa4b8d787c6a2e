// npr/blobs/billboard: one blob's finished image, clipped to its outline
// (Dudley & Grimm §4.2.2, Fig. 4h), with the depth it is sorted by.
//
// Inside the outline polygon: the mixed wash/detail colour, with the outline
// ink over it; outside: only the outline's soft one-pixel fringe. So the
// billboard's alpha is 255 inside and the fringe's coverage outside.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "raster/image.hpp"
#include "raster/rasterizer.hpp"

namespace canopy::npr::blobs {

struct Billboard {
    uint32_t id = 0;           // the group's id
    raster::Rect region;       // where the image sits in the frame
    float depth = 1.0f;        // window depth: the minimum over the group's leaves
    float centre_depth = 1.0f; // window depth of the group's centre (how the blob moves, for metrics)
    raster::ImageRGBA8 image;
    // Optional, per image row: the pixels [span_begin, span_end) hold every
    // pixel of the row with alpha > 0 (empty = look at whole rows). Set by
    // set_spans; composite skips the rest.
    std::vector<int32_t> span_begin, span_end;
    // Cross-fades (animation, blob_shape.hpp BlobFade): where billboard
    // `under` (an index into the composited billboards) covers a pixel, this
    // one's alpha is scaled by 1 - alpha_under * (1 - s). Empty = none.
    struct FadeUnder {
        uint32_t under = 0;
        float s = 1.0f;
    };
    std::vector<FadeUnder> fade_under;
};

// Sets the billboard's row spans from its image's alpha.
void set_spans(Billboard& b);

// combined: wash/detail mix (region size); inside: fill_polygon mask; ink:
// outline_ink; ink_colour: the outline's colour. With span_begin/span_end,
// also the row spans of the pixels drawn (as set_spans would find them, or
// wider). With `crop`, `out` holds only the box of the pixels drawn, which
// *crop is set to (in the images' pixels; width 0 = none drawn), and the
// spans are relative to it: a blob's outline keeps well inside the group's
// region, so its box is about 40 % of the region's pixels. The storage of
// `out` and the spans is reused.
// With `cover` (a multisampled frame: per pixel, how many of `samples`
// samples the polygon covers), a pixel all of whose samples are inside is
// as `inside` says, one none of whose are is outside, and a partly covered
// one is the ink over the mix at coverage cover / samples.
void clip_to_outline(const raster::ImageRGBA8& combined, const std::vector<uint8_t>& inside,
                     const std::vector<float>& ink, glm::vec3 ink_colour, raster::ImageRGBA8& out,
                     std::vector<int32_t>* span_begin = nullptr, std::vector<int32_t>* span_end = nullptr,
                     raster::Rect* crop = nullptr, const std::vector<uint8_t>* cover = nullptr,
                     int samples = 1);

} // namespace canopy::npr::blobs
