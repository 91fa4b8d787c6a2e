#include "cli/test_scene.hpp"

#include "raster/primitives.hpp"

namespace canopy::cli {

raster::Mesh test_scene_mesh() {
    raster::Mesh sphere = raster::uv_sphere(48, 96, 1.0f, glm::vec3(0.0f, 1.0f, 0.0f));
    raster::Material red;
    red.diffuse = glm::vec3(0.85f, 0.25f, 0.2f);
    red.specular = glm::vec3(1.0f);
    red.shininess = 40.0f;
    sphere.materials.push_back(red);

    raster::Mesh ground = raster::grid(8, 8, -4.0f, -4.0f, 4.0f, 4.0f);
    // The grid lies in z = 0 facing +z; stand it up as the y = 0 floor facing +y.
    for (auto& p : ground.positions) p = glm::vec3(p.x, 0.0f, -p.y);
    for (auto& n : ground.normals) n = glm::vec3(0.0f, 1.0f, 0.0f);
    raster::Texture checker;
    checker.width = checker.height = 64;
    checker.rgba.resize(64 * 64 * 4);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            bool dark = ((x / 8) + (y / 8)) % 2 == 0;
            uint8_t* p = checker.rgba.mutable_data() + size_t(y * 64 + x) * 4;
            p[0] = dark ? 70 : 200;
            p[1] = dark ? 90 : 210;
            p[2] = dark ? 80 : 190;
            p[3] = 255;
        }
    ground.textures.push_back(checker);
    raster::Material floor;
    floor.diffuse = glm::vec3(1.0f);
    floor.texture = 0;
    floor.two_sided = true;
    ground.materials.push_back(floor);
    ground.object_ids.assign(ground.triangle_count(), 2);

    raster::append(sphere, ground);
    return sphere;
}

raster::Camera test_scene_camera(int width, int height) {
    return raster::look_at(glm::vec3(3.2f, 2.6f, 4.4f), glm::vec3(0.0f, 0.7f, 0.0f),
                           glm::vec3(0.0f, 1.0f, 0.0f), 35.0f, width, height, 0.5f, 30.0f);
}

} // namespace canopy::cli
