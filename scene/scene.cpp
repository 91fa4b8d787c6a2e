#include "scene/scene.hpp"

namespace canopy::scene {

const char* style_name(Style style) {
    switch (style) {
    case Style::Photo:
        return "photo";
    case Style::Blobs:
        return "blobs";
    case Style::Regions:
        return "regions";
    }
    return "?";
}

std::optional<Style> style_from_name(std::string_view name) {
    for (Style s : {Style::Photo, Style::Blobs, Style::Regions})
        if (name == style_name(s)) return s;
    return std::nullopt;
}

} // namespace canopy::scene
