// gallery/figure: one finished figure of `canopy gallery`, the papers'
// figures as Canopy renders them (Dudley & Grimm's blobs, Akagi et al.'s
// colour regions), and the sink the figure makers hand each one to.
//
// The gallery module draws; it never touches the file system (only cli/ and
// io/ do). A figure maker renders one figure, hands it to the sink and
// drops it before drawing the next, so memory holds one figure's pixels at
// a time (at most a movie's frames: 96 of 256x256 RGBA, 24 MiB). The sink
// (cli/cmd_gallery.cpp) writes it as `name + ".png"` (a PNG, or an animated
// PNG for a movie) and keeps what its page needs.
//
// Promises: every figure's pixels, name and caption are the same on every
// machine and at any thread count (docs/determinism.md); only
// `render_seconds` varies. Thread safety: a Figure is a plain value.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/status.hpp"
#include "npr/animate/flicker.hpp"
#include "npr/animate/region_stability.hpp"
#include "raster/image.hpp"

namespace canopy::gallery {

enum class Paper {
    DudleyGrimm, // Dudley & Grimm, "Non-photorealistic rendering of algorithmically generated trees"
    Akagi,       // Akagi et al., "Controlling Color Regions of Leaves with Painting Techniques for
                 // Landscape Arts"
};

enum class FigureKind {
    Still, // one image
    Strip, // one image of frames side by side, about motion (Dudley & Grimm's Fig. 6)
    Movie, // the frames of an animation, shown as an animated PNG at `fps`
};

struct Figure {
    std::string name; // the file stem, unique in the gallery: "blobs_fig4_frame"
    Paper paper = Paper::DudleyGrimm;
    FigureKind kind = FigureKind::Still;
    std::string number;  // the paper's figure number as printed ("3", "10"); "" for the movies
    std::string caption; // for a movie, what tells it from its pair ("--coherence none")
    std::string group;   // movies: the row they are shown in ("Tree, turntable (96 frames at 24 fps)")
    // The canopy command line that draws the same pixels. A still of
    // panels (side_by_side) has one line per panel, each "(a) canopy ...".
    // A still made of a style's intermediate passes names the `--passes`
    // command whose files it shows, and how (after " # ").
    std::string command;
    std::vector<raster::ImageRGBA8> images; // one for a still or strip; a movie's frames in order
    // Files the command reads (a painting), written beside the figure
    // under these names (`canopy gallery` writes each name once).
    struct Input {
        std::string name;
        raster::ImageRGBA8 image;
    };
    std::vector<Input> inputs;
    int fps = 0; // movies: frames per second
    // Movies: the flicker figures `canopy animate --report` gives for the same frames.
    std::optional<npr::animate::FlickerSummary> flicker;
    // Wind movies of the region style: how still the colour regions stay
    // (npr/animate/region_stability.hpp), as the same report gives it.
    std::optional<npr::animate::RegionStabilitySummary> stability;
    double render_seconds = 0.0; // movies: time spent drawing the frames (for a progress line, not a page)
};

// Panels (a), (b), ... left to right on white, `gutter` pixels apart and
// around, tops aligned: one figure as the papers print theirs.
raster::ImageRGBA8 side_by_side(const std::vector<raster::ImageRGBA8>& panels, int gutter = 8);

// Takes a finished figure. An error stops the run that called it and is
// that run's result.
using FigureSink = std::function<Status(Figure&&)>;

} // namespace canopy::gallery
