// tests/support/hashes: tests/golden/HASHES, the one list of golden pixel
// hashes that the golden tests and the golden runner (tests/golden_runner)
// check on every leg of docs/determinism.md. One line per golden image:
//
//   name  scene  style  WxH  sha256
//
// where sha256 is of the decoded RGBA8 pixels, rows top to bottom (never of
// PNG bytes, which depend on the encoder). Lines starting with # are notes.
#pragma once

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace canopy::test {

struct GoldenHash {
    std::string name, scene, style, size, sha256;
};

inline std::vector<GoldenHash> read_hashes(const std::string& path) {
    std::vector<GoldenHash> out;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ss(line);
        GoldenHash h;
        if (ss >> h.name >> h.scene >> h.style >> h.size >> h.sha256) out.push_back(h);
    }
    return out;
}

inline const GoldenHash* find_hash(const std::vector<GoldenHash>& all, const std::string& name) {
    for (const auto& h : all)
        if (h.name == name) return &h;
    return nullptr;
}

// Rewrites the file: its leading # lines, then every entry, aligned.
inline void write_hashes(const std::string& path, const std::vector<GoldenHash>& all) {
    std::string head;
    {
        std::ifstream in(path);
        std::string line;
        while (std::getline(in, line) && (line.empty() || line[0] == '#')) head += line + "\n";
    }
    size_t w[4] = {0, 0, 0, 0};
    for (const auto& h : all) {
        w[0] = std::max(w[0], h.name.size());
        w[1] = std::max(w[1], h.scene.size());
        w[2] = std::max(w[2], h.style.size());
        w[3] = std::max(w[3], h.size.size());
    }
    auto pad = [](const std::string& s, size_t n) { return s + std::string(n - s.size() + 2, ' '); };
    std::ofstream out(path + ".tmp");
    out << head;
    for (const auto& h : all)
        out << pad(h.name, w[0]) << pad(h.scene, w[1]) << pad(h.style, w[2]) << pad(h.size, w[3]) << h.sha256
            << "\n";
    out.close();
    std::rename((path + ".tmp").c_str(), path.c_str());
}

} // namespace canopy::test
