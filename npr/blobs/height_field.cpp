#include "npr/blobs/height_field.hpp"

#include <algorithm>

#include "raster/dmath.hpp"

namespace canopy::npr::blobs {

std::array<glm::vec2, 3> peak_centres(std::span<const glm::vec2> control, glm::vec2 centre) {
    std::array<glm::vec2, 3> out{centre, centre, centre};
    const size_t n = control.size();
    if (n == 0) return out;
    std::array<glm::dvec2, 3> sum{};
    std::array<size_t, 3> count{};
    for (size_t k = 0; k < n; ++k) {
        const size_t third = (3 * k) / n;
        sum[third] += glm::dvec2(control[k]);
        ++count[third];
    }
    for (int i = 0; i < 3; ++i) {
        if (count[size_t(i)] == 0) continue;
        const glm::dvec2 mean = sum[size_t(i)] / double(count[size_t(i)]);
        out[size_t(i)] = glm::vec2((mean + glm::dvec2(centre)) * 0.5);
    }
    return out;
}

HeightField height_field(glm::vec2 lo, glm::vec2 hi, const std::array<glm::vec2, 3>& peaks, float sigma,
                         int cells) {
    HeightField hf;
    height_field(lo, hi, peaks, sigma, cells, hf);
    return hf;
}

void height_field(glm::vec2 lo, glm::vec2 hi, const std::array<glm::vec2, 3>& peaks, float sigma, int cells,
                  HeightField& hf) {
    hf.cells = std::max(cells, 1);
    hf.lo = lo;
    hf.hi = hi;
    hf.peaks = peaks;
    hf.sigma = std::max(sigma, 1e-3f);
    const int n = hf.cells + 1;
    hf.h.assign(size_t(n * n), 0.0f);
    const float inv = 1.0f / (2.0f * hf.sigma * hf.sigma);
    float top = 0.0f;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const float x = lo.x + (hi.x - lo.x) * float(i) / float(hf.cells);
            const float y = lo.y + (hi.y - lo.y) * float(j) / float(hf.cells);
            float s = 0.0f;
            for (const glm::vec2& p : peaks) {
                const float dx = x - p.x, dy = y - p.y;
                s += dmath::expf(-(dx * dx + dy * dy) * inv);
            }
            hf.h[size_t(j * n + i)] = s;
            top = std::max(top, s);
        }
    if (top > 0.0f)
        for (float& v : hf.h) v = v / top;
}

float view_depth(const raster::Camera& camera, glm::vec3 world) {
    return (camera.view * glm::vec4(world, 1.0f)).z;
}

raster::Mesh blob_mesh(const HeightField& hf, const raster::Camera& camera, float view_z, float blob_height,
                       glm::vec3 colour) {
    raster::Mesh m;
    std::vector<glm::dvec3> scratch;
    blob_mesh(hf, camera, view_z, blob_height, colour, m, scratch);
    return m;
}

void blob_mesh(const HeightField& hf, const raster::Camera& camera, float view_z, float blob_height,
               glm::vec3 colour, raster::Mesh& m, std::vector<glm::dvec3>& pv) {
    m.uvs.clear();
    m.indices.clear();
    m.object_ids.clear();
    m.material_ids.clear();
    m.materials.clear();
    m.textures.clear();
    const int n = hf.cells + 1;
    const glm::dmat4 inv_view = glm::inverse(glm::dmat4(camera.view));
    const glm::dmat4 proj(camera.proj);
    const double W = camera.width, H = camera.height;
    const double z = double(view_z);
    // Screen pixel at view depth z -> view-space x, y.
    auto unproject = [&](double sx, double sy) {
        const double nx = 2.0 * sx / W - 1.0, ny = 1.0 - 2.0 * sy / H;
        if (camera.orthographic)
            return glm::dvec2((nx - proj[3][0]) / proj[0][0], (ny - proj[3][1]) / proj[1][1]);
        return glm::dvec2((nx * -z - proj[2][0] * z) / proj[0][0], (ny * -z - proj[2][1] * z) / proj[1][1]);
    };
    const glm::dvec2 a = unproject(hf.lo.x, hf.lo.y), b = unproject(hf.hi.x, hf.lo.y);
    const double unit = std::abs(b.x - a.x) / double(hf.cells); // one grid unit in world size
    pv.resize(size_t(n * n));
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double sx = hf.lo.x + (double(hf.hi.x) - hf.lo.x) * double(i) / double(hf.cells);
            const double sy = hf.lo.y + (double(hf.hi.y) - hf.lo.y) * double(j) / double(hf.cells);
            const glm::dvec2 v = unproject(sx, sy);
            const double lift = double(blob_height) * unit * double(hf.h[size_t(j * n + i)]);
            pv[size_t(j * n + i)] = glm::dvec3(v.x, v.y, z + lift); // view space
        }
    // Smooth normals in view space: the height field's gradient by central differences.
    m.positions.resize(pv.size());
    m.normals.resize(pv.size());
    const glm::dmat3 rot(inv_view);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const glm::dvec3& l = pv[size_t(j * n + std::max(i - 1, 0))];
            const glm::dvec3& r = pv[size_t(j * n + std::min(i + 1, n - 1))];
            const glm::dvec3& u = pv[size_t(std::max(j - 1, 0) * n + i)];
            const glm::dvec3& d = pv[size_t(std::min(j + 1, n - 1) * n + i)];
            glm::dvec3 nrm = glm::cross(r - l, u - d); // x right, y up (rows go down the screen)
            if (nrm.z < 0.0) nrm = -nrm;
            const double len = glm::length(nrm);
            nrm = len > 0.0 ? nrm / len : glm::dvec3(0.0, 0.0, 1.0);
            m.positions[size_t(j * n + i)] = glm::vec3(inv_view * glm::dvec4(pv[size_t(j * n + i)], 1.0));
            m.normals[size_t(j * n + i)] = glm::vec3(rot * nrm);
        }
    for (int j = 0; j < hf.cells; ++j)
        for (int i = 0; i < hf.cells; ++i) {
            const uint32_t v0 = uint32_t(j * n + i), v1 = v0 + 1, v2 = v0 + uint32_t(n), v3 = v2 + 1;
            m.indices.insert(m.indices.end(), {v0, v2, v1, v1, v2, v3});
        }
    raster::Material mat;
    mat.diffuse = colour;
    mat.specular = glm::vec3(0.0f);
    mat.two_sided = true;
    m.materials.push_back(mat);
}

} // namespace canopy::npr::blobs
