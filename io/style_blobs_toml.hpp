// io/style_blobs_toml: the [blobs] table of a scene file, key for key the
// CLI's blob flags (underscores for dashes), into BlobOptions.
//
// A scene file is written by hand, so a typo must not pass silently: an
// unknown key or a value of the wrong type is an error naming the key and
// its line. Ranges are checked later by npr::blobs::validate_blob_options.
// Keys: control_points, shrink_step, spline_samples, gaussian_width,
// blob_height, blend_light = [x, y, z], blend_strength, blend_diffuse,
// blend_ambient, scene_light = [x, y, z], scene_ambient, outline_color =
// "#rrggbb", outline_mix, outline_width, outline_wide_width, outline_reference,
// outline_curve = "bspline" | "through-points", outline_fit = "leaves" | "paper",
// outline_direction = [x, y], silhouettes, silhouette_tone, detail,
// texture = "both" | "leaves" | "branches" | "none", texture_mapping =
// "leaf" | "face", structure_level, attach_branches, division_diameter.
#pragma once

#include <toml++/toml.h>

#include "core/status.hpp"
#include "npr/blobs/blob_options.hpp"

namespace canopy::io {

Status read_blob_options(const toml::table& blobs_table, npr::blobs::BlobOptions& options);

} // namespace canopy::io
