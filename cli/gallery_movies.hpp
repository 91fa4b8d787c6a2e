// cli/gallery_movies: the gallery's moving pictures (Dudley & Grimm §5 and
// "the attached movie"): turntable and zoom shots of the default tree and
// the bush in the blob style, keyframed (paper A's coherence) and with
// `--coherence none`, as animated PNGs (io/apng.hpp), each with its flicker
// figures (npr/animate/flicker.hpp); and Fig. 6, the 9 frames of one depth
// cross-fade of the tree's turntable as a strip, over the same frames drawn
// without coherence.
//
// Every frame is drawn as `canopy animate` draws it (the same tree, framing,
// options and npr::animate::render_blob_frame), so a movie's frame k has the
// bytes of frame k of the command line in its caption.
#pragma once

#include <string>
#include <vector>

#include "core/status.hpp"
#include "npr/animate/flicker.hpp"
#include "raster/thread_pool.hpp"

namespace canopy::cli {

struct GalleryMovie {
    std::string file;    // an animated PNG in the gallery folder
    std::string command; // the `canopy animate` line that draws the same frames
    npr::animate::FlickerSummary flicker;
    int frames = 0;
    double seconds = 0.0; // rendering (PNG encoding apart); printed, not in the page, which stays
                          // the same bytes run to run
};

struct GalleryMovieRow {
    std::string title;        // e.g. "Tree, turntable (96 frames)"
    GalleryMovie keyed, none; // --coherence keyframes, none
};

struct GalleryMovies {
    std::vector<GalleryMovieRow> rows;
    std::string fig6_file, fig6_caption; // the Fig. 6 strip (empty when the shot has no cross-fade)
};

Result<GalleryMovies> write_gallery_movies(const std::string& dir, raster::ThreadPool& pool);

} // namespace canopy::cli
