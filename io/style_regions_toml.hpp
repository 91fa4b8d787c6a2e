// io/style_regions_toml: the [regions] table of a scene file into
// RegionOptions, so a painter's full recipe (every layer's colour, SLF
// weights and contrast) can live in a file rather than a long command line.
//
// A scene file is written by hand, so a typo must not pass silently: an
// unknown key or a value of the wrong type is an error naming the key and
// its line. Ranges are checked later by npr::regions::validate_region_options.
// Keys (all optional):
//   preset = "paper" | "oil" | "watercolor"   applied first, wherever it is
//   light_latitude, light_longitude = degrees; world_light = true | false
//   facing_rate = [0, 1]
//   branches = "palette" | "photoreal" | "hidden"
//   branch_color = "#rrggbb"; branch_shade = [0, 1]
//   base_color = "#rrggbb"
//   background_x, background_y = integers (the tree frame's top-left corner
//       in the painting; the painting itself is read by the caller)
//   [[regions.layers]]   when present, the layers replace the preset's, in
//       file order; per layer: name = "...", color = "#rrggbb",
//       diffuse / spherical / centre / age / view = [W1, W2, W3, W4]
//       (unset = zero), contrast = [min, max], opacity = [0, 1].
#pragma once

#include <string>

#include <toml++/toml.h>

#include "core/status.hpp"
#include "npr/regions/region_options.hpp"

namespace canopy::io {

Status read_region_options(const toml::table& regions, npr::regions::RegionOptions& out);

// A --regions-file: a TOML file with a [regions] table, read through
// io/files.hpp (a regular text file of at most limits::kMaxSceneBytes).
Status read_region_file(const std::string& path, npr::regions::RegionOptions& out);

} // namespace canopy::io
