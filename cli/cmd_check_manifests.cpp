// canopy check-manifests: are the shards of a shot all there? Reads the
// manifests `canopy animate` wrote (one per shard) and checks they are of
// one shot and frame list and hold every frame exactly once; --verify also
// reads each frame and compares its pixel hash.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "io/manifest.hpp"

namespace canopy::cli {
namespace {

struct CheckArgs {
    std::vector<std::string> files;
    bool verify = false;
};

int run_check(const CheckArgs& a) {
    std::vector<io::Manifest> ms;
    for (const std::string& f : a.files) {
        auto m = io::read_manifest(f);
        if (!m) return report(m.error());
        ms.push_back(std::move(*m));
    }
    const io::ManifestCheck c = io::check_manifests(ms, a.verify);
    for (const std::string& p : c.problems) std::printf("incomplete: %s\n", p.c_str());
    if (!c.complete) return kExitDifferent;
    std::printf("complete: %d frames in %zu manifests%s\n", c.frames_found, ms.size(),
                a.verify ? ", every file matches its pixel hash" : "");
    return kExitOk;
}

} // namespace

Runner add_check_manifests(CLI::App& app) {
    auto a = std::make_shared<CheckArgs>();
    CLI::App* sub =
        app.add_subcommand("check-manifests", "Check that shard manifests of a shot cover every frame");
    sub->footer(
        "Exit 0 complete, 1 incomplete (each problem on stdout), 3 a manifest is malformed, 5 unreadable.");
    sub->add_option("manifests", a->files, "The manifests (manifest_I_of_N.toml), one per shard")->required();
    sub->add_flag("--verify", a->verify, "Also read every frame and compare its pixel hash");
    return [a] { return run_check(*a); };
}

} // namespace canopy::cli
