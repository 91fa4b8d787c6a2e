// npr/regions/slf: the five shading layer functions (Akagi et al. §3.2).
//
// Each SLF gives every leaf one scalar per generation g = 1..4, in [0, 1]
// (0 dark, 1 light); a layer mixes them with per-generation weights W1..W4
// (see region_options.hpp). Everything here is per leaf, not per pixel, so a
// frame costs one pass over the leaves and a lookup per pixel. Definitions
// (where the paper leaves a choice, the choice is written here):
//   diffuse    f = (1 + n.L) / 2, n = the leaf's blade normal turned to the
//              side the camera sees (leaves are double-sided); the same for
//              every g. Half-Lambert, so the unlit side keeps a gradient.
//   spherical  N_g = sum over clusters j of generation g of
//              V_ij * exp(-(|V_ij|/R_j)^2 / 2), V_ij = L_i - C_j (eqs. 2-3;
//              clusters beyond limits::kSphericalCutoffRadii radii skipped);
//              f_g = (1 + N_g/|N_g| . L) / 2 (eqs. 4-5, weights applied by
//              the layer). |N_g| = 0 falls back to the diffuse normal.
//   centre     f_g = |L_i - C| / MaxL, C and MaxL = largest |L - C| of the
//              leaf's own cluster at g (eq. 6); dark at the centre. MaxL = 0
//              (one leaf) gives 1.
//   age        f_g = 1 - (DL_i - MinDL) / (MaxDL - MinDL), DL = path length
//              to the root (eq. 7); g = 1 over the whole tree, g > 1 over the
//              leaf's cluster at g (leaves with a common parent branch);
//              young (outer) leaves light. MaxDL = MinDL gives 1.
//   view       (eq. 8, garbled in the paper; our formula)
//              f_g = (MaxD - D_i) / (MaxD - MinD), D = the leaf's depth
//              along the camera's viewing direction, min/max over the
//              leaf's cluster at g (the whole tree at g = 1, as age);
//              near leaves light. MaxD = MinD gives 1.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "plant/clusters.hpp"
#include "plant/tree_model.hpp"
#include "raster/camera.hpp"

namespace canopy::npr::regions {

enum class Slf : uint8_t { Diffuse, Spherical, Centre, Age, View };
inline constexpr int kSlfCount = 5;
inline constexpr int kGenerations = plant::kClusterLevels; // 4

// "diffuse", "spherical", "centre", "age", "view" (file keys, pass names).
std::string_view slf_name(Slf s);

// Per SLF, per generation (index g - 1), per leaf.
using SlfGenerations = std::array<std::vector<float>, kGenerations>;
struct SlfTable {
    size_t leaves = 0;
    std::array<SlfGenerations, kSlfCount> values;
    float at(Slf s, int g, size_t leaf) const { return values[size_t(s)][size_t(g - 1)][leaf]; }
};

// Unit vector toward the light from latitude (degrees above the horizon,
// +y up) and longitude (degrees around +y, 0 = +z, 90 = +x) (paper §4.2).
// When `camera` is given the longitude is measured from the camera's side
// instead: 0 = from behind the viewer, positive = to the viewer's right, so
// a style keeps its light wherever the camera goes.
glm::dvec3 light_direction(double latitude_deg, double longitude_deg, const raster::Camera* camera = nullptr);

std::vector<float> slf_diffuse(const plant::TreeModel& model, glm::dvec3 light, glm::dvec3 eye);
SlfGenerations slf_spherical(const plant::TreeModel& model, const plant::Clusters& clusters,
                             glm::dvec3 light);
SlfGenerations slf_centre(const plant::TreeModel& model, const plant::Clusters& clusters);
SlfGenerations slf_age(const plant::TreeModel& model, const plant::Clusters& clusters);
SlfGenerations slf_view(const plant::TreeModel& model, const plant::Clusters& clusters,
                        const raster::Camera& camera);

// What the SLFs are made of that does not depend on the light: the blade
// normal each leaf shows the eye, the spherical normal per generation (the
// Gaussian sum over clusters, most of the SLF work), and the centre, age and
// view values. Prepared once per eye; a new light then costs a dot product
// per leaf and generation.
struct SlfBasis {
    size_t leaves = 0;
    std::vector<glm::dvec3> seen;                                // per leaf, unit
    std::array<std::vector<glm::dvec3>, kGenerations> spherical; // [g - 1][leaf], unit
    SlfGenerations centre, age, view;
};

SlfBasis slf_basis(const plant::TreeModel& model, const plant::Clusters& clusters,
                   const raster::Camera& camera);

// The part of the basis no camera changes. Leaves turn toward the eye about
// their bases (facing.hpp), so their positions, path lengths and clusters
// stay, and with them the spherical sums (but for the rare leaf whose sum
// vanishes, which falls back to its blade normal), centre and age. A shot
// whose shading tree stays the same (a still tree, or wind with the SLFs on
// the rest pose) makes it once instead of every frame.
struct SlfFixed {
    size_t leaves = 0;
    // [g - 1][leaf]: N_g / |N_g|, or where fallback[g - 1][leaf] the raw sum
    // N_g (|N_g| <= 1e-12), whose normal depends on the leaf's facing.
    std::array<std::vector<glm::dvec3>, kGenerations> spherical;
    std::array<std::vector<uint8_t>, kGenerations> fallback;
    SlfGenerations centre, age;
};
SlfFixed slf_fixed(const plant::TreeModel& model, const plant::Clusters& clusters);

// The basis of `faced` (the tree as faced for `camera`) from the fixed part
// of the same leaves: the same values as slf_basis(faced, clusters, camera).
SlfBasis slf_basis(const SlfFixed& fixed, const plant::TreeModel& faced, const plant::Clusters& clusters,
                   const raster::Camera& camera);

// The five SLFs under `light`: the same values as compute_slfs.
SlfTable slfs_for_light(const SlfBasis& basis, glm::dvec3 light);
// The same into `out`, reusing its memory (a repeated frame allocates nothing).
void slfs_for_light(const SlfBasis& basis, glm::dvec3 light, SlfTable& out);

// All five (the diffuse values repeated for each g).
SlfTable compute_slfs(const plant::TreeModel& model, const plant::Clusters& clusters, glm::dvec3 light,
                      const raster::Camera& camera);

} // namespace canopy::npr::regions
