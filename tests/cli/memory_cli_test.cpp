// Issue 16's memory target for constrained hosts, held by the program users
// run: a 1024² frame of every style, on one thread, peaks at no more than
// 32 MB resident (docs/embedding.md has the figures and what each costs).
// The peak is the kernel's own count for that one child (wait4's rusage),
// not a timing, so it is steady on a noisy machine. Sanitizers multiply the
// memory a program takes, so their builds leave this test out.
#include <catch2/catch.hpp>

#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "support/cli_run.hpp"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CANOPY_TEST_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define CANOPY_TEST_ASAN 1
#endif

#ifndef CANOPY_TEST_ASAN
namespace {

// Runs canopy with `args` (stdout and stderr closed) and returns its peak
// resident set in kB, or -1 when it did not exit with 0.
long peak_kb(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    std::string program = CANOPY_BINARY;
    argv.push_back(program.data());
    std::vector<std::string> own = args;
    for (std::string& a : own) argv.push_back(a.data());
    argv.push_back(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        ::close(1);
        ::close(2);
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    int status = 0;
    struct rusage ru {};
    if (::wait4(pid, &status, 0, &ru) != pid) return -1;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
    return ru.ru_maxrss; // kilobytes on Linux
}

} // namespace

TEST_CASE("cli memory: a 1024x1024 frame of every style peaks at 32 MB or less", "[cli][memory]") {
    canopy::test::TmpDir dir("memory");
    for (const char* style : {"photo", "blobs", "regions"}) {
        INFO("style " << style);
        const long kb = peak_kb({"render", "--style", style, "--size", "1024x1024", "--threads", "1", "-q",
                                 "-o", dir.path + "/" + style + ".png"});
        REQUIRE(kb > 0);
        CHECK(kb <= 32000);
    }
}

// The inputs that once passed the target: a bush that is one group filling
// the frame (its blob's buffers are most of the frame's pixels: 43 MB while
// the group's render kept a G-buffer), and the options that cost most.
TEST_CASE("cli memory: one blob filling the frame, and the costly options, stay at 32 MB or less",
          "[cli][memory]") {
    canopy::test::TmpDir dir("memory_bush");
    const std::string nature = std::string(CANOPY_TEST_DATA) + "/obj/meshes/quaternius-nature/OBJ/";
    const std::vector<std::vector<std::string>> runs = {
        {"--mesh", nature + "Bush_1.obj"},
        {"--mesh", nature + "BushBerries_1.obj"},
        {"--mesh", nature + "Bush_1.obj", "--silhouettes"},
        {"--mesh", nature + "Bush_1.obj", "--outline-fit", "leaves"},
        {"--silhouettes"},
        {"--outline-fit", "leaves"},
    };
    for (const std::vector<std::string>& extra : runs) {
        std::vector<std::string> args = {"render",    "--style", "blobs", "--size", "1024x1024",
                                         "--threads", "1",       "-q",    "-o",     dir.path + "/frame.png"};
        args.insert(args.end(), extra.begin(), extra.end());
        std::string what;
        for (const std::string& a : extra) what += " " + a;
        INFO("blobs" << what);
        const long kb = peak_kb(args);
        REQUIRE(kb > 0);
        CHECK(kb <= 32000);
    }
}
#endif
