// gallery/wind_movies: the gallery's trees in the wind (Akagi et al.:
// landscape art "having a swaying motion in the wind", plant/wind.hpp): the
// colour-region tree over the painted landscape (gallery/landscape.hpp) with
// its shading layer functions on the rest pose and on each frame's own, and
// the bush in the blob style, each 72 frames at 256x256 and 24 fps.
//
// Each movie is drawn by scene::animate (scene/animate.hpp) from the Scene
// and shot its Figure::command describes, so frame k has the bytes of frame
// k of that `canopy animate` line (with the landscape written to
// landscape.png beside it). Each comes with what `canopy animate --report`
// measures for it: region stability (npr/animate/region_stability.hpp) for
// the region style, flicker (npr/animate/flicker.hpp) for the blobs.
//
// Promises: to the sink, in order, regions_wind_rest, regions_wind_current
// and blobs_wind_bush (FigureKind::Movie, Paper::Akagi, group "Wind"); the
// same pixels and figures on every machine and at any thread count; no
// file is read or written. An error (from drawing or from the sink) stops
// the run and is returned; nothing is thrown. Thread safety: no global
// state; `pool` serves this call alone while it runs, and the sink is called
// on the calling thread.
#pragma once

#include "core/status.hpp"
#include "gallery/figure.hpp"
#include "raster/thread_pool.hpp"

namespace canopy::gallery {

// The painting the region movies lie over (the gallery writes it as
// landscape.png): gallery::paint_landscape at this size, by day.
inline constexpr int kWindPaintingWidth = 336, kWindPaintingHeight = 256;

Status wind_movies(raster::ThreadPool& pool, const FigureSink& sink);

} // namespace canopy::gallery
