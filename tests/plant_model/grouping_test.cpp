#include <catch2/catch.hpp>

#include "helpers.hpp"
#include "plant/clusters.hpp"
#include "plant/grouping.hpp"
#include "plant/turtle.hpp"

using namespace canopy;
using namespace canopy::plant;
using canopy::plant::test::modules;

namespace {

// Widths are diameters (width scale 1). Segments: 0 trunk w4, 1-2 thin branch
// w1, 3 trunk w3, 4 thin branch w0.5, 5 trunk top w1. Leaves: 0 on 0, 1 on 1,
// 2 on 2, 3 and 4 on 4, 5 on 5.
TreeModel hand_tree() {
    auto b = modules("!(4)F~l[!(1)F[~l]F~l]!(3)F[!(0.5)F~l~l]!(1)F~l");
    auto r = interpret(b.string, b.symbols, {});
    REQUIRE(r.ok());
    REQUIRE(r->segments.size() == 6);
    REQUIRE(r->leaves.size() == 6);
    return std::move(r.value());
}

} // namespace

TEST_CASE("grouping: a new group where the diameter crosses below the division diameter", "[grouping]") {
    TreeModel m = hand_tree();
    Grouping g = group_leaves(m, 2.0);
    REQUIRE(g.groups.size() == 4);
    CHECK(g.groups[0].root_segment == 0);
    CHECK(g.groups[0].root_on_structure);
    CHECK(g.groups[0].leaves == std::vector<uint32_t>{0});
    CHECK(g.groups[0].segments.empty());
    CHECK(g.groups[1].root_segment == 1);
    CHECK_FALSE(g.groups[1].root_on_structure);
    CHECK(g.groups[1].generation == 2);
    CHECK(g.groups[1].segments == std::vector<uint32_t>{1, 2});
    CHECK(g.groups[1].leaves == std::vector<uint32_t>{1, 2});
    CHECK(g.groups[2].segments == std::vector<uint32_t>{4});
    CHECK(g.groups[2].leaves == std::vector<uint32_t>{3, 4});
    CHECK(g.groups[3].root_segment == 5);
    CHECK(g.groups[3].generation == 1);
    CHECK(g.groups[3].leaves == std::vector<uint32_t>{5});
    CHECK(g.structure == std::vector<uint32_t>{0, 3});
    for (uint32_t i = 0; i < 4; ++i) CHECK(g.groups[i].id == i + 1);
    CHECK(g.segment_id == std::vector<uint32_t>{5, 2, 2, 6, 3, 4});
    CHECK(g.leaf_id() == std::vector<uint32_t>{1, 2, 2, 3, 3, 4});
    CHECK(g.id_count == 6);
    CHECK(g.groups[1].centre.y == Approx(2.5));
    CHECK(g.groups[1].bounds.min.y == 1.0);
    CHECK(g.groups[1].bounds.max.y == 3.0);
    CHECK(leafy_group_count(g) == 4);
}

TEST_CASE("grouping: a thin ring in a trunk does not cut the structure in two", "[grouping]") {
    // A trunk w4, a ring of it w1 (a mesh's noisy radius), then w3 again and
    // a thin twig w0.5 with leaves. The ring carries the w3 above it.
    auto b = modules("!(4)F!(1)F!(3)F[!(0.5)F~l~l]!(2.5)F~l");
    auto r = interpret(b.string, b.symbols, {});
    REQUIRE(r.ok());
    REQUIRE(r->segments.size() == 5);
    CHECK(carried_diameters(*r) == std::vector<double>{4.0, 3.0, 3.0, 0.5, 2.5});
    Grouping g = group_leaves(*r, 2.0);
    CHECK(g.structure == std::vector<uint32_t>{0, 1, 2, 4}); // the whole trunk
    REQUIRE(g.groups.size() == 2);
    CHECK(g.groups[0].segments == std::vector<uint32_t>{3});
    CHECK(g.groups[0].leaves == std::vector<uint32_t>{0, 1});
    CHECK(g.groups[1].root_on_structure);
    // Relative to the tree: 0.35 of its thickest branch.
    CHECK(default_division_diameter(*r) == kDefaultDivisionFraction * 4.0);
    CHECK(default_division_diameter(TreeModel{}) == 0.0);
}

TEST_CASE("grouping: thresholds at the extremes", "[grouping]") {
    TreeModel m = hand_tree();
    SECTION("everything is structure: one group per leafy segment") {
        Grouping g = group_leaves(m, 0.1);
        CHECK(g.structure.size() == 6);
        REQUIRE(g.groups.size() == 5);
        CHECK(g.groups[3].leaves == std::vector<uint32_t>{3, 4});
        CHECK(g.id_count == 11);
    }
    SECTION("nothing is structure: one group") {
        Grouping g = group_leaves(m, 10.0);
        CHECK(g.structure.empty());
        REQUIRE(g.groups.size() == 1);
        CHECK(g.groups[0].leaves.size() == 6);
        CHECK(g.groups[0].segments.size() == 6);
        CHECK(g.id_count == 1);
    }
    SECTION("diameter equal to the division diameter is structure") {
        Grouping g = group_leaves(m, 1.0);
        CHECK(g.structure == std::vector<uint32_t>{0, 1, 2, 3, 5});
        CHECK(g.groups.size() == 5);
    }
    SECTION("empty model") {
        Grouping g = group_leaves(TreeModel{}, 1.0);
        CHECK(g.groups.empty());
        CHECK(g.id_count == 0);
    }
}

TEST_CASE("clusters by generation: leaves under one branch of generation g", "[clusters]") {
    TreeModel m = hand_tree();
    CHECK(axis_roots(m) == std::vector<uint32_t>{0, 1, 1, 0, 4, 0});
    Clusters c = cluster_leaves(m);
    REQUIRE(c.levels[0].size() == 1);
    CHECK(c.levels[0][0].leaves.size() == 6);
    CHECK(c.levels[0][0].root_segment == 0);
    REQUIRE(c.levels[1].size() == 3);
    CHECK(c.levels[1][0].root_segment == 0);
    CHECK(c.levels[1][0].generation == 1);
    CHECK(c.levels[1][0].leaves == std::vector<uint32_t>{0, 5});
    const LeafCluster& b = c.levels[1][1];
    CHECK(b.root_segment == 1);
    CHECK(b.generation == 2);
    CHECK(b.level == 2);
    CHECK(b.leaves == std::vector<uint32_t>{1, 2});
    CHECK(b.centre.x == Approx(0).margin(1e-12));
    CHECK(b.centre.y == Approx(2.5));
    CHECK(b.radius == Approx(1.5));
    CHECK(b.rms_radius == Approx(0.5));
    CHECK(b.path_min == 2.0);
    CHECK(b.path_max == 3.0);
    CHECK(c.levels[1][2].leaves == std::vector<uint32_t>{3, 4});
    CHECK(c.leaf_cluster[1] == std::vector<uint32_t>{0, 1, 1, 2, 2, 0});
    // No generation 3 or 4 here: the same clusters as level 2.
    CHECK(c.levels[3].size() == 3);
    CHECK(c.levels[3][1].level == 4);
}

TEST_CASE("clusters: a deeper tree splits at each level", "[clusters]") {
    // Two gen-2 branches, each with two gen-3 twigs holding one leaf each.
    auto b = modules("F[+F[+F~l][-F~l]][-F[+F~l][-F~l]]");
    auto r = interpret(b.string, b.symbols, {});
    REQUIRE(r.ok());
    Clusters c = cluster_leaves(r.value());
    CHECK(c.levels[0].size() == 1);
    CHECK(c.levels[1].size() == 2);
    CHECK(c.levels[2].size() == 4);
    CHECK(c.levels[3].size() == 4);
    CHECK(c.levels[1][1].leaves == std::vector<uint32_t>{2, 3});
}
