// The shot's cameras: turntable and zoom values, keyed cameras through
// their keys, one framing for the whole path that holds the subject.
#include <catch2/catch.hpp>

#include <vector>

#include "npr/animate/camera_path.hpp"

using namespace canopy::npr::animate;

TEST_CASE("turntable and zoom: linear in f / N, the end reached at frame N", "[animate]") {
    Shot s;
    s.frame_count = 8;
    s.path.from = {30.0, 10.0, 1.0};
    s.path.to = {390.0, 20.0, 0.5};
    REQUIRE(validate_shot(s));
    CHECK(view_at(s, 0).azimuth == 30.0);
    CHECK(view_at(s, 2).azimuth == 120.0);
    CHECK(view_at(s, 4).elevation == 15.0);
    CHECK(view_at(s, 4).distance == 0.75);
    // Past the end the turn goes on, elevation and distance hold.
    CHECK(view_at(s, 10).azimuth == 480.0);
    CHECK(view_at(s, 10).distance == 0.5);
}

TEST_CASE("keyed cameras pass through their keys, smoothly, and hold at the ends", "[animate]") {
    Shot s;
    s.frame_count = 50;
    s.path.keys = {{0, {0, 10, 1}}, {10, {90, 20, 1}}, {30, {90, 20, 0.5}}, {40, {180, 0, 0.8}}};
    REQUIRE(validate_shot(s));
    for (const CameraKey& k : s.path.keys) {
        const View v = view_at(s, k.frame);
        CHECK(v.azimuth == Approx(k.view.azimuth));
        CHECK(v.elevation == Approx(k.view.elevation));
        CHECK(v.distance == Approx(k.view.distance));
    }
    CHECK(view_at(s, 45).azimuth == 180.0);
    CHECK(view_at(s, -1).azimuth == 0.0);
    // C1: the slope just before a key equals the slope just after it.
    const double h = 1e-4;
    const double left = (view_at(s, 10).azimuth - view_at(s, 10 - h).azimuth) / h;
    const double right = (view_at(s, 10 + h).azimuth - view_at(s, 10).azimuth) / h;
    CHECK(left == Approx(right).epsilon(1e-3));
    // Between keys 10 and 30 (both azimuth 90) the azimuth overshoots a
    // little, as Catmull-Rom does, but stays near.
    CHECK(view_at(s, 20).azimuth == Approx(90.0).margin(30.0));
}

TEST_CASE("bad keys and shots are named", "[animate]") {
    View d{0, 10, 1};
    CHECK(parse_camera_key("12:azimuth=30,distance=0.5", d)->view.azimuth == 30.0);
    CHECK(parse_camera_key("12:azimuth=30,distance=0.5", d)->view.elevation == 10.0);
    CHECK(parse_camera_key("12", d)->frame == 12.0);
    CHECK(parse_camera_key("x:azimuth=1", d).error().message ==
          "camera key: expected FRAME:azimuth=A,elevation=E,distance=D, got 'x:azimuth=1'");
    CHECK(parse_camera_key("3:tilt=1", d).error().message ==
          "camera key: unknown field 'tilt' (known: azimuth, elevation, distance)");
    std::vector<CameraKey> keys = {{5, d}, {5, d}};
    CHECK(sort_keys(keys).error().message == "camera keys: two keys at frame 5");
    Shot s;
    s.path.from.elevation = 95;
    CHECK(validate_shot(s).error().message == "start elevation: expected -89 to 89 degrees");
}

TEST_CASE("the framing is chosen once and holds the subject on every frame", "[animate]") {
    // A tall thin box: seen from the side and from above it needs different
    // distances; the shot's distance is the largest of the path.
    std::vector<glm::vec3> pts;
    for (int i = 0; i < 8; ++i)
        pts.emplace_back((i & 1) ? 0.3f : -0.3f, (i & 2) ? 2.0f : 0.0f, (i & 4) ? 1.0f : -1.0f);
    Shot s;
    s.frame_count = 24;
    s.width = 160;
    s.height = 120;
    s.path.from = {0, 0, 1};
    s.path.to = {360, 40, 1};
    const Framing fr = frame_shot(s, pts, 0.0f);
    for (int f = 0; f < s.frame_count; ++f) {
        const canopy::raster::Camera c = camera_at(s, fr, f);
        CHECK(glm::length(c.eye - fr.target) == Approx(fr.distance).epsilon(1e-5));
        for (const glm::vec3& p : pts) {
            const glm::vec4 clip = c.view_proj() * glm::vec4(p, 1.0f);
            CHECK(std::abs(clip.x / clip.w) <= 1.0001f);
            CHECK(std::abs(clip.y / clip.w) <= 1.0001f);
            CHECK(clip.z / clip.w >= -1.0f);
            CHECK(clip.z / clip.w <= 1.0f);
        }
    }
    // Some frame touches the edge (up to the margin): the framing is tight.
    float widest = 0.0f;
    for (int f = 0; f < s.frame_count; ++f) {
        const canopy::raster::Camera c = camera_at(s, fr, f);
        for (const glm::vec3& p : pts) {
            const glm::vec4 clip = c.view_proj() * glm::vec4(p, 1.0f);
            widest = std::max({widest, std::abs(clip.x / clip.w), std::abs(clip.y / clip.w)});
        }
    }
    CHECK(widest > 0.9f / s.margin);
}
