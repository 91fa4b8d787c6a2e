// gallery/region_figures: Akagi et al.'s figures re-rendered (Fig. 1, 3-4,
// 5, 6, 7, 9, 10-11): the built-in default tree and bush in the colour-region
// style at 512x512, Fig. 1 over landscapes Canopy paints itself
// (gallery/landscape.hpp), so a reader can hold Canopy's output against the
// paper's. The style itself is npr/regions; its flags are cli/style_regions.cpp.
//
// Each figure is framed as `canopy render` frames the tree and carries the
// command line that draws its pixels (Figure::command; the few made here
// alone say how), with the paintings that command reads (Figure::inputs).
//
// Promises: the figures come to the sink one at a time, each named
// regions_fig<N>..., with the same pixels on every machine and at any
// thread count; no file is read or written. An error (from drawing or from
// the sink) stops the run and is returned; nothing is thrown. Thread
// safety: no global state; `pool` serves this call alone while it runs, and
// the sink is called on the calling thread.
#pragma once

#include "core/status.hpp"
#include "gallery/figure.hpp"
#include "raster/thread_pool.hpp"

namespace canopy::gallery {

Status region_figures(raster::ThreadPool& pool, const FigureSink& sink);

} // namespace canopy::gallery
