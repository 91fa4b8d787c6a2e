// gallery/movies: the gallery's moving pictures (Dudley & Grimm §5 and "the
// attached movie"): turntable and zoom shots of the built-in broadleaf and
// bush presets in the blob style at 256x256, keyframed (paper A's
// coherence) and with `--coherence none`, each with its flicker figures
// (npr/animate/flicker.hpp); and Fig. 6, the 9 frames of one depth
// cross-fade of the tree's turntable as a strip, over the same frames drawn
// without coherence.
//
// Every frame is drawn as `canopy animate` draws it (the same tree, framing,
// options and npr::animate::render_blob_frame), so a movie's frame k has the
// bytes of frame k of the command line in its Figure::command.
//
// Promises: to the sink, in order, per tree: for each shot (turntable, zoom)
// the keyframed movie then its `--coherence none` pair (FigureKind::Movie,
// named blobs_movie_<preset>_<shot>_<keyframes|none>, the same `group`), and
// after the tree's shots its Fig. 6 strip (FigureKind::Strip,
// blobs_fig6_depth_blend; the broadleaf only, and only when its slow
// turntable has a cross-fade). The same pixels on every machine and at any
// thread count; no file is read or written. An error (from drawing or from
// the sink) stops the run and is returned; nothing is thrown. Thread
// safety: no global state; `pool` serves this call alone while it runs, and
// the sink is called on the calling thread.
#pragma once

#include "core/status.hpp"
#include "gallery/figure.hpp"
#include "raster/thread_pool.hpp"

namespace canopy::gallery {

Status blob_movies(raster::ThreadPool& pool, const FigureSink& sink);

} // namespace canopy::gallery
