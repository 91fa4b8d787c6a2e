// npr/animate/flicker: how much a run flickers, measured with the motion we
// know (the shot's cameras), frame pair by frame pair.
//
// - Outline jitter (px/frame^2): the mean over groups, control points and
//   frames f (with f-1 and f-2 rendered, the group on screen in all three)
//   of |p(f) - 2 p(f-1) + p(f-2)|, the second difference of each control
//   point's screen position. A smooth path scores near 0; a point that
//   jumps scores its jump.
// - Popping (px/frame): each pixel of frame f is reprojected into frame f-1
//   through the two cameras, at the depth of what owns it (a blob's centre,
//   the structure's pixel, or the target's depth for background), and its
//   owners compared: 1/2 sum over owners of the share gained (over the most
//   it had within one pixel of the reprojected position before) squared and
//   the share lost (below the most it has within one pixel now) squared, so
//   an edge that the motion carries across the pixel grid is not counted. A
//   hard change of owner counts one pixel; the same change spread over n
//   frames (a cross-fade) counts 1/n^2 per frame, so popping falls as fades
//   lengthen, while motion the cameras explain counts 0. Popping sums the
//   pixels where two of the blobs involved swapped their painter's order,
//   or one appeared or vanished (changes between blobs that kept their
//   order are occlusion by motion); owner change sums every pixel (also
//   outlines moving over each other, the background or the trunk).
// - Luminance change: the mean |Y(f) - Y(f-1)| over reprojected pixels, Y
//   the Rec. 709 luma of the 8-bit values over 255 (motion-compensated).
// Only consecutive frames count; metrics are for reports, not the image path.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include <glm/glm.hpp>

#include "npr/blobs/composite.hpp"
#include "raster/camera.hpp"
#include "raster/image.hpp"

namespace canopy::npr::animate {

struct FrameObservation {
    int frame = 0;
    raster::Camera camera;
    glm::vec3 target{0.0f}; // the shot's target (depth of the background)
    const raster::ImageRGBA8* image = nullptr;
    const blobs::CompositeTrace* trace = nullptr;      // nullptr: no popping or luminance for this frame
    std::map<uint32_t, std::vector<glm::vec2>> points; // control points by group id
    std::map<uint32_t, int> rank;                      // painter's position by group id (drawn first = 0)
};

struct PairFlicker {
    int frame = 0;             // the later frame of the pair
    double popping = 0.0;      // pixels, blob to blob
    double owner_change = 0.0; // pixels, any owner
    double luminance = 0.0;    // mean |dY|
};

struct FlickerMeter {
    // The last two observations (what later frames compare against).
    struct Kept {
        int frame = -2;
        raster::Camera camera;
        raster::ImageRGBA8 image;
        blobs::CompositeTrace trace;
        bool has_trace = false;
        std::map<uint32_t, std::vector<glm::vec2>> points;
        std::map<uint32_t, int> rank;
    };
    Kept prev, prev2;
    double jitter_sum = 0.0;
    long long jitter_samples = 0;
    std::vector<PairFlicker> pairs;
};

void observe(FlickerMeter& meter, const FrameObservation& obs);

struct FlickerSummary {
    double jitter = 0.0;       // px/frame^2, mean
    double popping = 0.0;      // px per frame pair, mean (blob to blob)
    double owner_change = 0.0; // px per frame pair, mean (any owner)
    double luminance = 0.0;    // mean |dY| per pixel, mean over pairs
    long long jitter_samples = 0;
    int pairs = 0;
};

FlickerSummary summarize(const FlickerMeter& meter);

} // namespace canopy::npr::animate
