// Small canonical scenes shared by the golden, thread and SIMD-target tests.
#pragma once

#include <limits>
#include <vector>

#include "raster/primitives.hpp"
#include "raster/rasterizer.hpp"
#include "raster/shade.hpp"

namespace canopy::test {

struct Scene {
    raster::Mesh mesh;
    raster::Camera camera;
    raster::LightSet lights;
};

inline Scene lit_sphere(int size) {
    Scene s;
    s.mesh = raster::uv_sphere(32, 64, 1.0f);
    raster::Material m;
    m.diffuse = {0.9f, 0.5f, 0.3f};
    m.specular = {1.0f, 1.0f, 1.0f};
    m.shininess = 32.0f;
    s.mesh.materials.push_back(m);
    s.camera = raster::frame_bounds({-1, -1, -1}, {1, 1, 1}, {0, 0, -1}, {0, 1, 0}, 35.0f, size, size);
    s.lights = raster::default_lights();
    raster::Light point;
    point.kind = raster::Light::Kind::Point;
    point.vector = {-3.0f, 2.0f, 2.0f};
    point.color = {0.3f, 0.4f, 1.0f};
    point.diffuse = 0.5f;
    point.specular = 0.5f;
    s.lights.lights.push_back(point);
    return s;
}

// A quad textured with a leaf-like disc: alpha 0 outside, cut out at 0.5.
inline Scene cutout_quad(int size) {
    Scene s;
    s.mesh = raster::grid(1, 1, -1, -1, 1, 1);
    raster::Texture t;
    t.width = t.height = 32;
    t.rgba.resize(32 * 32 * 4);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            float dx = float(x) - 15.5f, dy = float(y) - 15.5f;
            bool in = dx * dx + dy * dy * 2.0f < 15.0f * 15.0f;
            uint8_t* p = t.rgba.mutable_data() + size_t(y * 32 + x) * 4;
            p[0] = uint8_t(40 + x * 4);
            p[1] = uint8_t(120 + y * 3);
            p[2] = 50;
            p[3] = in ? 255 : 0;
        }
    s.mesh.textures.push_back(t);
    raster::Material m;
    m.diffuse = {1, 1, 1};
    m.texture = 0;
    m.alpha_cutoff = 0.5f;
    m.two_sided = true;
    s.mesh.materials.push_back(m);
    s.camera = raster::look_at({0.6f, -0.4f, 2.6f}, {0, 0, 0}, {0, 1, 0}, 50.0f, size, size, 0.5f, 10.0f);
    s.lights = raster::default_lights();
    return s;
}

// Two triangles that pass through each other: the depth test draws the line.
inline Scene interpenetrating(int size) {
    Scene s;
    s.mesh.positions = {{-1, -0.8f, -0.5f}, {1, -0.8f, 0.5f}, {0, 0.9f, 0},
                        {-1, 0.8f, 0.5f},   {1, 0.8f, -0.5f}, {0, -0.9f, 0}};
    s.mesh.indices = {0, 1, 2, 3, 4, 5};
    s.mesh.object_ids = {1, 2};
    raster::Material a, b;
    a.diffuse = {0.9f, 0.3f, 0.2f};
    b.diffuse = {0.2f, 0.5f, 0.9f};
    a.two_sided = b.two_sided = true;
    s.mesh.materials = {a, b};
    s.mesh.material_ids = {0, 1};
    s.camera = raster::look_at({0.0f, 0.3f, 3.0f}, {0, 0, 0}, {0, 1, 0}, 45.0f, size, size, 0.5f, 10.0f);
    s.lights = raster::default_lights();
    return s;
}

// A sphere of three materials by triangle: a repeating texture with uvs far
// outside [0, 1] (some huge, one vertex's not a number), a clamped texture
// of odd sizes, and an untextured specular one; the far side drawn as
// two-sided back faces through a hole. The shading's per-pixel material and
// texel path, every wrap and guard of the sampler.
inline Scene textured_mix(int size) {
    Scene s;
    s.mesh = raster::uv_sphere(24, 48, 1.0f);
    for (size_t i = 0; i < s.mesh.uvs.size(); ++i) {
        glm::vec2& uv = s.mesh.uvs[i];
        uv = uv * 3.7f - glm::vec2(1.3f, 0.6f);
        if (i % 97 == 5) uv.x = 3.0e9f;
        if (i == 200) uv.y = std::numeric_limits<float>::quiet_NaN();
    }
    const auto texture = [](int w, int h, raster::Wrap wrap, int seed) {
        raster::Texture t;
        t.width = w;
        t.height = h;
        t.wrap = wrap;
        t.rgba.resize(size_t(w) * size_t(h) * 4);
        for (int i = 0; i < w * h * 4; ++i)
            t.rgba.mutable_data()[i] = uint8_t((i * 37 + seed * 101) ^ (i >> 3));
        return t;
    };
    s.mesh.textures = {texture(16, 16, raster::Wrap::Repeat, 1), texture(13, 7, raster::Wrap::Clamp, 2)};
    raster::Material a, b, c;
    a.diffuse = {1.0f, 0.9f, 0.8f};
    a.texture = 0;
    a.two_sided = true;
    b.diffuse = {0.7f, 1.0f, 0.6f};
    b.specular = {0.4f, 0.4f, 0.4f};
    b.shininess = 12.0f;
    b.texture = 1;
    c.diffuse = {0.9f, 0.3f, 0.2f};
    c.specular = {1.0f, 1.0f, 1.0f};
    c.shininess = 40.0f;
    c.two_sided = true;
    s.mesh.materials = {a, b, c};
    // Triangles in runs of 1 to 5 of one material; every ninth run is cut
    // out, so the inside of the far side shows.
    std::vector<uint32_t> kept;
    const size_t tris = s.mesh.indices.size() / 3;
    for (size_t t = 0, run = 0; t < tris; ++run) {
        const size_t len = 1 + run % 5;
        for (size_t k = 0; k < len && t < tris; ++k, ++t) {
            if (run % 9 == 4 && (t * 7) % 3 == 0) continue;
            kept.insert(kept.end(), s.mesh.indices.begin() + long(t * 3),
                        s.mesh.indices.begin() + long(t * 3 + 3));
            s.mesh.material_ids.push_back(uint16_t(run % 3));
        }
    }
    s.mesh.indices = kept;
    s.camera = raster::frame_bounds({-1, -1, -1}, {1, 1, 1}, {0.3f, -0.2f, -1}, {0, 1, 0}, 35.0f, size, size);
    s.lights = raster::default_lights();
    return s;
}

struct Rendered {
    raster::GBuffer g;
    raster::ImageRGBA8 image;
};

inline Rendered render(const Scene& s, int threads, bool scalar) {
    raster::ThreadPool pool(threads);
    raster::ClipMesh cm = raster::transform(s.mesh, s.camera, pool);
    Rendered r;
    raster::DrawOptions opt;
    opt.scalar_reference = scalar;
    (void)raster::rasterize(cm, opt, r.g, pool);
    raster::ShadeOptions so;
    so.scalar_reference = scalar;
    so.background = {0.1f, 0.1f, 0.12f, 1.0f};
    raster::shade_phong(cm, r.g, s.lights, so, r.image, pool);
    return r;
}

} // namespace canopy::test
