#include "scene/load_scene.hpp"

#include <algorithm>
#include <cmath>

#include "core/text.hpp"
#include "raster/dmath.hpp"
#include "raster/limits.hpp"
#include "raster/samples.hpp"

namespace canopy::scene {
namespace {

Error bad(const std::string& m) {
    return make_error(ErrorKind::InvalidInput, "scene: " + m);
}

std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
}

Status range(const char* name, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi))
        return bad(std::string(name) + " " + num(v) + " is outside " + num(lo) + ".." + num(hi));
    return {};
}

} // namespace

glm::dvec3 direction_from(double azimuth_deg, double elevation_deg) {
    double sa, ca, se, ce;
    dmath::sincos(dmath::radians(azimuth_deg), &sa, &ca);
    dmath::sincos(dmath::radians(elevation_deg), &se, &ce);
    return {ce * sa, se, ce * ca};
}

void angles_of(glm::dvec3 dir, double& azimuth, double& elevation) {
    azimuth = dmath::atan2(dir.x, dir.z) * (180.0 / dmath::kPi);
    elevation = dmath::atan2(dir.y, std::sqrt(dir.x * dir.x + dir.z * dir.z)) * (180.0 / dmath::kPi);
}

DrawContext LoadedScene::draw() const {
    DrawContext ctx;
    ctx.tree = &tree();
    ctx.camera = camera;
    if (mesh) {
        ctx.mesh = &mesh->tree.mesh;
        ctx.mesh_triangle_leaf = &mesh->tree.triangle_leaf;
        ctx.mesh_triangle_segment = &mesh->tree.triangle_segment;
    } else {
        ctx.preset = grown->preset;
        ctx.division_diameter = grown->division_diameter;
    }
    return ctx;
}

float framing_points(const plant::TreeModel& model, std::vector<glm::vec3>& pts) {
    float pad = 0.0f;
    for (const auto& seg : model.segments) {
        pts.emplace_back(seg.start);
        pts.emplace_back(seg.end);
        pad = std::max(pad, float(seg.radius_start));
    }
    for (const auto& leaf : model.leaves) {
        pts.emplace_back(leaf.position);
        pad = std::max(pad, float(leaf.size));
    }
    for (const auto& p : model.polygon_points) pts.emplace_back(p);
    return pad;
}

Status validate_scene(const Scene& s) {
    const int max_side = raster::limits::kMaxTargetSize;
    if (s.width < 1 || s.height < 1 || s.width > max_side || s.height > max_side)
        return bad("size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                   ": each side must be 1 to " + std::to_string(max_side));
    if (s.camera.azimuth)
        if (Status st = range("camera.azimuth", *s.camera.azimuth, -360.0, 360.0); !st) return st;
    if (s.camera.elevation)
        if (Status st = range("camera.elevation", *s.camera.elevation, -89.0, 89.0); !st) return st;
    if (Status st = range("camera.fov", s.camera.fov, 5.0, 120.0); !st) return st;
    if (Status st = range("camera.margin", s.camera.margin, 0.5, 4.0); !st) return st;
    if (Status st = range("max_work", s.max_work, 0.0, kMaxMaxWork); !st) return st;
    if (!raster::valid_sample_count(s.samples))
        return bad("samples " + std::to_string(s.samples) + ": must be 1, 4, 8 or 16");
    if (s.tree.steps != -1)
        if (Status st = range("tree.steps", s.tree.steps, 0, 1000); !st) return st;
    if (Status st = range("photo.sides", s.photo.sides, 0, 64); !st) return st;
    if (Status st = range("photo.leaf_thickness", s.photo.leaf_thickness, 0.0, 0.5); !st) return st;
    for (int c = 0; c < 4; ++c)
        if (Status st = range("background", s.background[c], 0.0, 1.0); !st) return st;
    const int sources = int(!s.tree.file.empty()) + int(!s.mesh.file.empty()) + int(!s.tree.preset.empty());
    if (sources > 1)
        return make_error(ErrorKind::InvalidInput,
                          "give one tree: a preset, an L-system file or a mesh, not " +
                              std::to_string(sources));
    if (const auto& p = s.regions.painting_image;
        p && (p->width < 1 || p->height < 1 || p->pixels.size() != size_t(p->width) * size_t(p->height) * 4))
        return bad("regions.painting_image: " + std::to_string(p->width) + "x" + std::to_string(p->height) +
                   " with " + std::to_string(p->pixels.size()) + " bytes is not an RGBA image");
    // A view file belongs to an L-system file: a preset has its own view and
    // a mesh has none, so one given with them would be ignored in silence.
    if (!s.tree.view_file.empty() && s.tree.file.empty())
        return make_error(ErrorKind::InvalidInput,
                          "--view-file '" + quote_input(s.tree.view_file) +
                              "' needs an L-system file (.l); " +
                              (s.mesh.file.empty() ? "a preset brings its own view" : "a mesh has no view"));
    return {};
}

Result<std::unique_ptr<LoadedScene>> load_scene(const Scene& s) {
    if (Status st = validate_scene(s); !st) return st.error();
    auto out = std::make_unique<LoadedScene>();
    glm::dvec3 dir{0.0, 0.0, 1.0};
    if (!s.mesh.file.empty()) {
        auto m = load_mesh(s.mesh);
        if (!m) return m.error();
        out->mesh = std::move(*m);
        out->warnings = out->mesh->scene.warnings;
        out->warnings.insert(out->warnings.end(), out->mesh->warnings.begin(), out->mesh->warnings.end());
        out->name = s.mesh.file == "-" ? "<stdin>" : s.mesh.file;
        if (out->mesh->tree.mesh.indices.empty())
            return make_error(ErrorKind::InvalidInput, "the mesh has no triangles", out->name);
    } else {
        auto src = load_tree(s.tree);
        if (!src) return src.error();
        out->grown = std::move(*src);
        for (const std::string& w : out->grown->tree.warnings)
            out->warnings.push_back(make_error(ErrorKind::InvalidInput, w));
        dir = out->grown->camera_direction;
        out->name = out->grown->name;
    }
    const plant::TreeModel& model = out->tree();
    if (!out->mesh && plant::bounds_of(model).empty)
        return make_error(ErrorKind::InvalidInput, out->name + ": the tree has no geometry");
    if (s.camera.azimuth || s.camera.elevation) {
        // Start from the source's own direction for whichever angle is not given.
        double az, el;
        angles_of(dir, az, el);
        dir = direction_from(s.camera.azimuth.value_or(az), s.camera.elevation.value_or(el));
    }
    out->direction = dir;
    // Frame what is drawn: a mesh's vertices, or segment ends and leaves
    // padded by the largest leaf and branch.
    std::vector<glm::vec3>& pts = out->frame_points;
    float pad = 0.0f;
    if (out->mesh) {
        const raster::Mesh& m = out->mesh->tree.mesh;
        pts.reserve(m.indices.size());
        for (uint32_t i : m.indices) pts.push_back(m.positions[i]); // only what triangles use
    } else {
        pad = framing_points(model, pts);
    }
    out->frame_pad = pad;
    if (Status st = raster::check_frameable(pts, pad); !st)
        return make_error(ErrorKind::InvalidInput, st.error().message, out->name);
    out->camera = raster::frame_points(pts, pad, -glm::vec3(dir), glm::vec3(0, 1, 0), float(s.camera.fov),
                                       s.width, s.height, float(s.camera.margin));
    return out;
}

} // namespace canopy::scene
