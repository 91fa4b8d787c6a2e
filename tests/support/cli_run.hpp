// Running the built canopy program from a test: exit code and stderr.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace canopy::test {

// A per-process temporary path, so parallel ctest runs do not collide.
inline std::string tmp(const std::string& name) {
    return "/tmp/canopy-cli-test-" + std::to_string(::getpid()) + "-" + name;
}

inline std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Runs `canopy ARGS`; returns its exit code (-1 if it did not exit), its
// stderr into `err` and its stdout into `out` when given.
inline int run_canopy(const std::string& args, std::string* err = nullptr, std::string* out = nullptr) {
    const std::string errfile = tmp("stderr.txt"), outfile = tmp("stdout.txt");
    const std::string cmd = std::string(CANOPY_BINARY) + " " + args + " >" + outfile + " 2>" + errfile;
    const int status = std::system(cmd.c_str());
    if (err) *err = slurp(errfile);
    if (out) *out = slurp(outfile);
    std::remove(errfile.c_str());
    std::remove(outfile.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// stderr without the "canopy: wrote FILE (...)" lines of successful renders:
// what is left is every warning and error.
inline std::string without_wrote(const std::string& err) {
    std::string out;
    size_t at = 0;
    while (at < err.size()) {
        size_t end = err.find('\n', at);
        end = end == std::string::npos ? err.size() : end + 1;
        if (err.compare(at, 14, "canopy: wrote ") != 0) out += err.substr(at, end - at);
        at = end;
    }
    return out;
}

// A fresh temporary folder (tmp(name)), removed with everything in it when
// the test ends.
struct TmpDir {
    std::string path;
    explicit TmpDir(const std::string& name) : path(tmp(name)) {
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path);
    }
    ~TmpDir() { std::filesystem::remove_all(path); }
    TmpDir(const TmpDir&) = delete;
    TmpDir& operator=(const TmpDir&) = delete;
};

// The number after the first "key": in a JSON text at or after `from`, or -1.
inline double json_number(const std::string& json, const std::string& key, size_t from = 0) {
    const size_t at = json.find("\"" + key + "\"", from);
    if (at == std::string::npos) return -1.0;
    const size_t colon = json.find(':', at);
    return std::strtod(json.c_str() + colon + 1, nullptr);
}

} // namespace canopy::test
