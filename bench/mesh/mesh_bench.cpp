// canopy_mesh_bench: how long io::mesh_to_tree takes to infer leaves and
// branches from a detailed tree mesh: a generated tree (a binary branching
// of 8-sided cylinders, `--depth` levels) with `--leaves` leaf cards (two
// triangles, four own vertices, in the crown near the branch tips), written
// as OBJ text and parsed first (timed apart). Medians of `--rounds`; the
// hanging of leaves on their nearest segment also against the brute-force
// rule on a sample, which must agree.
//
//   canopy_mesh_bench [--leaves 200000] [--depth 11] [--rounds 3]
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/timing.hpp"
#include "io/mesh_tree.hpp"
#include "io/nearest_segment.hpp"
#include "io/obj.hpp"

using namespace canopy;
using bench::Clock;

namespace {

struct Lcg {
    uint64_t s = 12345;
    double next() {
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        return double(s >> 11) * (1.0 / 9007199254740992.0);
    }
};

struct Writer {
    std::string text;
    size_t vertices = 0;
    void v(glm::dvec3 p) {
        char b[96];
        std::snprintf(b, sizeof b, "v %.6f %.6f %.6f\n", p.x, p.y, p.z);
        text += b;
        ++vertices;
    }
    void f(size_t a, size_t b, size_t c) {
        text += "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + "\n";
    }
};

// A cylinder from a to b of radius r, 8 sides, closed.
void cylinder(Writer& w, glm::dvec3 a, glm::dvec3 b, double r) {
    const glm::dvec3 h = glm::normalize(b - a);
    const glm::dvec3 u =
        glm::normalize(glm::cross(std::abs(h.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0), h));
    const glm::dvec3 v = glm::cross(h, u);
    const size_t base = w.vertices + 1;
    static const double c8[8] = {1, 0.7071068, 0, -0.7071068, -1, -0.7071068, 0, 0.7071068};
    static const double s8[8] = {0, 0.7071068, 1, 0.7071068, 0, -0.7071068, -1, -0.7071068};
    for (int end = 0; end < 2; ++end)
        for (int k = 0; k < 8; ++k) w.v((end ? b : a) + r * (c8[k] * u + s8[k] * v));
    for (int k = 0; k < 8; ++k) {
        const size_t k1 = (k + 1) % 8;
        w.f(base + k, base + k1, base + 8 + k1);
        w.f(base + k, base + 8 + k1, base + 8 + k);
    }
    for (int k = 1; k + 1 < 8; ++k) {
        w.f(base, base + k + 1, base + k);
        w.f(base + 8, base + 8 + k, base + 8 + k + 1);
    }
}

std::string tree_obj(int depth, int leaves, size_t* segments) {
    Writer w;
    Lcg r;
    w.text = "o tree\nusemtl Bark\n";
    struct Tip {
        glm::dvec3 p, d;
        double radius;
    };
    std::vector<Tip> level{{{0, 0, 0}, {0, 1, 0}, 0.3}}, tips;
    *segments = 0;
    for (int g = 0; g < depth; ++g) {
        std::vector<Tip> next;
        for (const Tip& t : level) {
            const double len = 2.0 * t.radius / 0.3 + 0.2;
            const glm::dvec3 e = t.p + t.d * len;
            cylinder(w, t.p, e, t.radius);
            ++*segments;
            if (g + 1 == depth) {
                tips.push_back({e, t.d, t.radius});
                continue;
            }
            for (int c = 0; c < 2; ++c) {
                const glm::dvec3 j(r.next() - 0.5, 0.0, r.next() - 0.5);
                next.push_back({e, glm::normalize(t.d + 1.2 * j + glm::dvec3(0, 0.3, 0)), t.radius * 0.72});
            }
        }
        level = std::move(next);
    }
    w.text += "usemtl Leaves\n";
    for (int i = 0; i < leaves; ++i) {
        const Tip& t = tips[size_t(r.next() * double(tips.size()))];
        const glm::dvec3 c = t.p + glm::dvec3(r.next() - 0.5, r.next() - 0.5, r.next() - 0.5) * 0.8;
        const glm::dvec3 a(r.next() - 0.5, r.next() * 0.2, r.next() - 0.5),
            b(r.next() - 0.5, 0.3, r.next() - 0.5);
        const size_t base = w.vertices + 1;
        w.v(c);
        w.v(c + a * 0.1);
        w.v(c + (a + b) * 0.1);
        w.v(c + b * 0.1);
        w.f(base, base + 1, base + 2);
        w.f(base, base + 2, base + 3);
    }
    return w.text;
}

} // namespace

int main(int argc, char** argv) {
    int leaves = 200000, depth = 11, rounds = 3;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string k = argv[i];
        const int v = std::atoi(argv[i + 1]);
        if (k == "--leaves")
            leaves = v;
        else if (k == "--depth")
            depth = v;
        else if (k == "--rounds")
            rounds = v;
        else {
            std::fprintf(stderr, "usage: canopy_mesh_bench [--leaves N] [--depth D] [--rounds R]\n");
            return 2;
        }
    }
    if (leaves < 1 || depth < 1 || depth > 16 || rounds < 1) return 2;
    size_t cylinders = 0;
    const std::string text = tree_obj(depth, leaves, &cylinders);
    std::vector<double> parse_ms, infer_ms;
    Result<io::MeshTree> tree = make_error(ErrorKind::Internal, "not run");
    for (int k = 0; k < rounds; ++k) {
        const auto t0 = Clock::now();
        auto scene = io::parse_obj(text, "generated.obj", {});
        const auto t1 = Clock::now();
        if (!scene) {
            std::fprintf(stderr, "%s\n", scene.error().to_string().c_str());
            return 1;
        }
        tree = io::mesh_to_tree(*scene, {});
        const auto t2 = Clock::now();
        if (!tree) {
            std::fprintf(stderr, "%s\n", tree.error().to_string().c_str());
            return 1;
        }
        parse_ms.push_back(bench::ms_between(t0, t1));
        infer_ms.push_back(bench::ms_between(t1, t2));
    }
    // The grid's parents against the brute-force rule, on every 97th leaf's
    // base point (the rule is the same function of a point).
    const auto& segs = tree->tree.segments;
    const io::SegmentGrid grid = io::build_segment_grid(segs);
    std::vector<uint32_t> seen;
    size_t sampled = 0, differ = 0;
    for (size_t i = 0; i < tree->tree.leaves.size(); i += 97, ++sampled) {
        const glm::dvec3 p = tree->tree.leaves[i].position;
        differ +=
            io::nearest_segment(grid, segs, p, seen).segment != io::nearest_segment_brute(segs, p).segment;
    }
    std::printf("canopy_mesh_bench: %d leaf cards, %zu cylinders (%zu bytes of OBJ); %d rounds, medians\n",
                leaves, cylinders, text.size(), rounds);
    std::printf("parse_obj      %9.1f ms\n", bench::median(parse_ms));
    std::printf("mesh_to_tree   %9.1f ms   (%zu leaves, %zu segments in %zu bark parts)\n",
                bench::median(infer_ms), tree->tree.leaves.size(), segs.size(), tree->bark_parts);
    std::printf("nearest segment, grid vs every segment: %zu of %zu sampled leaves differ\n", differ,
                sampled);
    return differ == 0 ? 0 : 1;
}
