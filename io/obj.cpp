// io/obj: implementation (see obj.hpp). Two passes: the statements are read
// into plain arrays (indices resolved and checked as they come), then faces
// are triangulated and their corners unified into the mesh.
#include "io/obj.hpp"

#include "core/number.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>

#include "core/text.hpp"
#include "io/limits.hpp"

namespace canopy::io {
namespace {

using text::next_token;
using text::parse_float;

// "v: '1e39' is out of float range".
std::string bad_number(const char* key, std::string_view token) {
    return std::string(key) + ": '" + quote_input(token) + "' " +
           number_status_text(canopy::parse_float(token).status);
}
using text::trim;

struct Corner {
    int32_t v = -1, vt = -1, vn = -1; // 0-based; -1 = none
};

struct Face {
    uint32_t first = 0, count = 0; // into corners
    uint32_t group = 0, object = 0, material = 0;
    uint32_t smooth = 0; // smoothing group, 0 = off
};

// Names numbered in order of first use by a face.
struct NameTable {
    std::vector<std::string> names;
    std::map<std::string, uint32_t> index;
    std::string current;
    int64_t current_index = -1; // -1: not yet used by a face

    void set(std::string_view name) {
        current.assign(name);
        current_index = -1;
    }
    // Index of the current name; false if a new one would pass `limit`.
    bool use(uint32_t limit, uint32_t* out) {
        if (current_index < 0) {
            auto it = index.find(current);
            if (it == index.end()) {
                if (names.size() >= limit) return false;
                it = index.emplace(current, uint32_t(names.size())).first;
                names.push_back(current);
            }
            current_index = it->second;
        }
        *out = uint32_t(current_index);
        return true;
    }
};

struct Parser {
    Parser(const std::string& f, const MtlReader& r, ObjScene& o) : file(f), read_mtl(r), out(o) {}
    const std::string& file;
    const MtlReader& read_mtl;
    ObjScene& out;

    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> uvs;
    std::vector<glm::vec3> vcolors; // per position
    bool any_color = false;
    std::vector<Corner> corners;
    std::vector<Face> faces;
    NameTable groups, objects, materials;
    std::vector<int> material_first_line; // per material index
    uint32_t smooth = 0;
    std::map<std::string, MtlMaterial> library; // first definition of each name wins
    std::set<std::string> warned_keywords;
    int libraries_read = 0;

    void warn(std::string msg, int line) {
        if (out.warnings.size() < limits::kMaxWarnings)
            out.warnings.push_back(make_error(ErrorKind::InvalidInput, std::move(msg), file, line));
        else
            ++out.warnings_dropped;
    }
    Error fail(ErrorKind kind, std::string msg, int line) const {
        return make_error(kind, std::move(msg), file, line);
    }

    // Reads the numbers of a "v"/"vt"/"vn" line; false on a malformed one.
    static bool numbers(std::string_view rest, float* vals, int max, int* n, std::string_view* bad) {
        *n = 0;
        for (std::string_view tok = next_token(&rest); !tok.empty(); tok = next_token(&rest)) {
            if (*n == max) {
                *bad = tok;
                return false;
            }
            if (!parse_float(tok, &vals[*n])) {
                *bad = tok;
                return false;
            }
            ++*n;
        }
        return true;
    }

    // One index of a face corner: 1-based, or negative relative to `count`.
    // *in_range is false (and the status ok) for a well-formed index outside
    // the list, so the caller decides whether that is fatal.
    Status index(std::string_view tok, uint32_t count, const char* what, const char* plural, int line,
                 int32_t* out_index, bool* in_range, std::string* why) const {
        long long v = 0;
        auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
        if (tok.empty() || ec != std::errc() || p != tok.data() + tok.size())
            return fail(ErrorKind::InvalidInput,
                        std::string("malformed ") + what + " index '" + quote_input(tok) + "'", line);
        *in_range = false;
        if (v == 0) {
            *why = std::string(what) + " index 0 is invalid (OBJ indices start at 1)";
            return {};
        }
        long long r = v > 0 ? v - 1 : (long long)count + v;
        if (r < 0 || r >= (long long)count) {
            *why = std::string(what) + " index " + std::to_string(v) + " is out of range (" +
                   std::to_string(count) + " " + (count == 1 ? what : plural) + " defined so far)";
            return {};
        }
        *in_range = true;
        *out_index = int32_t(r);
        return {};
    }

    // A vertex index must be valid; a bad uv or normal index only drops that
    // attribute of the corner (exporters write such files): one warning per
    // face, counted in *bad / kept in *first_bad.
    Status corner_index(std::string_view tok, uint32_t count, const char* what, const char* plural,
                        bool required, int line, int32_t* out_index, int* bad, std::string* first_bad) {
        bool ok = false;
        std::string why;
        if (Status st = index(tok, count, what, plural, line, out_index, &ok, &why); !st) return st;
        if (ok) return {};
        if (required) return fail(ErrorKind::InvalidInput, why, line);
        if ((*bad)++ == 0) *first_bad = why;
        *out_index = -1;
        return {};
    }

    Status face(std::string_view rest, int line) {
        const uint32_t first = uint32_t(corners.size());
        uint32_t n = 0;
        int bad = 0;
        std::string first_bad;
        for (std::string_view tok = next_token(&rest); !tok.empty(); tok = next_token(&rest)) {
            if (n >= uint32_t(limits::kMaxPolygonVertices))
                return fail(ErrorKind::LimitExceeded,
                            "face has more than " + std::to_string(limits::kMaxPolygonVertices) + " corners",
                            line);
            if (corners.size() >= limits::kMaxIndices)
                return fail(ErrorKind::LimitExceeded,
                            "more than " + std::to_string(limits::kMaxIndices) + " face corners in all",
                            line);
            Corner c;
            size_t s1 = tok.find('/');
            std::string_view pv = tok.substr(0, s1), pt, pn;
            if (s1 != std::string_view::npos) {
                size_t s2 = tok.find('/', s1 + 1);
                pt = tok.substr(s1 + 1, s2 == std::string_view::npos ? std::string_view::npos : s2 - s1 - 1);
                if (s2 != std::string_view::npos) {
                    pn = tok.substr(s2 + 1);
                    if (pn.find('/') != std::string_view::npos || pn.empty())
                        return fail(ErrorKind::InvalidInput,
                                    "malformed face corner '" + quote_input(tok) +
                                        "' (expected v, v/vt, v//vn or v/vt/vn)",
                                    line);
                } else if (pt.empty()) {
                    return fail(ErrorKind::InvalidInput,
                                "malformed face corner '" + quote_input(tok) +
                                    "' (expected v, v/vt, v//vn or v/vt/vn)",
                                line);
                }
            }
            if (Status st = corner_index(pv, uint32_t(positions.size()), "vertex", "vertices", true, line,
                                         &c.v, &bad, &first_bad);
                !st)
                return st;
            if (!pt.empty())
                if (Status st = corner_index(pt, uint32_t(uvs.size()), "texture coordinate",
                                             "texture coordinates", false, line, &c.vt, &bad, &first_bad);
                    !st)
                    return st;
            if (!pn.empty())
                if (Status st = corner_index(pn, uint32_t(normals.size()), "normal", "normals", false, line,
                                             &c.vn, &bad, &first_bad);
                    !st)
                    return st;
            corners.push_back(c);
            ++n;
        }
        if (bad > 0)
            warn(first_bad +
                     (bad > 1 ? " (and " + std::to_string(bad - 1) + " more in this face)" : std::string()) +
                     "; those uv/normal indices are ignored",
                 line);
        if (n < 3) {
            corners.resize(first);
            return fail(ErrorKind::InvalidInput, "face needs at least 3 corners, got " + std::to_string(n),
                        line);
        }
        if (faces.size() >= limits::kMaxFaces)
            return fail(ErrorKind::LimitExceeded, "more than " + std::to_string(limits::kMaxFaces) + " faces",
                        line);
        Face f;
        f.first = first;
        f.count = n;
        f.smooth = smooth;
        if (!groups.use(limits::kMaxGroups, &f.group) || !objects.use(limits::kMaxGroups, &f.object))
            return fail(ErrorKind::LimitExceeded,
                        "more than " + std::to_string(limits::kMaxGroups) + " distinct group or object names",
                        line);
        size_t before = materials.names.size();
        if (!materials.use(limits::kMaxMaterials, &f.material))
            return fail(ErrorKind::LimitExceeded,
                        "more than " + std::to_string(limits::kMaxMaterials) + " distinct materials", line);
        if (materials.names.size() != before) material_first_line.push_back(line);
        faces.push_back(f);
        return {};
    }

    Status mtllib(std::string_view rest, int line) {
        // Words split at white space not escaped by "\" ("a\ b.mtl" is "a b.mtl").
        std::vector<std::string> names(1);
        for (size_t i = 0; i < rest.size(); ++i) {
            char ch = rest[i];
            if (ch == '\\' && i + 1 < rest.size() && text::is_space(rest[i + 1])) {
                names.back().push_back(rest[++i]);
            } else if (text::is_space(ch)) {
                if (!names.back().empty()) names.emplace_back();
            } else {
                names.back().push_back(ch);
            }
        }
        if (names.back().empty()) names.pop_back();
        bool all_mtl = !names.empty();
        for (const std::string& n : names)
            all_mtl =
                all_mtl && n.size() > 4 && text::iequals(std::string_view(n).substr(n.size() - 4), ".mtl");
        if (!all_mtl) names = {std::string(rest)};
        for (const std::string& name : names) {
            if (name.empty()) continue;
            if (!read_mtl) {
                warn("material library '" + quote_input(name) + "' not read (no reader given)", line);
                continue;
            }
            if (++libraries_read > limits::kMaxMtlLibraries)
                return fail(ErrorKind::LimitExceeded,
                            "more than " + std::to_string(limits::kMaxMtlLibraries) + " material libraries",
                            line);
            Result<std::string> txt = read_mtl(name);
            if (!txt) {
                // A library the reader refuses (outside the mesh's folder) stops the read: the
                // mesh would render differently than its author meant, and silently.
                const ErrorKind k = txt.error().kind;
                if (k != ErrorKind::Io && k != ErrorKind::LimitExceeded)
                    return fail(k, txt.error().message, line);
                warn("cannot read material library '" + quote_input(name) + "': " + txt.error().to_string(),
                     line);
                continue;
            }
            Result<MtlLibrary> lib = parse_mtl(*txt, name);
            if (!lib) return lib.error();
            for (Error& w : lib->warnings) {
                if (out.warnings.size() < limits::kMaxWarnings)
                    out.warnings.push_back(std::move(w));
                else
                    ++out.warnings_dropped;
            }
            for (MtlMaterial& m : lib->materials) library.emplace(m.name, std::move(m));
            out.libraries.push_back(name);
        }
        return {};
    }

    Status statement(std::string_view line, int ln) {
        std::string_view rest = line;
        std::string_view key = next_token(&rest);
        rest = trim(rest);
        float vals[6];
        int n = 0;
        std::string_view bad;
        if (key == "v") {
            if (!numbers(rest, vals, 6, &n, &bad) || (n != 3 && n != 4 && n != 6))
                return fail(ErrorKind::InvalidInput,
                            bad.empty() ? "v needs x y z, x y z w or x y z r g b, got " + std::to_string(n) +
                                              " numbers"
                                        : bad_number("v", bad),
                            ln);
            if (positions.size() >= limits::kMaxVertices)
                return fail(ErrorKind::LimitExceeded,
                            "more than " + std::to_string(limits::kMaxVertices) + " vertices", ln);
            positions.emplace_back(vals[0], vals[1], vals[2]);
            if (n == 6) {
                if (!any_color) vcolors.assign(positions.size() - 1, glm::vec3(1.0f));
                any_color = true;
                vcolors.emplace_back(vals[3], vals[4], vals[5]);
            } else if (any_color) {
                vcolors.emplace_back(1.0f);
            }
        } else if (key == "vt") {
            if (!numbers(rest, vals, 3, &n, &bad) || n < 1)
                return fail(ErrorKind::InvalidInput,
                            bad.empty() ? std::string("vt needs 1 to 3 numbers, got none")
                                        : bad_number("vt", bad),
                            ln);
            if (uvs.size() >= limits::kMaxVertices)
                return fail(ErrorKind::LimitExceeded,
                            "more than " + std::to_string(limits::kMaxVertices) + " texture coordinates", ln);
            uvs.emplace_back(vals[0], n > 1 ? vals[1] : 0.0f);
        } else if (key == "vn") {
            if (!numbers(rest, vals, 3, &n, &bad) || n != 3)
                return fail(
                    ErrorKind::InvalidInput,
                    bad.empty() ? "vn needs 3 numbers, got " + std::to_string(n) : bad_number("vn", bad), ln);
            if (normals.size() >= limits::kMaxVertices)
                return fail(ErrorKind::LimitExceeded,
                            "more than " + std::to_string(limits::kMaxVertices) + " normals", ln);
            normals.emplace_back(vals[0], vals[1], vals[2]);
        } else if (key == "f") {
            return face(rest, ln);
        } else if (key == "g") {
            groups.set(rest);
        } else if (key == "o") {
            objects.set(rest);
        } else if (key == "usemtl") {
            materials.set(rest);
        } else if (key == "mtllib") {
            return mtllib(rest, ln);
        } else if (key == "s") {
            if (rest == "off" || rest.empty()) {
                smooth = 0;
            } else {
                uint32_t s = 0;
                auto [p, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), s);
                if (ec != std::errc() || p != rest.data() + rest.size())
                    return fail(ErrorKind::InvalidInput,
                                "s needs a smoothing group number or 'off', got '" + quote_input(rest) + "'",
                                ln);
                smooth = s;
            }
        } else if (key == "l") {
            ++out.line_statements;
        } else if (key == "p") {
            ++out.point_statements;
        } else if (warned_keywords.size() < 64 && warned_keywords.insert(std::string(key)).second) {
            warn("unsupported statement '" + quote_input(key) + "' skipped", ln);
        }
        return {};
    }
};

// ------------------------------------------------------------ geometry

glm::dvec3 newell(const std::vector<glm::dvec3>& p) {
    glm::dvec3 n(0.0);
    for (size_t i = 0; i < p.size(); ++i) {
        const glm::dvec3& a = p[i];
        const glm::dvec3& b = p[(i + 1) % p.size()];
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
    }
    return n;
}

glm::vec3 unit_or(glm::dvec3 v, glm::vec3 fallback) {
    double len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    if (!(len > 0.0) || !std::isfinite(len)) return fallback;
    return glm::vec3(float(v.x / len), float(v.y / len), float(v.z / len));
}

// Ear clipping of a simple polygon in the plane with normal `n`; writes
// n-2 triangles (local corner numbers, same winding as the polygon).
void triangulate(const std::vector<glm::dvec3>& p, glm::dvec3 n, std::vector<uint32_t>* tris) {
    const int m0 = int(p.size());
    auto fan = [&]() {
        for (int i = 1; i + 1 < m0; ++i) tris->insert(tris->end(), {0u, uint32_t(i), uint32_t(i + 1)});
    };
    if (m0 == 3) {
        tris->insert(tris->end(), {0u, 1u, 2u});
        return;
    }
    double ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
    if (!(ax + ay + az > 0.0) || !std::isfinite(ax + ay + az)) {
        fan();
        return;
    }
    // Project by dropping the dominant axis; orient so the polygon is CCW.
    int k = az >= ax && az >= ay ? 2 : (ay >= ax ? 1 : 0);
    int u = (k + 1) % 3, w = (k + 2) % 3;
    double sign = n[k] >= 0.0 ? 1.0 : -1.0;
    std::vector<glm::dvec2> q(m0);
    for (int i = 0; i < m0; ++i) q[i] = glm::dvec2(p[i][u], p[i][w]);
    auto orient = [&](int a, int b, int c) {
        return sign * ((q[b].x - q[a].x) * (q[c].y - q[a].y) - (q[b].y - q[a].y) * (q[c].x - q[a].x));
    };
    std::vector<int> prev(m0), next(m0);
    for (int i = 0; i < m0; ++i) {
        prev[i] = (i + m0 - 1) % m0;
        next[i] = (i + 1) % m0;
    }
    // Point tests allowed for this polygon: 4 n^2 (simple polygons need about
    // n^2 / 2). Past it (only hostile, self-overlapping input gets there) the
    // rest is clipped without tests, so a polygon costs O(n^2) at most.
    int64_t budget = 4 * int64_t(m0) * m0 + 1024;
    auto is_ear = [&](int a, int b, int c) {
        if (budget <= 0) return true;
        if (!(orient(a, b, c) > 0.0)) return false;
        for (int v = next[c]; v != a; v = next[v]) {
            --budget;
            if (q[v] == q[a] || q[v] == q[b] || q[v] == q[c]) continue;
            if (orient(a, b, v) >= 0.0 && orient(b, c, v) >= 0.0 && orient(c, a, v) >= 0.0) return false;
        }
        return true;
    };
    int m = m0, cur = 1, misses = 0;
    while (m > 3) {
        int a = prev[cur], c = next[cur];
        if (is_ear(a, cur, c) || misses > m) { // no ear in a whole turn: clip anyway (degenerate input)
            tris->insert(tris->end(), {uint32_t(a), uint32_t(cur), uint32_t(c)});
            next[a] = c;
            prev[c] = a;
            --m;
            cur = c;
            misses = 0;
        } else {
            cur = c;
            ++misses;
        }
    }
    tris->insert(tris->end(), {uint32_t(prev[cur]), uint32_t(cur), uint32_t(next[cur])});
}

struct VertexKey {
    int32_t v, vt;
    int64_t n; // vn >= 0; -1 none; -1 - s smooth group s; kFlat - face flat
    bool operator==(const VertexKey& o) const { return v == o.v && vt == o.vt && n == o.n; }
};
struct VertexKeyHash {
    size_t operator()(const VertexKey& k) const {
        uint64_t h = uint64_t(uint32_t(k.v)) * 0x9E3779B97F4A7C15ull;
        h ^= (uint64_t(uint32_t(k.vt)) + 0x632BE59BD9B4E019ull + (h << 6) + (h >> 2));
        h ^= (uint64_t(k.n) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2));
        return size_t(h);
    }
};
constexpr int64_t kFlat = -(int64_t(1) << 40);

Status build(Parser& ps, ObjScene& out) {
    raster::Mesh& mesh = out.mesh;
    bool any_vn = false, any_vt = false, any_smooth = false;
    for (const Corner& c : ps.corners) {
        any_vn = any_vn || c.vn >= 0;
        any_vt = any_vt || c.vt >= 0;
    }
    for (const Face& f : ps.faces) any_smooth = any_smooth || f.smooth != 0;
    const bool with_normals = any_vn || any_smooth;

    // Polygon normals (Newell: area-weighted), and the smooth sums.
    std::vector<glm::dvec3> face_n(ps.faces.size());
    std::unordered_map<uint64_t, glm::dvec3> smooth_sum; // (position, group) -> sum; lookups only
    std::vector<glm::dvec3> poly;
    for (size_t fi = 0; fi < ps.faces.size(); ++fi) {
        const Face& f = ps.faces[fi];
        poly.clear();
        for (uint32_t i = 0; i < f.count; ++i) poly.emplace_back(ps.positions[ps.corners[f.first + i].v]);
        face_n[fi] = newell(poly);
        if (with_normals && f.smooth != 0) {
            for (uint32_t i = 0; i < f.count; ++i) {
                const Corner& c = ps.corners[f.first + i];
                if (c.vn >= 0) continue;
                smooth_sum[(uint64_t(uint32_t(c.v)) << 32) | f.smooth] += face_n[fi];
            }
        }
    }

    std::unordered_map<VertexKey, uint32_t, VertexKeyHash> unified;
    unified.reserve(ps.corners.size());
    std::vector<uint32_t> local, tris;
    const glm::vec3 up(0.0f, 0.0f, 1.0f);
    for (size_t fi = 0; fi < ps.faces.size(); ++fi) {
        const Face& f = ps.faces[fi];
        local.clear();
        poly.clear();
        for (uint32_t i = 0; i < f.count; ++i) {
            const Corner& c = ps.corners[f.first + i];
            poly.emplace_back(ps.positions[c.v]);
            VertexKey key{c.v, any_vt ? c.vt : -1, -1};
            if (c.vn >= 0)
                key.n = c.vn;
            else if (!with_normals)
                key.n = -1;
            else if (f.smooth != 0)
                key.n = -1 - int64_t(f.smooth);
            else
                key.n = kFlat - int64_t(fi);
            auto [it, inserted] = unified.emplace(key, uint32_t(mesh.positions.size()));
            if (inserted) {
                mesh.positions.push_back(ps.positions[c.v]);
                if (any_vt) mesh.uvs.push_back(c.vt >= 0 ? ps.uvs[c.vt] : glm::vec2(0.0f));
                if (ps.any_color) out.colors.push_back(ps.vcolors[c.v]);
                if (with_normals) {
                    glm::vec3 nrm;
                    glm::vec3 flat = unit_or(face_n[fi], up);
                    if (c.vn >= 0)
                        nrm = ps.normals[c.vn];
                    else if (f.smooth != 0)
                        nrm = unit_or(smooth_sum[(uint64_t(uint32_t(c.v)) << 32) | f.smooth], flat);
                    else
                        nrm = flat;
                    mesh.normals.push_back(nrm);
                }
            }
            local.push_back(it->second);
        }
        tris.clear();
        triangulate(poly, face_n[fi], &tris);
        for (size_t t = 0; t + 2 < tris.size(); t += 3) {
            mesh.indices.insert(mesh.indices.end(), {local[tris[t]], local[tris[t + 1]], local[tris[t + 2]]});
            mesh.material_ids.push_back(uint16_t(f.material));
            out.triangle_group.push_back(f.group);
            out.triangle_object.push_back(f.object);
            out.triangle_face.push_back(uint32_t(fi));
        }
    }

    out.group_names = ps.groups.names;
    out.object_names = ps.objects.names;
    for (size_t i = 0; i < ps.materials.names.size(); ++i) {
        ObjMaterial m;
        auto it = ps.library.find(ps.materials.names[i]);
        if (it != ps.library.end()) {
            m.mtl = it->second;
            m.defined = true;
        } else {
            m.mtl.name = ps.materials.names[i];
            if (!m.mtl.name.empty())
                ps.warn("material '" + m.mtl.name + "' is not defined by any material library; defaults used",
                        ps.material_first_line[i]);
        }
        raster::Material rm;
        rm.diffuse = display_diffuse(m.mtl.diffuse, m.mtl.kd_space);
        rm.specular = m.mtl.specular;
        rm.shininess = m.mtl.shininess;
        mesh.materials.push_back(rm);
        out.materials.push_back(std::move(m));
    }
    out.position_count = uint32_t(ps.positions.size());
    out.texcoord_count = uint32_t(ps.uvs.size());
    out.normal_count = uint32_t(ps.normals.size());
    out.face_count = uint32_t(ps.faces.size());
    return {};
}

// Every statement keyword of the OBJ format (Wavefront's appendix B1), so
// that a file which starts with none of them is refused as not an OBJ.
bool obj_keyword(std::string_view k) {
    static constexpr const char* kKeywords[] = {
        "v",     "vt",       "vn",       "vp",     "f",          "l",         "p",      "g",
        "o",     "s",        "usemtl",   "mtllib", "cstype",     "deg",       "bmat",   "step",
        "curv",  "curv2",    "surf",     "parm",   "trim",       "hole",      "scrv",   "sp",
        "end",   "con",      "mg",       "lod",    "shadow_obj", "trace_obj", "ctech",  "stech",
        "bevel", "c_interp", "d_interp", "call",   "csh",        "maplib",    "usemap", "res"};
    for (const char* w : kKeywords)
        if (k == w) return true;
    return false;
}

// The mesh format another tool wrote, by its signature, for a refusal that
// says what the file is (users bring what their tools export); empty when
// it looks like none of them. Each signature starts with what no OBJ may
// start with (none is an OBJ statement), and a text file cannot pass for a
// binary STL (its count bytes would make it gigabytes long), so no OBJ that
// would be read is refused by it.
std::string_view other_mesh_format(std::string_view src) {
    auto starts = [&](std::string_view p) { return src.substr(0, p.size()) == p; };
    const std::string_view head = src.substr(0, 1024);
    if (starts("glTF")) return "a glTF binary (.glb)";
    if (starts("Kaydara FBX Binary")) return "an FBX";
    if (starts("; FBX ")) return "an FBX (ASCII)";
    if (starts("ply\n") || starts("ply\r\n")) return "a PLY";
    if (starts("BLENDER")) return "a Blender (.blend)";
    if (starts("{") && head.find("\"asset\"") != std::string_view::npos) return "a glTF (JSON)";
    if ((starts("<?xml") || starts("<COLLADA")) && head.find("<COLLADA") != std::string_view::npos)
        return "a COLLADA (.dae)";
    if (starts("solid") && head.find("facet") != std::string_view::npos) return "an STL (ASCII)";
    // Binary STL: an 80-byte header, a triangle count, 50 bytes a triangle.
    if (src.size() >= 84) {
        const auto* b = reinterpret_cast<const unsigned char*>(src.data()) + 80;
        const uint64_t n = uint64_t(b[0]) | uint64_t(b[1]) << 8 | uint64_t(b[2]) << 16 | uint64_t(b[3]) << 24;
        if (n > 0 && src.size() == 84 + 50 * n) return "a binary STL";
    }
    return {};
}

} // namespace

Result<ObjScene> parse_obj(std::string_view src, const std::string& file_name, const MtlReader& read_mtl) {
    if (src.size() > limits::kMaxObjBytes)
        return make_error(ErrorKind::LimitExceeded,
                          "file larger than " + std::to_string(limits::kMaxObjBytes) + " bytes", file_name);
    if (src.size() >= 2 && ((uint8_t(src[0]) == 0xFE && uint8_t(src[1]) == 0xFF) ||
                            (uint8_t(src[0]) == 0xFF && uint8_t(src[1]) == 0xFE)))
        return make_error(ErrorKind::Unsupported,
                          "UTF-16 text is not supported; save the file as UTF-8 or ASCII", file_name, 1);
    if (const std::string_view other = other_mesh_format(src); !other.empty())
        return make_error(ErrorKind::Unsupported,
                          "this is " + std::string(other) +
                              " file, not OBJ: canopy reads Wavefront OBJ; convert it first (e.g. `assimp "
                              "export FILE out.obj`, Debian's assimp-utils)",
                          file_name, 1);
    if (Status st = text::check_text_kind(src, file_name, "OBJ", obj_keyword); !st) return st.error();
    ObjScene scene;
    Parser ps(file_name, read_mtl, scene);
    text::LineReader reader(src, file_name);
    std::string_view line;
    while (reader.next(&line)) {
        if (line.find('\0') != std::string_view::npos)
            return make_error(ErrorKind::InvalidInput, "NUL byte in a text line (binary file?)", file_name,
                              reader.line_number());
        if (Status st = ps.statement(line, reader.line_number()); !st) return st.error();
    }
    if (reader.failed()) return reader.error();
    if (Status st = build(ps, scene); !st) return st.error();
    return scene;
}

} // namespace canopy::io
