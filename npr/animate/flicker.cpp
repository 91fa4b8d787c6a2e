#include "npr/animate/flicker.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace canopy::npr::animate {
namespace {

float luma(const uint8_t* p) {
    return (0.2126f * float(p[0]) + 0.7152f * float(p[1]) + 0.0722f * float(p[2])) / 255.0f;
}

// Window position (x, y pixels, z depth) of a world point; false behind the eye.
bool project(const glm::dmat4& vp, const raster::Camera& c, glm::dvec3 w, glm::dvec3& out) {
    const glm::dvec4 clip = vp * glm::dvec4(w, 1.0);
    if (!(clip.w > 0.0)) return false;
    const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
    out = {(ndc.x * 0.5 + 0.5) * double(c.width), (0.5 - ndc.y * 0.5) * double(c.height), ndc.z * 0.5 + 0.5};
    return true;
}

// The largest share `id` has in the 3x3 pixels around (x, y).
double near_share(const blobs::CompositeTrace& t, int x, int y, uint32_t id) {
    double best = 0.0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int xx = x + dx, yy = y + dy;
            if (xx < 0 || yy < 0 || xx >= t.width || yy >= t.height) continue;
            const size_t k = size_t(yy) * size_t(t.width) + size_t(xx);
            for (int a = 0; a < 2; ++a)
                if (t.owner[a][k] == id) best = std::max(best, double(t.share[a][k]));
        }
    return best;
}

// Among the blobs of a pixel (now and before), did two swap their painter's
// order, or did one appear or vanish from the frame? Changes between blobs
// that kept their order are occlusion and disocclusion by motion.
bool swapped(const std::map<uint32_t, int>& now, const std::map<uint32_t, int>& before,
             std::array<uint32_t, 4> ids) {
    for (size_t a = 0; a < 4; ++a) {
        const uint32_t x = ids[a];
        if (!x || x == blobs::kStructureOwner) continue;
        auto xn = now.find(x), xb = before.find(x);
        if (xn == now.end() || xb == before.end()) return true;
        for (size_t b = a + 1; b < 4; ++b) {
            const uint32_t y = ids[b];
            if (!y || y == x || y == blobs::kStructureOwner) continue;
            auto yn = now.find(y), yb = before.find(y);
            if (yn == now.end() || yb == before.end()) return true;
            if ((xn->second < yn->second) != (xb->second < yb->second)) return true;
        }
    }
    return false;
}

void compare_pixels(FlickerMeter& m, const FrameObservation& obs) {
    const FlickerMeter::Kept& p = m.prev;
    const raster::Camera& c = obs.camera;
    const blobs::CompositeTrace& t = *obs.trace;
    const glm::dmat4 inv = glm::inverse(glm::dmat4(c.view_proj()));
    const glm::dmat4 vp_prev = glm::dmat4(p.camera.view_proj());
    glm::dvec3 tw;
    const double target_z = project(glm::dmat4(c.view_proj()), c, glm::dvec3(obs.target), tw) ? tw.z : 0.5;
    PairFlicker pf;
    pf.frame = obs.frame;
    long long counted = 0;
    double lum = 0.0;
    for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x) {
            const size_t i = size_t(y) * size_t(c.width) + size_t(x);
            const double z = std::isfinite(t.depth[i]) ? double(t.depth[i]) : target_z;
            const glm::dvec4 ndc(2.0 * (double(x) + 0.5) / double(c.width) - 1.0,
                                 1.0 - 2.0 * (double(y) + 0.5) / double(c.height), 2.0 * z - 1.0, 1.0);
            const glm::dvec4 wh = inv * ndc;
            if (!(std::fabs(wh.w) > 0.0)) continue;
            glm::dvec3 q;
            if (!project(vp_prev, p.camera, glm::dvec3(wh) / wh.w, q)) continue;
            const double qx = std::floor(q.x), qy = std::floor(q.y);
            if (qx < 0 || qy < 0 || qx >= double(p.camera.width) || qy >= double(p.camera.height)) continue;
            const size_t j = size_t(qy) * size_t(p.camera.width) + size_t(qx);
            ++counted;
            lum += std::fabs(double(luma(obs.image->at(x, y))) - double(luma(&p.image.pixels[j * 4])));
            // 1/2 sum over owners of the change of share squared, where a
            // change within one pixel of the reprojected position (an edge
            // the motion moved across the pixel grid) is forgiven.
            double d2 = 0.0;
            for (int a = 0; a < 2; ++a) {
                const uint32_t id = t.owner[a][i];
                if (!id) continue;
                const double gain = double(t.share[a][i]) - near_share(p.trace, int(qx), int(qy), id);
                if (gain > 0.0) d2 += gain * gain;
            }
            for (int b = 0; b < 2; ++b) {
                const uint32_t id = p.trace.owner[b][j];
                if (!id) continue;
                const double loss = double(p.trace.share[b][j]) - near_share(t, x, y, id);
                if (loss > 0.0) d2 += loss * loss;
            }
            pf.owner_change += 0.5 * d2;
            if (d2 > 0.0 && swapped(obs.rank, p.rank,
                                    {t.owner[0][i], t.owner[1][i], p.trace.owner[0][j], p.trace.owner[1][j]}))
                pf.popping += 0.5 * d2;
        }
    pf.luminance = counted ? lum / double(counted) : 0.0;
    m.pairs.push_back(pf);
}

} // namespace

void observe(FlickerMeter& m, const FrameObservation& obs) {
    // Jitter needs f-1 and f-2.
    if (m.prev.frame == obs.frame - 1 && m.prev2.frame == obs.frame - 2)
        for (const auto& [id, pts] : obs.points) {
            auto a = m.prev.points.find(id), b = m.prev2.points.find(id);
            if (a == m.prev.points.end() || b == m.prev2.points.end()) continue;
            if (a->second.size() != pts.size() || b->second.size() != pts.size()) continue;
            for (size_t k = 0; k < pts.size(); ++k) {
                m.jitter_sum += double(glm::length(pts[k] - 2.0f * a->second[k] + b->second[k]));
                ++m.jitter_samples;
            }
        }
    if (obs.trace && obs.image && m.prev.frame == obs.frame - 1 && m.prev.has_trace) compare_pixels(m, obs);
    m.prev2 = std::move(m.prev);
    m.prev = FlickerMeter::Kept{};
    m.prev.frame = obs.frame;
    m.prev.camera = obs.camera;
    m.prev.points = obs.points;
    m.prev.rank = obs.rank;
    if (obs.trace && obs.image) {
        m.prev.image = *obs.image;
        m.prev.trace = *obs.trace;
        m.prev.has_trace = true;
    }
    // prev2 needs only its points.
    m.prev2.image = {};
    m.prev2.trace = {};
}

FlickerSummary summarize(const FlickerMeter& m) {
    FlickerSummary s;
    s.jitter_samples = m.jitter_samples;
    s.jitter = m.jitter_samples ? m.jitter_sum / double(m.jitter_samples) : 0.0;
    s.pairs = int(m.pairs.size());
    for (const PairFlicker& p : m.pairs) {
        s.popping += p.popping;
        s.owner_change += p.owner_change;
        s.luminance += p.luminance;
    }
    if (s.pairs) {
        s.popping /= double(s.pairs);
        s.owner_change /= double(s.pairs);
        s.luminance /= double(s.pairs);
    }
    return s;
}

} // namespace canopy::npr::animate
