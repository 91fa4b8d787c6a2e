// canopy gallery DIR: the papers' figures that a renderer can show, as PNGs
// with an index.html that puts them side by side with their captions.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "gallery/figure.hpp"
#include "gallery/gallery.hpp"
#include "gallery/landscape.hpp"
#include "gallery/wind_movies.hpp"
#include "io/apng.hpp"
#include "io/files.hpp"
#include "io/image_io.hpp"
#include "raster/limits.hpp"

namespace canopy::cli {

namespace {

std::string html_escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

std::string number(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

using gallery::Figure;
using gallery::FigureKind;

std::string file_of(const Figure& f) {
    return f.name + ".png";
}

// One movie with its flicker figures (npr/animate/flicker.hpp, as
// `canopy animate --report` writes them); its caption is what tells it from
// its pair.
std::string movie_html(const Figure& m) {
    const npr::animate::FlickerSummary f = m.flicker.value_or(npr::animate::FlickerSummary{});
    const std::string file = file_of(m);
    return "<figure><a href=\"" + html_escape(file) + "\"><img src=\"" + html_escape(file) + "\" alt=\"" +
           html_escape(m.caption) + "\"></a><figcaption><b>" + html_escape(m.caption) + "</b><br><code>" +
           html_escape(m.command) + "</code><table>" + "<tr><td>outline jitter</td><td>" +
           number("%.4f", f.jitter) + " px/frame&sup2;</td></tr><tr><td>popping</td><td>" +
           number("%.2f", f.popping) + " px/frame</td></tr><tr><td>owner change</td><td>" +
           number("%.1f", f.owner_change) + " px/frame</td></tr><tr><td>luminance change</td><td>" +
           number("%.5f", f.luminance) + "</td></tr></table></figcaption></figure>\n";
}

// Dudley & Grimm's movies, a row per group in the order they came (the
// Fig. 6 strip is with the stills, in paper order).
std::string movies_html(const std::vector<Figure>& figures) {
    std::string h =
        "<h2>Animation</h2>\n<p>Dudley &amp; Grimm &sect;5 and the paper's attached movie: a blob "
        "frame every 8 frames, control points, centres and depth on a cubic B-spline over the "
        "keyframes, depth swaps cross-faded (Fig. 6), the detail drawn fresh every frame; beside "
        "each, the same shot with <code>--coherence none</code> (every frame shrink-wrapped and "
        "sorted afresh). Animated PNGs; the flicker figures are measured with the known camera "
        "motion (docs/animation.md): outline jitter is the mean second difference of the control "
        "points, popping the pixels whose blob changes against the reprojected previous frame "
        "where two blobs swapped order or one appeared, per frame pair.</p>\n";
    const std::string* group = nullptr;
    for (const Figure& f : figures) {
        if (f.paper != gallery::Paper::DudleyGrimm || f.kind != FigureKind::Movie) continue;
        if (!group || *group != f.group) {
            if (group) h += "</section>\n";
            group = &f.group;
            h += "<h3>" + html_escape(f.group) + "</h3>\n<section>\n";
        }
        h += movie_html(f);
    }
    if (group) h += "</section>\n";
    return h;
}

// What `canopy animate --report` measures of a wind movie, as the page shows it.
std::vector<std::pair<std::string, std::string>> wind_figures(const Figure& m) {
    if (m.stability) {
        const auto& r = *m.stability;
        return {
            {"leaves changing layer per frame", number("%.3f %%", 100.0 * r.leaves_changing) +
                                                    " (worst pair " +
                                                    number("%.3f %%", 100.0 * r.leaves_changing_max) + ")"},
            {"foliage pixels changing colour per frame",
             number("%.3f %%", 100.0 * r.pixels_changing) + " (worst pair " +
                 number("%.3f %%", 100.0 * r.pixels_changing_max) + ")"},
        };
    }
    const npr::animate::FlickerSummary f = m.flicker.value_or(npr::animate::FlickerSummary{});
    return {
        {"outline jitter", number("%.4f px/frame&sup2;", f.jitter)},
        {"popping", number("%.2f px/frame", f.popping)},
        {"owner change", number("%.1f px/frame", f.owner_change)},
    };
}

// The wind movies (gallery/wind_movies.hpp) with the figures their reports give.
std::string wind_html(const std::vector<Figure>& wind) {
    std::string h =
        "<h2>Wind</h2>\n<p>Akagi et al.'s landscape art for animation: the tree sways in a hierarchical "
        "wind (each branch bends about its joint, thin twigs most, leaves flutter; plant/wind.hpp). "
        "With the shading layer functions evaluated on the rest pose, every leaf keeps its colour "
        "region while it moves; on the current pose, the light follows the sway. Beside each, what "
        "<code>canopy animate --report</code> measures over the shot (docs/animation.md).</p>\n<section>\n";
    for (const Figure& m : wind) {
        const std::string file = file_of(m);
        h += "<figure><a href=\"" + html_escape(file) + "\"><img src=\"" + html_escape(file) + "\" alt=\"" +
             html_escape(m.caption) + "\"></a><figcaption><b>" + html_escape(m.caption) + "</b><br><code>" +
             html_escape(m.command) + "</code><table>";
        for (const auto& [name, value] : wind_figures(m))
            h += "<tr><td>" + html_escape(name) + "</td><td>" + value + "</td></tr>";
        h += "</table></figcaption></figure>\n";
    }
    return h + "</section>\n";
}

// The paper's figure number as a number ("10" after "9"); a still that is
// no figure of the paper (no number) after the paper's.
int figure_order(const Figure& f) {
    return f.number.empty() ? 1 << 20 : std::atoi(f.number.c_str());
}

std::string index_html(const std::vector<Figure>& figures, const std::vector<Figure>& wind) {
    std::string h = "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
                    "<title>Canopy gallery</title>\n<style>\n"
                    "body{font-family:sans-serif;margin:2em;background:#f4f4f0;color:#222}\n"
                    "section{display:flex;flex-wrap:wrap;gap:1.5em}\n"
                    "figure{margin:0;width:min-content;min-width:256px}\n"
                    "img{display:block;background:#fff;border:1px solid #ccc}\n"
                    "figure.wide{width:auto;max-width:100%}figure.wide img{max-width:100%;height:auto}\n"
                    "figcaption{font-size:0.9em;margin-top:0.4em}\n"
                    "figcaption code{display:block;white-space:pre-wrap;overflow-wrap:anywhere;"
                    "margin-top:0.3em;color:#445}\n</style></head><body>\n"
                    "<h1>Canopy gallery</h1>\n<p>The papers' figures as Canopy renders them. Every image is "
                    "deterministic: the same bytes on every machine.</p>\n";
    // One paper's stills and strips in the paper's order (by figure number;
    // a figure's images in the order they came), each image at its own size
    // with its caption and the command that makes it.
    auto section = [&](const char* title, const char* citation, gallery::Paper paper) {
        h += std::string("<h2>") + title + "</h2>\n<p>" + citation + "</p>\n<section>\n";
        std::vector<const Figure*> in;
        for (const Figure& f : figures)
            if (f.paper == paper && f.kind != FigureKind::Movie) in.push_back(&f);
        std::stable_sort(in.begin(), in.end(), [](const Figure* a, const Figure* b) {
            return figure_order(*a) < figure_order(*b);
        });
        for (const Figure* f : in) {
            const std::string file = file_of(*f);
            const bool wide = f->kind == FigureKind::Strip || f->command.rfind("(a) ", 0) == 0;
            h += std::string("<figure") + (wide ? " class=\"wide\"" : "") + "><a href=\"" +
                 html_escape(file) + "\"><img src=\"" + html_escape(file) + "\" alt=\"" +
                 html_escape(f->caption) + "\"></a><figcaption>" + html_escape(f->caption) + "<code>" +
                 html_escape(f->command) + "</code></figcaption></figure>\n";
        }
        h += "</section>\n";
    };
    section("Blobs",
            "Dudley &amp; Grimm, <i>Non-photorealistic rendering of algorithmically generated trees</i>.",
            gallery::Paper::DudleyGrimm);
    h += movies_html(figures);
    section("Colour regions",
            "Akagi et al., <i>Controlling Color Regions of Leaves with Painting Techniques for Landscape "
            "Arts</i>.",
            gallery::Paper::Akagi);
    h += wind_html(wind);
    h += "</body></html>\n";
    return h;
}

// Writes each figure the gallery module hands over as DIR/NAME.png (an
// animated PNG for a movie) and keeps it, without its pixels, for the page.
struct FigureWriter {
    std::string dir;
    std::vector<Figure> kept;
    int stills = 0, movie_frames = 0; // stills counts strips too
    size_t movies = 0;
    double movie_seconds = 0.0;
    std::vector<size_t> frames;      // per kept figure, its images
    std::vector<std::string> inputs; // the input files written

    Status operator()(Figure&& f) {
        if (f.images.empty())
            return make_error(ErrorKind::Internal, "gallery: figure " + f.name + " has no image");
        for (const Figure::Input& in : f.inputs)
            if (std::find(inputs.begin(), inputs.end(), in.name) == inputs.end()) {
                if (Status s = io::write_png(dir + "/" + in.name, in.image); !s) return s;
                inputs.push_back(in.name);
            }
        f.inputs = {};
        const std::string path = dir + "/" + f.name + ".png";
        if (f.kind == FigureKind::Movie) {
            io::ApngEncoder enc({1, f.fps, 0});
            for (const raster::ImageRGBA8& frame : f.images)
                if (Status s = enc.add(frame); !s) return s;
            auto bytes = enc.finish();
            if (!bytes) return bytes.error();
            if (Status s = io::write_file_atomic(path, *bytes); !s) return s;
            ++movies;
            movie_frames += int(f.images.size());
            movie_seconds += f.render_seconds;
        } else {
            if (Status s = io::write_png(path, f.images.front()); !s) return s;
            ++stills;
        }
        frames.push_back(f.images.size());
        f.images = {}; // the page needs the rest
        kept.push_back(std::move(f));
        return {};
    }
};

struct GalleryArgs {
    std::string dir = "gallery";
    int threads = 0;
    bool quiet = false;
};

int run_gallery(const GalleryArgs& a) {
    std::error_code ec;
    std::filesystem::create_directories(a.dir, ec);
    if (ec) return report(make_error(ErrorKind::Io, "cannot create the folder: " + ec.message(), a.dir));
    raster::ThreadPool pool(a.threads);
    FigureWriter writer;
    writer.dir = a.dir;
    const gallery::FigureSink sink = [&writer](Figure&& f) { return writer(std::move(f)); };
    if (Status s = gallery::all_figures(pool, sink); !s) return report(s.error());
    // The wind movies lie over the painted landscape, written beside them
    // (their commands name it).
    if (Status s =
            io::write_png(a.dir + "/landscape.png",
                          gallery::paint_landscape(gallery::kWindPaintingWidth, gallery::kWindPaintingHeight,
                                                   gallery::Landscape::Day));
        !s)
        return report(s.error());
    FigureWriter wind;
    wind.dir = a.dir;
    const gallery::FigureSink wind_sink = [&wind](Figure&& f) { return wind(std::move(f)); };
    if (Status s = gallery::wind_movies(pool, wind_sink); !s) return report(s.error());
    if (Status s = io::write_file_atomic(a.dir + "/index.html", index_html(writer.kept, wind.kept)); !s)
        return report(s.error());
    if (a.quiet) return kExitOk;
    std::printf("wrote %d images, %zu movies and %s/index.html\n", writer.stills, writer.movies + wind.movies,
                a.dir.c_str());
    std::printf("movies: %d frames rendered in %.1f s (%.1f frames/s, encoding apart)\n", writer.movie_frames,
                writer.movie_seconds,
                writer.movie_seconds > 0 ? writer.movie_frames / writer.movie_seconds : 0.0);
    for (size_t k = 0; k < wind.kept.size(); ++k)
        std::printf("wind: %s, %zu frames in %.1f s\n", file_of(wind.kept[k]).c_str(), wind.frames[k],
                    wind.kept[k].render_seconds);
    return kExitOk;
}

} // namespace

Runner add_gallery(CLI::App& app) {
    auto a = std::make_shared<GalleryArgs>();
    CLI::App* sub = app.add_subcommand("gallery", "Render the papers' figures into DIR with an index.html");
    sub->add_option("dir,-o,--output", a->dir, "Output folder (created if missing)")->capture_default_str();
    sub->add_flag("--quiet,-q", a->quiet, "No summary lines on standard output");
    sub->add_option("--threads", a->threads, "Worker threads; 0 = one per core")
        ->check(CLI::Range(0, raster::limits::kMaxThreads))
        ->capture_default_str();
    return [a] { return run_gallery(*a); };
}

} // namespace canopy::cli
