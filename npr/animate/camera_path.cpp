#include "npr/animate/camera_path.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/text.hpp"
#include "npr/animate/limits.hpp"
#include "raster/dmath.hpp"

namespace canopy::npr::animate {
namespace {

Error bad(const std::string& m) {
    return make_error(ErrorKind::InvalidInput, m);
}

// "12" or "12.5", as a user writes a frame.
std::string frame_text(double f) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", f);
    return buf;
}

bool finite(double v) {
    return std::isfinite(v);
}

Status check_view(const View& v, const std::string& what) {
    if (!finite(v.azimuth) || std::fabs(v.azimuth) > 36000.0)
        return bad(what + " azimuth: expected a number within +-36000 degrees");
    if (!finite(v.elevation) || std::fabs(v.elevation) > 89.0)
        return bad(what + " elevation: expected -89 to 89 degrees");
    if (!finite(v.distance) || v.distance < 0.05 || v.distance > 100.0)
        return bad(what + " distance: expected 0.05 to 100 (times the framing distance)");
    return {};
}

// Hermite through keys with Catmull-Rom tangents in the frame parameter.
View keyed(const std::vector<CameraKey>& k, double f) {
    if (f <= k.front().frame) return k.front().view;
    if (f >= k.back().frame) return k.back().view;
    size_t i = 0;
    while (k[i + 1].frame < f) ++i;
    const CameraKey &a = k[i], &b = k[i + 1];
    const double h = b.frame - a.frame, t = (f - a.frame) / h;
    auto tangent = [&](size_t j, double View::*m) {
        const size_t lo = j == 0 ? j : j - 1, hi = j + 1 == k.size() ? j : j + 1;
        return (k[hi].view.*m - k[lo].view.*m) / (k[hi].frame - k[lo].frame);
    };
    const double t2 = t * t, t3 = t2 * t;
    const double h00 = 2.0 * t3 - 3.0 * t2 + 1.0, h10 = t3 - 2.0 * t2 + t, h01 = -2.0 * t3 + 3.0 * t2,
                 h11 = t3 - t2;
    View v;
    for (double View::*m : {&View::azimuth, &View::elevation, &View::distance})
        v.*m = h00 * (a.view.*m) + h10 * h * tangent(i, m) + h01 * (b.view.*m) + h11 * h * tangent(i + 1, m);
    v.elevation = std::clamp(v.elevation, -89.0, 89.0);
    v.distance = std::max(v.distance, 0.05);
    return v;
}

// Unit vector from the target toward the camera.
glm::dvec3 toward_camera(const View& v) {
    double sa, ca, se, ce;
    dmath::sincos(dmath::radians(v.azimuth), &sa, &ca);
    dmath::sincos(dmath::radians(v.elevation), &se, &ce);
    return {ce * sa, se, ce * ca};
}

// The frames the framing looks at.
std::vector<double> sample_frames(const Shot& shot) {
    std::vector<double> out;
    const int n = shot.frame_count, m = std::min(n, 720);
    for (int i = 0; i < m; ++i) out.push_back(m == 1 ? 0.0 : double((long long)i * (n - 1) / (m - 1)));
    for (const CameraKey& k : shot.path.keys) out.push_back(k.frame);
    return out;
}

} // namespace

Status validate_shot(const Shot& s) {
    if (s.frame_count < 1 || s.frame_count > limits::kMaxFrames)
        return make_error(ErrorKind::LimitExceeded, "frame count: expected 1 to " +
                                                        std::to_string(limits::kMaxFrames) + ", got " +
                                                        std::to_string(s.frame_count));
    if (!(s.fps > 0.0) || s.fps > limits::kMaxFps)
        return bad("fps: expected more than 0 and at most " + std::to_string(int(limits::kMaxFps)));
    if (Status st = check_view(s.path.from, "start"); !st) return st;
    if (Status st = check_view(s.path.to, "end"); !st) return st;
    if (s.path.keys.size() > size_t(limits::kMaxCameraKeys))
        return make_error(ErrorKind::LimitExceeded,
                          "camera keys: at most " + std::to_string(limits::kMaxCameraKeys));
    for (size_t i = 0; i < s.path.keys.size(); ++i) {
        const CameraKey& k = s.path.keys[i];
        const std::string what = "camera key at frame " + frame_text(k.frame);
        if (!finite(k.frame) || k.frame < 0.0 || k.frame > double(limits::kMaxFrames))
            return bad("camera key: frame must be 0 to " + std::to_string(limits::kMaxFrames));
        if (i > 0 && !(k.frame > s.path.keys[i - 1].frame))
            return bad(what + ": keys must be in frame order, one per frame");
        if (Status st = check_view(k.view, what); !st) return st;
    }
    if (!(s.fov >= 5.0f && s.fov <= 120.0f)) return bad("fov: expected 5 to 120 degrees");
    if (!(s.margin >= 0.5f && s.margin <= 4.0f)) return bad("margin: expected 0.5 to 4");
    return {};
}

View view_at(const Shot& s, double f) {
    if (!s.path.keys.empty()) return keyed(s.path.keys, f);
    const double t = f / double(s.frame_count), tc = std::min(t, 1.0);
    View v;
    v.azimuth = s.path.from.azimuth + (s.path.to.azimuth - s.path.from.azimuth) * t;
    v.elevation = s.path.from.elevation + (s.path.to.elevation - s.path.from.elevation) * tc;
    v.distance = s.path.from.distance + (s.path.to.distance - s.path.from.distance) * tc;
    return v;
}

Framing frame_shot(const Shot& s, std::span<const glm::vec3> points, float pad) {
    Framing fr;
    glm::dvec3 lo(-1.0), hi(1.0);
    if (!points.empty()) {
        lo = hi = glm::dvec3(points[0]);
        for (const glm::vec3& p : points) {
            lo = glm::min(lo, glm::dvec3(p));
            hi = glm::max(hi, glm::dvec3(p));
        }
    }
    lo -= glm::dvec3(pad);
    hi += glm::dvec3(pad);
    const glm::dvec3 c = (lo + hi) * 0.5;
    fr.target = glm::vec3(c);
    const double radius = std::max(glm::length(hi - lo) * 0.5, 1e-6);
    const double ty = dmath::tan(dmath::radians(double(s.fov)) * 0.5) / double(s.margin);
    const double tx = ty * double(s.width) / double(s.height);
    double dist = radius * 0.01, dmin = 1e300, dmax = 0.0;
    for (double f : sample_frames(s)) {
        const View v = view_at(s, f);
        dmin = std::min(dmin, v.distance);
        dmax = std::max(dmax, v.distance);
        const glm::dvec3 fwd = -toward_camera(v);
        glm::dvec3 right = glm::cross(fwd, glm::dvec3(0, 1, 0));
        right = right / std::sqrt(glm::dot(right, right));
        const glm::dvec3 up = glm::cross(right, fwd);
        if (points.empty()) {
            dist = std::max(dist, radius * (1.0 + 1.0 / std::min(tx, ty)));
            continue;
        }
        for (const glm::vec3& p : points) {
            const glm::dvec3 r = glm::dvec3(p) - c;
            const double x = std::fabs(glm::dot(r, right)) + pad, y = std::fabs(glm::dot(r, up)) + pad;
            const double z = -glm::dot(r, fwd) + pad;
            dist = std::max({dist, z + x / tx, z + y / ty});
        }
    }
    fr.distance = dist;
    fr.near_plane = float(std::max(dist * dmin - radius * 1.5, dist * dmin * 0.01));
    fr.far_plane = float(dist * dmax + radius * 1.5);
    return fr;
}

raster::Camera camera_at(const Shot& s, const Framing& fr, double f) {
    const View v = view_at(s, f);
    const glm::dvec3 eye = glm::dvec3(fr.target) + toward_camera(v) * (fr.distance * v.distance);
    return raster::look_at(glm::vec3(eye), fr.target, glm::vec3(0, 1, 0), s.fov, s.width, s.height,
                           fr.near_plane, fr.far_plane);
}

Result<CameraKey> parse_camera_key(std::string_view text, const View& defaults) {
    const std::string usage =
        "camera key: expected FRAME:azimuth=A,elevation=E,distance=D, got '" + quote_input(text) + "'";
    CameraKey k;
    k.view = defaults;
    const size_t colon = text.find(':');
    const std::string_view fr = text.substr(0, colon);
    auto r = std::from_chars(fr.data(), fr.data() + fr.size(), k.frame);
    if (fr.empty() || r.ec != std::errc() || r.ptr != fr.data() + fr.size()) return bad(usage);
    if (colon == std::string_view::npos) return k;
    std::string_view rest = text.substr(colon + 1);
    while (!rest.empty()) {
        const size_t comma = rest.find(',');
        const std::string_view item = rest.substr(0, comma);
        rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
        const size_t eq = item.find('=');
        if (eq == std::string_view::npos) return bad(usage);
        const std::string_view key = item.substr(0, eq), val = item.substr(eq + 1);
        double v = 0;
        auto rv = std::from_chars(val.data(), val.data() + val.size(), v);
        if (val.empty() || rv.ec != std::errc() || rv.ptr != val.data() + val.size()) return bad(usage);
        if (key == "azimuth")
            k.view.azimuth = v;
        else if (key == "elevation")
            k.view.elevation = v;
        else if (key == "distance")
            k.view.distance = v;
        else
            return bad("camera key: unknown field '" + quote_input(key) +
                       "' (known: azimuth, elevation, distance)");
    }
    return k;
}

Status sort_keys(std::vector<CameraKey>& keys) {
    std::stable_sort(keys.begin(), keys.end(),
                     [](const CameraKey& a, const CameraKey& b) { return a.frame < b.frame; });
    for (size_t i = 1; i < keys.size(); ++i)
        if (keys[i].frame == keys[i - 1].frame)
            return bad("camera keys: two keys at frame " + frame_text(keys[i].frame));
    return {};
}

} // namespace canopy::npr::animate
