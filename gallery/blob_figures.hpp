// gallery/blob_figures: Dudley & Grimm's figures as stills (Fig. 3, 4 and
// its stages a-h, 7, 8, 9, 10): the built-in broadleaf and bush presets in
// the blob style at 512x512, so a reader can hold Canopy's output against
// the paper's. Every frame is drawn by scene::render, as `canopy render`
// draws the command line the figure carries; a figure printed as panels is
// one image of them side by side, a command per panel. The movies and
// Fig. 6 are gallery/movies.hpp.
//
// Promises: the figures come to the sink one at a time in paper order, each
// named blobs_fig<N>..., with the same pixels on every machine and at any
// thread count; no file is read or written. An error (from drawing or from
// the sink) stops the run and is returned; nothing is thrown. Thread
// safety: no global state; `pool` serves this call alone while it runs, and
// the sink is called on the calling thread.
#pragma once

#include "core/status.hpp"
#include "gallery/figure.hpp"
#include "raster/thread_pool.hpp"

namespace canopy::gallery {

Status blob_figures(raster::ThreadPool& pool, const FigureSink& sink);

} // namespace canopy::gallery
