// canopy info: what Canopy read from a mesh file (counts, names, bound
// textures, leaves and branches it inferred, warnings), as text or --json.
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>

#include <toml++/toml.h>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/mesh_source.hpp"
#include "raster/image.hpp"

namespace canopy::cli {
namespace {

// A display colour as #rrggbb, by the byte the renderer would write.
std::string hex_colour(glm::vec3 c) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", raster::to_u8(c.r), raster::to_u8(c.g),
                  raster::to_u8(c.b));
    return buf;
}

struct InfoArgs {
    scene::MeshSpec mesh;
    bool json = false;
};

int run_info(const InfoArgs& a) {
    auto m = scene::load_mesh(a.mesh);
    if (!m) return report(m.error());
    const io::ObjScene& s = m->scene;
    const io::MeshTree& t = m->tree;
    std::vector<Error> warnings = s.warnings;
    warnings.insert(warnings.end(), m->warnings.begin(), m->warnings.end());
    size_t dropped = s.warnings_dropped;
    int max_gen = 0;
    for (const auto& seg : t.tree.segments) max_gen = std::max(max_gen, seg.generation);

    if (a.json) {
        toml::array groups, objects, materials, warns;
        for (const auto& g : s.group_names) groups.push_back(g);
        for (const auto& o : s.object_names) objects.push_back(o);
        for (size_t i = 0; i < s.materials.size(); ++i) {
            size_t tris = 0, leaf = 0;
            for (size_t tri = 0; tri < s.mesh.triangle_count(); ++tri)
                if (s.mesh.material_of(tri) == i) {
                    ++tris;
                    leaf += t.triangle_is_leaf[tri];
                }
            toml::table mt{{"name", s.materials[i].mtl.name},
                           {"defined", s.materials[i].defined},
                           {"kd_space", io::kd_space_name(s.materials[i].mtl.kd_space)},
                           {"colour", hex_colour(s.mesh.materials[i].diffuse)},
                           {"triangles", int64_t(tris)},
                           {"leaf_triangles", int64_t(leaf)}};
            if (i < m->textures.size() && !m->textures[i].file.empty()) {
                mt.insert("texture", m->textures[i].file);
                mt.insert("texture_from", m->textures[i].from);
            }
            materials.push_back(std::move(mt));
        }
        for (const auto& w : warnings) warns.push_back(w.to_string());
        toml::table root{{"file", a.mesh.file},
                         {"positions", int64_t(s.position_count)},
                         {"texcoords", int64_t(s.texcoord_count)},
                         {"normals", int64_t(s.normal_count)},
                         {"vertices", int64_t(s.mesh.positions.size())},
                         {"faces", int64_t(s.face_count)},
                         {"triangles", int64_t(s.mesh.triangle_count())},
                         {"objects", std::move(objects)},
                         {"groups", std::move(groups)},
                         {"materials", std::move(materials)},
                         {"leaves", int64_t(t.tree.leaves.size())},
                         {"leaf_triangles", int64_t(t.leaf_triangles)},
                         {"bark_triangles", int64_t(t.bark_triangles)},
                         {"bark_parts", int64_t(t.bark_parts)},
                         {"branch_segments", int64_t(t.tree.segments.size())},
                         {"max_generation", max_gen},
                         {"warnings", std::move(warns)},
                         {"warnings_dropped", int64_t(dropped)}};
        std::ostringstream out;
        out << toml::json_formatter{root};
        std::printf("%s\n", out.str().c_str());
        return kExitOk;
    }
    std::printf("file:       %s\n", a.mesh.file.c_str());
    std::printf("vertices:   %u positions, %u texcoords, %u normals -> %zu unified\n", s.position_count,
                s.texcoord_count, s.normal_count, s.mesh.positions.size());
    std::printf("triangles:  %zu (from %u faces)\n", s.mesh.triangle_count(), s.face_count);
    std::printf("objects:    %zu\n", s.object_names.size());
    for (const auto& o : s.object_names) std::printf("  '%s'\n", o.c_str());
    std::printf("groups:     %zu\n", s.group_names.size());
    for (const auto& g : s.group_names) std::printf("  '%s'\n", g.c_str());
    std::printf("materials:  %zu\n", s.materials.size());
    for (size_t i = 0; i < s.materials.size(); ++i) {
        const auto& b = i < m->textures.size() ? m->textures[i] : io::BoundTexture{};
        std::printf("  '%s'%s colour %s (Kd %s)%s%s%s\n", s.materials[i].mtl.name.c_str(),
                    s.materials[i].defined ? "" : " (undefined)",
                    hex_colour(s.mesh.materials[i].diffuse).c_str(),
                    io::kd_space_name(s.materials[i].mtl.kd_space), b.file.empty() ? "" : " texture ",
                    b.file.c_str(), b.from.empty() ? "" : (" (" + b.from + ")").c_str());
    }
    std::printf("leaves:     %zu (%zu triangles)\n", t.tree.leaves.size(), t.leaf_triangles);
    std::printf("branches:   %zu segments in %zu bark parts (%zu triangles), generations 1..%d\n",
                t.tree.segments.size(), t.bark_parts, t.bark_triangles, max_gen);
    std::printf("warnings:   %zu\n", warnings.size() + dropped);
    for (const auto& w : warnings) std::printf("  %s\n", w.to_string().c_str());
    if (dropped) std::printf("  ... and %zu more\n", dropped);
    return kExitOk;
}

} // namespace

Runner add_info(CLI::App& app) {
    auto a = std::make_shared<InfoArgs>();
    CLI::App* sub =
        app.add_subcommand("info", "What Canopy reads from a mesh: counts, materials, leaves, branches");
    sub->add_option("file", a->mesh.file, "Mesh file (.obj)")->required();
    add_mesh_options(sub, a->mesh);
    sub->add_flag("--json", a->json, "Print JSON");
    return [a] { return run_info(*a); };
}

} // namespace canopy::cli
