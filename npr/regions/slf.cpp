#include "npr/regions/slf.hpp"

#include <algorithm>
#include <cmath>

#include "npr/regions/clusters.hpp"
#include "npr/regions/limits.hpp"
#include "raster/dmath.hpp"

namespace canopy::npr::regions {
namespace {

float unit_float(double v) {
    return float(std::clamp(v, 0.0, 1.0));
}

float lambert(glm::dvec3 n, glm::dvec3 light) {
    return unit_float(0.5 * (1.0 + glm::dot(n, light)));
}

// The blade normal on the side `eye` sees.
glm::dvec3 seen_normal(const plant::Leaf& leaf, glm::dvec3 eye) {
    glm::dvec3 n = leaf.up;
    double len = glm::length(n);
    n = len > 0.0 ? n / len : glm::dvec3(0.0, 0.0, 1.0);
    return glm::dot(n, eye - leaf.position) < 0.0 ? -n : n;
}

// 1 - (v - lo) / (hi - lo), or 1 when the range is empty.
float falling(double v, double lo, double hi) {
    return hi > lo ? unit_float((hi - v) / (hi - lo)) : 1.0f;
}

double view_depth(const raster::Camera& c, glm::dvec3 p) {
    const glm::mat4& v = c.view;
    return -(double(v[0][2]) * p.x + double(v[1][2]) * p.y + double(v[2][2]) * p.z + double(v[3][2]));
}

glm::dvec3 horizontal(glm::dvec3 v, glm::dvec3 fallback) {
    v.y = 0.0;
    double len = glm::length(v);
    return len > 1e-9 ? v / len : fallback;
}

} // namespace

std::string_view slf_name(Slf s) {
    switch (s) {
    case Slf::Diffuse:
        return "diffuse";
    case Slf::Spherical:
        return "spherical";
    case Slf::Centre:
        return "centre";
    case Slf::Age:
        return "age";
    case Slf::View:
        return "view";
    }
    return "?";
}

glm::dvec3 light_direction(double latitude_deg, double longitude_deg, const raster::Camera* camera) {
    double sl, cl, so, co;
    dmath::sincos(dmath::radians(latitude_deg), &sl, &cl);
    dmath::sincos(dmath::radians(longitude_deg), &so, &co);
    glm::dvec3 right(1.0, 0.0, 0.0), back(0.0, 0.0, 1.0);
    if (camera) {
        const glm::mat4& v = camera->view;
        right = horizontal(glm::dvec3(v[0][0], v[1][0], v[2][0]), right);
        back = horizontal(glm::dvec3(v[0][2], v[1][2], v[2][2]), back);
    }
    glm::dvec3 d = cl * (so * right + co * back) + sl * glm::dvec3(0.0, 1.0, 0.0);
    return glm::normalize(d);
}

std::vector<float> slf_diffuse(const plant::TreeModel& model, glm::dvec3 light, glm::dvec3 eye) {
    std::vector<float> out(model.leaves.size());
    for (size_t i = 0; i < model.leaves.size(); ++i)
        out[i] = lambert(seen_normal(model.leaves[i], eye), light);
    return out;
}

namespace {

// N_g per generation and leaf (eqs. 2-3): the unit normal, or the raw sum
// where it is too short to normalise (marked in `fallback`).
void spherical_sums(const plant::TreeModel& model, const plant::Clusters& clusters,
                    std::array<std::vector<glm::dvec3>, kGenerations>& out,
                    std::array<std::vector<uint8_t>, kGenerations>& fallback) {
    const size_t n = model.leaves.size();
    const double cut = limits::kSphericalCutoffRadii;
    for (int g = 0; g < kGenerations; ++g) {
        out[size_t(g)].resize(n);
        fallback[size_t(g)].assign(n, 0);
        const auto& level = clusters.levels[size_t(g)];
        for (size_t i = 0; i < n; ++i) {
            const glm::dvec3 p = model.leaves[i].position;
            glm::dvec3 sum(0.0);
            for (const auto& c : level) { // fixed order: the clusters' order
                if (!(c.radius > 0.0)) continue;
                glm::dvec3 v = p - c.centre;
                double d2 = glm::dot(v, v);
                if (d2 > cut * cut * c.radius * c.radius) continue;
                sum += v * cluster_weight(std::sqrt(d2) / c.radius);
            }
            double len = glm::length(sum);
            if (len > 1e-12) {
                out[size_t(g)][i] = sum / len;
            } else {
                out[size_t(g)][i] = sum;
                fallback[size_t(g)][i] = 1;
            }
        }
    }
}

// The fallback of a vanishing sum: the blade normal seen from p + sum.
void resolve_fallbacks(const plant::TreeModel& model,
                       const std::array<std::vector<uint8_t>, kGenerations>& fb,
                       std::array<std::vector<glm::dvec3>, kGenerations>& out) {
    for (int g = 0; g < kGenerations; ++g)
        for (size_t i = 0; i < fb[size_t(g)].size(); ++i)
            if (fb[size_t(g)][i])
                out[size_t(g)][i] =
                    seen_normal(model.leaves[i], model.leaves[i].position + out[size_t(g)][i]);
}

} // namespace

std::array<std::vector<glm::dvec3>, kGenerations> spherical_normals(const plant::TreeModel& model,
                                                                    const plant::Clusters& clusters) {
    std::array<std::vector<glm::dvec3>, kGenerations> out;
    std::array<std::vector<uint8_t>, kGenerations> fallback;
    spherical_sums(model, clusters, out, fallback);
    resolve_fallbacks(model, fallback, out);
    return out;
}

SlfGenerations slf_spherical(const plant::TreeModel& model, const plant::Clusters& clusters,
                             glm::dvec3 light) {
    const auto normals = spherical_normals(model, clusters);
    SlfGenerations out;
    for (int g = 0; g < kGenerations; ++g) {
        out[size_t(g)].resize(normals[size_t(g)].size());
        for (size_t i = 0; i < normals[size_t(g)].size(); ++i)
            out[size_t(g)][i] = lambert(normals[size_t(g)][i], light);
    }
    return out;
}

SlfGenerations slf_centre(const plant::TreeModel& model, const plant::Clusters& clusters) {
    SlfGenerations out;
    const size_t n = model.leaves.size();
    for (int g = 0; g < kGenerations; ++g) {
        out[size_t(g)].assign(n, 1.0f);
        for (const auto& c : clusters.levels[size_t(g)]) {
            double max_d = 0.0;
            for (uint32_t i : c.leaves)
                max_d = std::max(max_d, glm::length(model.leaves[i].position - c.centre));
            if (!(max_d > 0.0)) continue;
            for (uint32_t i : c.leaves)
                out[size_t(g)][i] = unit_float(glm::length(model.leaves[i].position - c.centre) / max_d);
        }
    }
    return out;
}

namespace {

// f_g = falling(key(leaf)) with the range taken over the whole tree at g = 1
// and over the leaf's cluster at g > 1.
template <typename Key>
SlfGenerations per_cluster_falling(const plant::TreeModel& model, const plant::Clusters& clusters, Key key) {
    SlfGenerations out;
    const size_t n = model.leaves.size();
    std::vector<double> k(n);
    for (size_t i = 0; i < n; ++i) k[i] = key(model.leaves[i]);
    double lo = 0.0, hi = 0.0;
    if (n > 0) {
        lo = *std::min_element(k.begin(), k.end());
        hi = *std::max_element(k.begin(), k.end());
    }
    out[0].resize(n);
    for (size_t i = 0; i < n; ++i) out[0][i] = falling(k[i], lo, hi);
    for (int g = 1; g < kGenerations; ++g) {
        out[size_t(g)].assign(n, 1.0f);
        for (const auto& c : clusters.levels[size_t(g)]) {
            if (c.leaves.empty()) continue;
            double clo = k[c.leaves[0]], chi = clo;
            for (uint32_t i : c.leaves) {
                clo = std::min(clo, k[i]);
                chi = std::max(chi, k[i]);
            }
            for (uint32_t i : c.leaves) out[size_t(g)][i] = falling(k[i], clo, chi);
        }
    }
    return out;
}

} // namespace

SlfGenerations slf_age(const plant::TreeModel& model, const plant::Clusters& clusters) {
    return per_cluster_falling(model, clusters, [](const plant::Leaf& l) { return l.path_length; });
}

SlfGenerations slf_view(const plant::TreeModel& model, const plant::Clusters& clusters,
                        const raster::Camera& camera) {
    return per_cluster_falling(model, clusters,
                               [&](const plant::Leaf& l) { return view_depth(camera, l.position); });
}

SlfFixed slf_fixed(const plant::TreeModel& model, const plant::Clusters& clusters) {
    SlfFixed f;
    f.leaves = model.leaves.size();
    spherical_sums(model, clusters, f.spherical, f.fallback);
    f.centre = slf_centre(model, clusters);
    f.age = slf_age(model, clusters);
    return f;
}

SlfBasis slf_basis(const SlfFixed& fixed, const plant::TreeModel& faced, const plant::Clusters& clusters,
                   const raster::Camera& camera) {
    SlfBasis b;
    b.leaves = faced.leaves.size();
    const glm::dvec3 eye(camera.eye);
    b.seen.resize(b.leaves);
    for (size_t i = 0; i < b.leaves; ++i) b.seen[i] = seen_normal(faced.leaves[i], eye);
    b.spherical = fixed.spherical;
    resolve_fallbacks(faced, fixed.fallback, b.spherical);
    b.centre = fixed.centre;
    b.age = fixed.age;
    b.view = slf_view(faced, clusters, camera);
    return b;
}

SlfBasis slf_basis(const plant::TreeModel& model, const plant::Clusters& clusters,
                   const raster::Camera& camera) {
    return slf_basis(slf_fixed(model, clusters), model, clusters, camera);
}

void slfs_for_light(const SlfBasis& b, glm::dvec3 light, SlfTable& t) {
    t.leaves = b.leaves;
    for (int g = 0; g < kGenerations; ++g) {
        auto& d = t.values[size_t(Slf::Diffuse)][size_t(g)];
        d.resize(b.leaves);
        for (size_t i = 0; i < b.leaves; ++i) d[i] = lambert(b.seen[i], light);
    }
    for (int g = 0; g < kGenerations; ++g) {
        auto& out = t.values[size_t(Slf::Spherical)][size_t(g)];
        const auto& nrm = b.spherical[size_t(g)];
        out.resize(nrm.size());
        for (size_t i = 0; i < nrm.size(); ++i) out[i] = lambert(nrm[i], light);
    }
    t.values[size_t(Slf::Centre)] = b.centre;
    t.values[size_t(Slf::Age)] = b.age;
    t.values[size_t(Slf::View)] = b.view;
}

SlfTable slfs_for_light(const SlfBasis& b, glm::dvec3 light) {
    SlfTable t;
    slfs_for_light(b, light, t);
    return t;
}

SlfTable compute_slfs(const plant::TreeModel& model, const plant::Clusters& clusters, glm::dvec3 light,
                      const raster::Camera& camera) {
    return slfs_for_light(slf_basis(model, clusters, camera), light);
}

} // namespace canopy::npr::regions
