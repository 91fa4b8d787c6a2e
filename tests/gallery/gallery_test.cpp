// gallery: the figure makers hand finished figures to a sink, in page order,
// with the pixels `canopy gallery` writes (the hashes are `canopy hash` of
// what the `canopy render` or `canopy animate` line a figure names draws;
// commands_test.cpp runs every still's), and an error from the sink stops
// the run and comes back as its result.
#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>
#include <vector>

#include "core/hash.hpp"
#include "gallery/blob_figures.hpp"
#include "gallery/figure.hpp"
#include "gallery/landscape.hpp"
#include "gallery/movies.hpp"
#include "gallery/region_figures.hpp"
#include "gallery/wind_movies.hpp"
#include "io/manifest.hpp"
#include "raster/thread_pool.hpp"

using namespace canopy;

namespace {

struct Seen {
    std::string name;
    gallery::FigureKind kind;
    std::string number;
    std::vector<std::string> hashes; // pixel hash per image
};

// A sink that keeps what it saw and refuses the figure after the first `keep`.
struct Collector {
    size_t keep;
    std::vector<Seen> seen;
    size_t calls = 0;

    Status operator()(gallery::Figure&& f) {
        ++calls;
        if (seen.size() == keep) return make_error(ErrorKind::Io, "disk full", "test sink");
        Seen s{f.name, f.kind, f.number, {}};
        for (const raster::ImageRGBA8& img : f.images) s.hashes.push_back(hex64(io::pixel_hash(img)));
        seen.push_back(std::move(s));
        return {};
    }
};

gallery::FigureSink sink_of(Collector& c) {
    return [&c](gallery::Figure&& f) { return c(std::move(f)); };
}

} // namespace

TEST_CASE("the blob stills come in page order with main's pixels, and the sink's error stops the run") {
    raster::ThreadPool pool(2);
    Collector c{2, {}};
    const Status s = gallery::blob_figures(pool, sink_of(c));
    REQUIRE_FALSE(s);
    CHECK(s.error().kind == ErrorKind::Io);
    CHECK(s.error().to_string().find("disk full") != std::string::npos);
    CHECK(c.calls == 3); // the third figure was refused and nothing came after it
    REQUIRE(c.seen.size() == 2);
    CHECK(c.seen[0].name == "blobs_fig3");
    CHECK(c.seen[1].name == "blobs_fig4_frame");
    CHECK(c.seen[0].number == "3");
    CHECK(c.seen[1].number == "4");
    for (const Seen& f : c.seen) {
        CHECK(f.kind == gallery::FigureKind::Still);
        REQUIRE(f.hashes.size() == 1);
    }
    // Fig. 3's three panels; Fig. 4's frame is `canopy render --style blobs --size 512x512`'s.
    CHECK(c.seen[0].hashes[0] == "021b8d8a71f6d0b4");
    CHECK(c.seen[1].hashes[0] == "be498ec4e4b183a5");
}

TEST_CASE("the first colour-region still is Fig. 1's left tree over its painted landscape") {
    raster::ThreadPool pool(2);
    Collector c{1, {}};
    const Status s = gallery::region_figures(pool, sink_of(c));
    REQUIRE_FALSE(s);
    CHECK(s.error().to_string().find("disk full") != std::string::npos);
    CHECK(c.calls == 2);
    REQUIRE(c.seen.size() == 1);
    CHECK(c.seen[0].name == "regions_fig1_left");
    CHECK(c.seen[0].number == "1");
    REQUIRE(c.seen[0].hashes.size() == 1);
    CHECK(c.seen[0].hashes[0] == "639a0211f5cfeaea"); // as its command draws it (commands_test.cpp)
}

TEST_CASE("a movie figure is the frames of the canopy animate line it names") {
    raster::ThreadPool pool(2);
    Collector c{1, {}};
    std::string command, caption;
    int fps = 0;
    bool has_flicker = false;
    const Status s = gallery::blob_movies(pool, [&](gallery::Figure&& f) {
        if (c.seen.empty()) {
            command = f.command;
            caption = f.caption;
            fps = f.fps;
            has_flicker = f.flicker.has_value();
        }
        return c(std::move(f));
    });
    REQUIRE_FALSE(s);
    CHECK(c.calls == 2);
    REQUIRE(c.seen.size() == 1);
    const Seen& m = c.seen[0];
    CHECK(m.name == "blobs_movie_broadleaf_turntable_keyframes");
    CHECK(m.kind == gallery::FigureKind::Movie);
    CHECK(command == "canopy animate --preset broadleaf --style blobs --size 256x256 --frame-count 96");
    CHECK(caption == "keyframed (paper A coherence)");
    CHECK(fps == 24);
    CHECK(has_flicker);
    REQUIRE(m.hashes.size() == 96);
    // `canopy hash` of that command's f_000.png and f_095.png.
    CHECK(m.hashes.front() == "f21e2c743e92fb45");
    CHECK(m.hashes.back() == "8e0b26147a96d9c6");
}

TEST_CASE("a wind movie is the frames of the canopy animate line it names, with its stability") {
    raster::ThreadPool pool(2);
    Collector c{1, {}};
    std::string command, group;
    bool has_stability = false, has_flicker = true;
    const Status s = gallery::wind_movies(pool, [&](gallery::Figure&& f) {
        if (c.seen.empty()) {
            command = f.command;
            group = f.group;
            has_stability = f.stability.has_value();
            has_flicker = f.flicker.has_value();
        }
        return c(std::move(f));
    });
    REQUIRE_FALSE(s); // the sink refused the second
    CHECK(c.calls == 2);
    REQUIRE(c.seen.size() == 1);
    const Seen& m = c.seen[0];
    CHECK(m.name == "regions_wind_rest");
    CHECK(m.kind == gallery::FigureKind::Movie);
    CHECK(group == "Wind");
    CHECK(command == "canopy animate --size 256x256 --frame-count 72 --azimuth 20 --azimuth-to 20 --style "
                     "regions --regions-preset paper --painting landscape.png --tree-y 0.5 --wind-strength 1 "
                     "--wind-slf-pose rest");
    CHECK(has_stability);
    CHECK_FALSE(has_flicker);
    REQUIRE(m.hashes.size() == 72);
    // `canopy hash` of f_000.png and f_071.png of that command (with
    // --frames 0,71), run by the binary before the gallery drew it itself.
    CHECK(m.hashes.front() == "a64af981c4847871");
    CHECK(m.hashes.back() == "ad731dc6e4f8e324");
}

TEST_CASE("the painted landscape is the gallery's landscape.png") {
    CHECK(hex64(io::pixel_hash(gallery::paint_landscape(336, 256, gallery::Landscape::Day))) ==
          "d5d77e363e45c5c9");
}

TEST_CASE("nothing thrown leaves the module: a throwing sink comes back as an error") {
    raster::ThreadPool pool(2);
    int calls = 0;
    const Status s = gallery::blob_figures(pool, [&](gallery::Figure&&) -> Status {
        ++calls;
        throw std::runtime_error("sink broke");
    });
    REQUIRE_FALSE(s);
    CHECK(calls == 1);
    CHECK(s.error().kind == ErrorKind::Internal);
    CHECK(s.error().message.find("sink broke") != std::string::npos);
}
