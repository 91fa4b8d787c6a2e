// raster/mesh: the triangles the rasterizer draws, and their materials.
//
// Vertices are indexed (three indices per triangle, GL style): positions,
// and optionally normals and uvs with one entry per vertex. Each triangle
// carries an object id (what the id buffer shows: a leaf group, a branch) and
// a material index. The rasterizer knows nothing of trees: an "object" is any
// number the caller chooses, 0 meaning "empty".
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

namespace canopy::raster {

enum class Wrap : uint8_t { Repeat, Clamp };

// A texture's bytes, shared by the copies of a texture until one of them
// writes (copy on write). A mesh is copied whole where a style needs its own
// ids or materials (the blob style's scene, a posed mesh), and its textures
// are most of its memory: the copies then cost no second set of pixels.
// Reading never copies; mutable_data(), resize and assign first make the
// bytes this texture's own (writes are spelled out, so a read through a
// non-const texture cannot copy by accident). Not for concurrent writers (a
// texture is written while it is made, read while it is drawn).
class TexelBuffer {
  public:
    TexelBuffer() = default;
    TexelBuffer(std::vector<uint8_t> bytes) // implicit, as the vector it was
        : bytes_(std::make_shared<std::vector<uint8_t>>(std::move(bytes))) {}
    TexelBuffer(std::initializer_list<uint8_t> bytes) : TexelBuffer(std::vector<uint8_t>(bytes)) {}

    size_t size() const { return bytes_ ? bytes_->size() : 0; }
    bool empty() const { return size() == 0; }
    const uint8_t* data() const { return bytes_ ? bytes_->data() : nullptr; }
    const uint8_t& operator[](size_t i) const { return (*bytes_)[i]; }
    const std::vector<uint8_t>& bytes() const {
        static const std::vector<uint8_t> none;
        return bytes_ ? *bytes_ : none;
    }
    // Whether another texture shares these bytes (for tests and memory figures).
    bool shared() const { return bytes_ && bytes_.use_count() > 1; }

    uint8_t* mutable_data() { return own().data(); }
    void resize(size_t n) { own().resize(n); }
    template <class It>
    void assign(It first, It last) {
        own().assign(first, last);
    }
    bool operator==(const TexelBuffer& o) const { return bytes() == o.bytes(); }
    // The bytes as the caller's vector (moved out when no other texture
    // shares them); this buffer is left empty.
    std::vector<uint8_t> take() {
        std::vector<uint8_t> v;
        if (bytes_) v = bytes_.use_count() == 1 ? std::move(*bytes_) : *bytes_;
        bytes_.reset();
        return v;
    }

  private:
    std::vector<uint8_t>& own() {
        if (!bytes_)
            bytes_ = std::make_shared<std::vector<uint8_t>>();
        else if (bytes_.use_count() > 1)
            bytes_ = std::make_shared<std::vector<uint8_t>>(*bytes_);
        return *bytes_;
    }
    std::shared_ptr<std::vector<uint8_t>> bytes_;
};

// An 8-bit RGBA texture. Rows are stored top first, as image files are; uv
// (0,0) is the bottom-left corner, as OBJ and GL define it (v grows upward).
struct Texture {
    int width = 0;
    int height = 0;
    TexelBuffer rgba; // width*height*4, first row is the top of the image
    Wrap wrap = Wrap::Repeat;
};

struct Material {
    glm::vec3 diffuse{0.8f, 0.8f, 0.8f}; // multiplied by the texture when there is one
    glm::vec3 specular{0.0f};
    float shininess = 32.0f;   // Phong exponent
    int texture = -1;          // index into Mesh::textures, -1 = none
    float alpha_cutoff = 0.0f; // texels with alpha < cutoff are not drawn (0 = off)
    bool two_sided = false;    // back faces lit with the flipped normal
};

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;     // per vertex, or empty (flat: the face normal)
    std::vector<glm::vec2> uvs;         // per vertex, or empty
    std::vector<uint32_t> indices;      // 3 per triangle
    std::vector<uint32_t> object_ids;   // per triangle, or empty (every triangle is object 1)
    std::vector<uint16_t> material_ids; // per triangle, or empty (material 0)
    std::vector<Material> materials;    // empty = one default material
    std::vector<Texture> textures;

    size_t triangle_count() const { return indices.size() / 3; }
    uint32_t object_of(size_t tri) const { return object_ids.empty() ? 1u : object_ids[tri]; }
    uint16_t material_of(size_t tri) const { return material_ids.empty() ? uint16_t(0) : material_ids[tri]; }
};

} // namespace canopy::raster
