// Running the built canopy program from a test: exit code and stderr.
#pragma once

#include <cstdio>
#include <cstdlib>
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

} // namespace canopy::test
