// plant/bark_leaf_textures: the default bark and leaf textures, made in code.
//
// A tree must render with no image files at hand, and the same on every
// machine, so the textures are computed from a seed with integer hashing and
// plain + - * / (no libm, no std distributions): same seed, same bytes.
// Bark: grey-brown, with vertical ridges and furrows (u runs around the
// branch, v along it). Leaf: a blade mapped with u across and v along the
// leaf (base at v = 0, as the mesher's per-leaf uvs are), darker midrib and
// side veins, lighter toward the edges; opaque everywhere (the mesh gives the
// outline).
#pragma once

#include <cstdint>

#include "core/status.hpp"
#include "raster/mesh.hpp"

namespace canopy::plant {

// size: edge in texels, 4..limits::kMaxTextureSize.
Result<raster::Texture> make_bark_texture(int size, uint64_t seed);
Result<raster::Texture> make_leaf_texture(int size, uint64_t seed);

// Mean colour of a texture, in [0,1] (the blob paper's "average leaf colour"),
// weighted by alpha (transparent texels of a leaf card are not leaf).
glm::vec3 average_colour(const raster::Texture& texture);

} // namespace canopy::plant
