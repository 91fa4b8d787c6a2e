// gallery/gallery: every figure of `canopy gallery` in page order, Dudley &
// Grimm's stills (gallery/blob_figures.hpp), their movies and Fig. 6
// (gallery/movies.hpp), then Akagi et al.'s stills
// (gallery/region_figures.hpp), each handed to the sink as it is finished
// (gallery/figure.hpp). The wind movies, which lie over a painting the
// gallery writes beside them, are gallery/wind_movies.hpp.
//
//     canopy::raster::ThreadPool pool(0);
//     Status s = canopy::gallery::all_figures(pool, [](canopy::gallery::Figure&& f) -> Status {
//         // f.name, f.caption, f.images ...: write it, show it, or hash it
//         return {};
//     });
//
// Promises: the same figures, names and pixels on every machine and at any
// thread count; no file is read (the trees are built-in presets) or
// written. An error (from drawing or from the sink) stops the run and is
// returned; nothing is thrown. Thread safety: no global state; `pool`
// serves this call alone while it runs, and the sink is called on the
// calling thread, one figure at a time.
#pragma once

#include "core/status.hpp"
#include "gallery/figure.hpp"
#include "raster/thread_pool.hpp"

namespace canopy::gallery {

Status all_figures(raster::ThreadPool& pool, const FigureSink& sink);

} // namespace canopy::gallery
