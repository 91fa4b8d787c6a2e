// npr/blobs/detail: the group's leaves drawn photoreal, with optional
// per-leaf silhouette edges (Dudley & Grimm §4.2.2, Fig. 3, Fig. 4g).
//
// The detail is what shows through the wash where the blend mask is dark.
// Silhouettes emphasise each leaf's outline: a covered pixel is on a
// silhouette when a 4-neighbour is empty or belongs to another leaf (by the
// triangle's mesh element), so edges are one pixel wide inside each leaf.
#pragma once

#include <vector>

#include "plant/mesher.hpp"
#include "raster/gbuffer.hpp"
#include "raster/image.hpp"

namespace canopy::npr::blobs {

// tone -1 = black, 0 = the average leaf colour, +1 = white, linear between.
glm::vec3 silhouette_colour(glm::vec3 leaf_average, float tone);

void draw_silhouettes(const raster::GBuffer& g, const std::vector<plant::MeshElement>& elements,
                      glm::vec3 colour, raster::ImageRGBA8& image);
// The same from a plane of prims alone (width x height, rows packed), as a
// render that keeps no G-buffer has them; `image` has that size.
void draw_silhouettes(const uint32_t* prim, int width, int height,
                      const std::vector<plant::MeshElement>& elements, glm::vec3 colour,
                      raster::ImageRGBA8& image);

} // namespace canopy::npr::blobs
