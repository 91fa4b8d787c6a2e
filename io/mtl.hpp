// io/mtl: the Wavefront MTL material reader, and the line/number scanning it
// shares with the OBJ reader (io/obj.hpp).
//
// Promises: reads from memory only (the caller fetches files), never throws
// or aborts, bounds everything by io/limits.hpp, and reports malformed input
// as "file:line: what was wrong". Numbers go through std::from_chars:
// locale-free and correctly rounded. Texture paths are kept as written (the
// reader does not load images). Statements Canopy does not use but that are
// valid MTL (Ka, Ke, Ni, illum, map_Ks, bump, PBR extensions...) are skipped
// silently; unknown ones give one warning per keyword.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "core/status.hpp"

namespace canopy::io {

// What a library's Kd values are (docs/colour.md). Canopy lights display
// (sRGB-encoded) colours; Blender's exporters, whose files open with
// "# Blender ... MTL File", write Kd as the material's linear base colour,
// which shown as it is makes a tree nearly black, and so does assimp's
// ("# File produced by Open Asset Import Library (...)") converting glTF
// or FBX. parse_mtl tells them by that first line.
enum class KdSpace : uint8_t { Display, Linear };
const char* kd_space_name(KdSpace space);

// One "newmtl" block, with the fields Canopy renders from.
struct MtlMaterial {
    std::string name;
    glm::vec3 diffuse{0.8f, 0.8f, 0.8f}; // Kd as written
    KdSpace kd_space = KdSpace::Display; // what `diffuse` is (the library's)
    glm::vec3 specular{0.0f};            // Ks
    float shininess = 32.0f;             // Ns (raster::Material's default when absent)
    float opacity = 1.0f;                // d, or 1 - Tr
    std::string map_kd;                  // path as written, texture options removed; empty = none
    std::string map_d;
    std::string file;                    // the library it came from (parse_mtl's file_name)
    int line = 0;                        // line of its "newmtl"
    int map_kd_line = 0, map_d_line = 0; // lines of map_Kd and map_d (0 = none)
};

struct MtlLibrary {
    std::vector<MtlMaterial> materials; // in file order; a repeated name keeps its first definition
    std::vector<Error> warnings;        // non-fatal remarks, each with file and line
};

// Parses MTL text. `file_name` is only used in messages.
Result<MtlLibrary> parse_mtl(std::string_view text, const std::string& file_name);

// The space a library's header says its Kd values are in: Linear when its
// first line is a Blender exporter's ("# Blender v2.79 (sub 0) MTL File:
// ...", "# Blender 3.6.0 MTL File: ...") or assimp's ("# File produced by
// Open Asset Import Library (http://www.assimp.sf.net)"), else Display.
KdSpace detect_kd_space(std::string_view text);

// The display colour a material is drawn with: Kd, sRGB-encoded first when
// `space` is Linear (the sRGB transfer function through dmath, so the same
// bits everywhere). Negative values read as 0.
glm::vec3 display_diffuse(glm::vec3 kd, KdSpace space);

// Scanning shared by the OBJ and MTL readers.
namespace text {

// Splits text into logical lines: "\n" or "\r\n" ends a line, a trailing "\"
// joins the next line, a UTF-8 byte-order mark at the start is skipped, a
// missing final newline is fine. Comments ("#" at the start of a statement
// or after white space) are removed.
class LineReader {
  public:
    LineReader(std::string_view text, const std::string& file_name);
    // Next logical line (trimmed); false at the end or on error (see error()).
    bool next(std::string_view* line);
    int line_number() const { return start_line_; } // first physical line of the last logical one
    bool failed() const { return failed_; }
    const Error& error() const { return error_; }

  private:
    std::string_view text_;
    const std::string& file_;
    size_t pos_ = 0;
    int physical_ = 0;
    int start_line_ = 0;
    bool failed_ = false;
    Error error_;
    std::string joined_;
};

inline bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}
std::string_view trim(std::string_view s);
// Next white-space separated token of *s (advancing it); empty at the end.
std::string_view next_token(std::string_view* s);
// A float as core/number.hpp reads it (finite; underflow reads as 0); false otherwise.
bool parse_float(std::string_view token, float* out);
// "Kd"-style keyword comparison, ASCII case-insensitive.
bool iequals(std::string_view a, std::string_view b);
// Refuses, before any of it is parsed or quoted, text that is not a text file
// of the kind named: a control byte other than tab, LF, VT, FF and CR
// (binary data; "file:line: NUL byte in a text line (binary file?)"), or a
// first statement that `is_keyword` does not know ("file:line: not an OBJ
// file: ..."; the statement is not quoted). Text with no statement passes.
Status check_text_kind(std::string_view text, const std::string& file_name, const char* kind,
                       bool (*is_keyword)(std::string_view));

} // namespace text

} // namespace canopy::io
