// Small canonical scenes shared by the golden, thread and SIMD-target tests.
#pragma once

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
