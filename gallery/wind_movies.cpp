// The gallery's wind movies (gallery/wind_movies.hpp), drawn through the
// library's animation as `canopy animate` draws them.
#include "gallery/wind_movies.hpp"

#include <chrono>
#include <memory>
#include <string>

#include "gallery/landscape.hpp"
#include "gallery/no_throw.hpp"
#include "npr/animate/flicker.hpp"
#include "npr/animate/region_stability.hpp"
#include "npr/regions/palette.hpp"
#include "scene/animate.hpp"

namespace canopy::gallery {
namespace {

namespace anim = npr::animate;

constexpr int kFrames = 72; // 3 s at 24 fps: a few gusts
constexpr double kFps = 24.0;
constexpr int kSize = 256;
constexpr double kAzimuth = 20.0; // a still camera: only the wind moves

struct Spec {
    const char* name;
    const char* caption;
    const char* flags; // after the common part of the command
    bool regions;
    double wind;
    bool slf_rest_pose;
};

Status draw_wind_movies(raster::ThreadPool& pool, const FigureSink& sink) {
    const std::string common = "--size " + std::to_string(kSize) + "x" + std::to_string(kSize) +
                               " --frame-count " + std::to_string(kFrames) + " --azimuth 20 --azimuth-to 20";
    const std::string painted =
        " --style regions --regions-preset paper --painting landscape.png --tree-y 0.5 --wind-strength 1";
    const Spec specs[] = {
        {"regions_wind_rest", "Fig. 1's tree over a painting, in a moderate wind: SLFs on the rest pose",
         " --wind-slf-pose rest", true, 1.0, true},
        {"regions_wind_current", "The same, SLFs on each frame's own pose", " --wind-slf-pose current", true,
         1.0, false},
        {"blobs_wind_bush", "The bush in the blob style, in a fresh wind (keyframes every 8)", "", false, 1.5,
         true},
    };
    const auto painting = std::make_shared<const raster::ImageRGBA8>(
        paint_landscape(kWindPaintingWidth, kWindPaintingHeight, Landscape::Day));
    for (const Spec& sp : specs) {
        scene::Scene s;
        s.width = s.height = kSize;
        s.camera.azimuth = kAzimuth;
        if (sp.regions) {
            s.style = scene::Style::Regions;
            auto paper = npr::regions::region_preset("paper");
            if (!paper) return paper.error();
            s.regions.options = std::move(*paper);
            s.regions.painting_image = painting;
            s.regions.tree_y = 0.5;
        } else {
            s.style = scene::Style::Blobs;
            s.tree.preset = "bush";
        }
        auto loaded = scene::load_scene(s);
        if (!loaded) return loaded.error();
        scene::AnimSpec spec;
        spec.shot = scene::turntable(s, **loaded, kFrames, kFps);
        spec.shot.path.to = spec.shot.path.from;
        spec.shot.path.to.azimuth = kAzimuth;
        spec.wind.strength = sp.wind;
        spec.slf_rest_pose = sp.slf_rest_pose;
        spec.trace = true;
        const anim::Framing framing = scene::shot_framing(spec.shot, **loaded);
        scene::AnimateOptions ao;
        ao.pool = &pool;
        auto renderer = scene::animate(s, **loaded, spec, ao);
        if (!renderer) return renderer.error();

        Figure fig;
        fig.name = sp.name;
        fig.paper = Paper::Akagi;
        fig.kind = FigureKind::Movie;
        fig.caption = sp.caption;
        fig.group = "Wind";
        fig.command =
            "canopy animate " +
            (sp.regions ? common + painted
                        : "--preset bush --style blobs " + std::string("--wind-strength 1.5 ") + common) +
            sp.flags;
        fig.fps = int(kFps);
        anim::FlickerMeter meter;
        anim::RegionStabilityMeter stability;
        const auto t0 = std::chrono::steady_clock::now();
        for (int f = 0; f < kFrames; ++f) {
            auto fr = (*renderer)(f);
            if (!fr) return fr.error();
            scene::observe_frame(*fr, f, framing, meter, stability);
            fig.images.push_back(std::move(fr->image));
        }
        fig.render_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (sp.regions)
            fig.stability = anim::summarize(stability);
        else
            fig.flicker = anim::summarize(meter);
        if (Status st = sink(std::move(fig)); !st) return st;
    }
    return {};
}

} // namespace

Status wind_movies(raster::ThreadPool& pool, const FigureSink& sink) {
    return detail::no_throw("the gallery's wind movies", [&] { return draw_wind_movies(pool, sink); });
}

} // namespace canopy::gallery
