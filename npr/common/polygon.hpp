// npr/common/polygon: filling a closed 2D polygon into a pixel mask.
//
// Painterly styles clip images to hand-drawn-looking outlines; they need one
// fill rule that every pass agrees on, so a pixel is "inside" the same way
// for the billboard, the outline and the pass images. Rule: even-odd, tested
// at pixel centres (x + 0.5, y + 0.5), with half-open crossings, so a pixel
// is inside iff its centre is; computed in double, in a fixed order.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "raster/samples.hpp"

namespace canopy::npr {

// mask[y * width + x] = 1 inside, 0 outside. Points are in pixels (y down).
void fill_polygon(std::span<const glm::vec2> polygon, int width, int height, std::vector<uint8_t>& mask);

// The crossings fill_polygon gathers, kept by a caller filling many
// polygons so that a fill allocates nothing once they have grown.
struct PolygonScratch {
    std::vector<uint32_t> start, fill;
    std::vector<double> xs;
};
void fill_polygon(std::span<const glm::vec2> polygon, int width, int height, std::vector<uint8_t>& mask,
                  PolygonScratch& scratch);

// A multisampled fill: cover[i] = how many of the points `offsets` (each
// in 1/16 pixel from every pixel centre, raster/samples.hpp) lie inside,
// each by fill_polygon's rule (the polygon moved by minus the offset), so a
// pixel every point of which is inside has cover == offsets.size().
// `moved` is working storage (its capacity kept).
void fill_polygon_samples(std::span<const glm::vec2> polygon, int width, int height,
                          std::span<const raster::SampleOffset> offsets, std::vector<uint8_t>& cover,
                          std::vector<glm::vec2>& moved, PolygonScratch& scratch);

// Twice the signed area, positive when the points turn counter-clockwise as
// seen on the (y-down) screen.
double signed_area2(std::span<const glm::vec2> polygon);

} // namespace canopy::npr
