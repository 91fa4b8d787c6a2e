// The photoreal style: the tree's mesh under Phong lights, textured.
#include <memory>
#include <optional>
#include <string>

#include "cli/options.hpp"
#include "cli/styles.hpp"

namespace canopy::cli {
namespace {

struct PhotoArgs {
    int sides = 0;
    double leaf_thickness = 0.02;
    std::string key_light; // "X,Y,Z" toward the key light, "" = the default
    std::optional<float> ambient;
};

// The photo options of the flags.
scene::PhotoOptions options_from(const PhotoArgs& a) {
    scene::PhotoOptions o;
    o.sides = a.sides;
    o.leaf_thickness = a.leaf_thickness;
    if (!a.key_light.empty()) // checked by number_list(3) while parsing
        parse_numbers(a.key_light, 3, &o.lights.lights[0].vector.x);
    if (a.ambient) o.lights.ambient = glm::vec3(*a.ambient);
    return o;
}

} // namespace

Style photo_style() {
    auto args = std::make_shared<PhotoArgs>();
    Style s;
    s.name = "photo";
    s.help = "photoreal: textured bark and leaves under Phong lights";
    s.kind = scene::Style::Photo;
    s.add_options = [args](CLI::App& app) {
        app.add_option("--photo-sides,--sides", args->sides,
                       "photo: sides of each branch cylinder (0 = the view file's)")
            ->check(CLI::Range(0, 64))
            ->capture_default_str();
        app.add_option("--photo-key-light,--key-light", args->key_light,
                       "photo: direction X,Y,Z toward the key light, world space (default 0.6,0.9,0.7)")
            ->check(number_list(3));
        app.add_option("--photo-ambient,--ambient", args->ambient,
                       "photo: ambient light, a grey level (default a cool grey, 0.22 to 0.26)")
            ->check(CLI::Range(0.0, 1.0));
        app.add_option("--photo-leaf-thickness,--leaf-thickness", args->leaf_thickness,
                       "photo: leaf thickness as a fraction of leaf size (0 = single sheet)")
            ->check(CLI::Range(0.0, 0.5))
            ->capture_default_str();
    };
    s.configure = [args](scene::Scene& sc) -> Status {
        sc.photo = options_from(*args);
        return {};
    };
    return s;
}

} // namespace canopy::cli
