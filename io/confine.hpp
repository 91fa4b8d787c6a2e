// io/confine: whether a file that an input names lies inside the folders that
// input may read.
//
// Promises: a path is inside a folder when, with every symbolic link
// resolved (std::filesystem::weakly_canonical, so a link inside the folder
// that points out of it is outside) and "." and ".." removed, the folder's
// own resolved path is a prefix of it, component by component ("/a/bc" is
// not inside "/a/b"). Nothing here opens or reads a file; a path that does
// not exist is judged by the part that does.
#pragma once

#include <string>
#include <vector>

namespace canopy::io {

// The folders an input's references may resolve into.
struct Confinement {
    std::vector<std::string> roots; // resolved (weakly_canonical) folders
    bool allow_outside = false;     // --allow-outside-paths: every path is allowed
};

// A Confinement to `folders` (each resolved here; "" means ".").
Confinement confine_to(const std::vector<std::string>& folders, bool allow_outside);

// True when allow_outside, or `path` resolves inside one of the roots.
bool is_allowed(const Confinement& c, const std::string& path);

} // namespace canopy::io
