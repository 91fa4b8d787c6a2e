// io/confine: implementation (see confine.hpp).
#include "io/confine.hpp"

#include <filesystem>
#include <system_error>

namespace canopy::io {
namespace {

namespace fs = std::filesystem;

fs::path resolved(const std::string& path) {
    std::error_code ec;
    const fs::path p(path.empty() ? "." : path);
    fs::path abs = fs::absolute(p, ec);
    if (ec) return p.lexically_normal();
    fs::path r = fs::weakly_canonical(abs, ec);
    if (ec) return abs.lexically_normal();
    return r.lexically_normal();
}

bool within(const fs::path& root, const fs::path& p) {
    auto r = root.begin(), q = p.begin();
    for (; r != root.end(); ++r, ++q) {
        if (r->empty()) continue; // the trailing "" of "/a/b/"
        if (q == p.end() || *r != *q) return false;
    }
    return true;
}

} // namespace

Confinement confine_to(const std::vector<std::string>& folders, bool allow_outside) {
    Confinement c;
    c.allow_outside = allow_outside;
    for (const auto& f : folders) c.roots.push_back(resolved(f).string());
    return c;
}

bool is_allowed(const Confinement& c, const std::string& path) {
    if (c.allow_outside) return true;
    const fs::path p = resolved(path);
    for (const auto& r : c.roots)
        if (within(fs::path(r), p)) return true;
    return false;
}

} // namespace canopy::io
