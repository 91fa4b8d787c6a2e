// bench/pair_options: the benches read their options as "--name value"
// pairs; a lone option (--help among them) is answered with the usage line
// instead of a run of the defaults, which takes minutes.
#pragma once

#include <cstdio>
#include <cstring>
#include <optional>

namespace canopy::bench {

// The exit code when argv holds a lone option (0 for --help or -h, usage on
// stdout; 2 otherwise, usage on stderr); nothing when the options pair up.
inline std::optional<int> lone_option(int argc, char** argv, const char* usage) {
    if (argc % 2 != 0) return std::nullopt;
    const bool help = !std::strcmp(argv[argc - 1], "--help") || !std::strcmp(argv[argc - 1], "-h");
    std::fputs(usage, help ? stdout : stderr);
    return help ? 0 : 2;
}

} // namespace canopy::bench
