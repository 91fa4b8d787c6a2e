// Frame lists in farm syntax, shards of a list, and the shard a job array
// gives: values, and the exact one-line errors for bad text and bad
// environment variables.
#include <catch2/catch.hpp>

#include <map>
#include <string>

#include "npr/animate/frame_list.hpp"
#include "npr/animate/shard.hpp"

using namespace canopy::npr::animate;

namespace {

std::string error_of(const std::string& text, int count) {
    auto r = parse_frame_list(text, count);
    return r ? std::string("ok") : r.error().message;
}

EnvLookup env_of(const std::map<std::string, std::string>& vars) {
    return [vars](const char* name) -> const char* {
        auto it = vars.find(name);
        return it == vars.end() ? nullptr : it->second.c_str();
    };
}

std::string shard_error(const std::string& text, const std::map<std::string, std::string>& vars) {
    auto r = parse_shard(text, env_of(vars));
    return r ? "shard " + std::to_string(r->index) + "/" + std::to_string(r->count) : r.error().message;
}

} // namespace

TEST_CASE("frame lists: singles, ranges and steps, sorted and merged", "[animate]") {
    auto r = parse_frame_list("1-30,47,50-60x2", 100);
    REQUIRE(r);
    std::vector<int> want;
    for (int f = 1; f <= 30; ++f) want.push_back(f);
    want.push_back(47);
    for (int f = 50; f <= 60; f += 2) want.push_back(f);
    CHECK(*r == want);
    auto m = parse_frame_list(" 9, 3-5 ,4,0-8x4", 10);
    REQUIRE(m);
    CHECK(*m == std::vector<int>{0, 3, 4, 5, 8, 9});
    auto step = parse_frame_list("0-9x4", 10);
    REQUIRE(step);
    CHECK(*step == std::vector<int>{0, 4, 8});
    CHECK(all_frames(3) == std::vector<int>{0, 1, 2});
}

TEST_CASE("frame lists: bad items are one clear line", "[animate]") {
    CHECK(error_of("", 10) == "frame list: empty");
    CHECK(error_of("1,,2", 10) == "frame list: item 2 '': empty item");
    CHECK(error_of("1-x", 10) == "frame list: item 1 '1-x': expected N, A-B or A-BxS");
    CHECK(error_of("-3", 10) == "frame list: item 1 '-3': expected N, A-B or A-BxS");
    CHECK(error_of("2,9-3", 10) == "frame list: item 2 '9-3': the range ends before it starts");
    CHECK(error_of("1-9x0", 10) == "frame list: item 1 '1-9x0': the step must be at least 1");
    CHECK(error_of("1-9x", 10) == "frame list: item 1 '1-9x': expected N, A-B or A-BxS");
    CHECK(error_of("0-9,10", 10) == "frame list: item 2 '10': frame 10 is past the shot's last frame 9");
    CHECK(error_of("99999999999", 10) == "frame list: item 1 '99999999999': expected N, A-B or A-BxS");
    CHECK(error_of("1", 0) == "frame count: expected 1 to 100000, got 0");
}

TEST_CASE("shards split a list into contiguous, near-equal runs", "[animate]") {
    const std::vector<int> f = {0, 1, 2, 3, 4, 5, 6, 10, 11, 12};
    CHECK(shard_frames(f, 0, 3) == std::vector<int>{0, 1, 2, 3});
    CHECK(shard_frames(f, 1, 3) == std::vector<int>{4, 5, 6});
    CHECK(shard_frames(f, 2, 3) == std::vector<int>{10, 11, 12});
    CHECK(shard_frames(f, 0, 1) == f);
    CHECK(shard_frames({1, 2}, 3, 4).empty());
    // Every frame in exactly one shard, for any count.
    for (int n = 1; n <= 12; ++n) {
        std::vector<int> joined;
        for (int i = 0; i < n; ++i)
            for (int x : shard_frames(f, i, n)) joined.push_back(x);
        CHECK(joined == f);
    }
}

TEST_CASE("--shard I/N and auto from Slurm and Kubernetes", "[animate]") {
    CHECK(shard_error("2/4", {}) == "shard 2/4");
    CHECK(shard_error("4/4", {}) == "--shard 4/4: shard 4 is not below the count 4");
    CHECK(shard_error("0/0", {}) == "--shard 0/0: the shard count must be 1 to 100000, got 0");
    CHECK(shard_error("1", {}) == "--shard: expected I/N (0 <= I < N), auto or auto/N, got '1'");
    CHECK(shard_error("a/b", {}) == "--shard: expected I/N (0 <= I < N), auto or auto/N, got 'a/b'");
    // Slurm: --array=1-4 sets MIN/MAX; the id maps to 0..3.
    CHECK(shard_error("auto", {{"SLURM_ARRAY_TASK_ID", "3"},
                               {"SLURM_ARRAY_TASK_MIN", "1"},
                               {"SLURM_ARRAY_TASK_MAX", "4"},
                               {"SLURM_ARRAY_TASK_COUNT", "4"}}) == "shard 2/4");
    // --array=0-8:2 -> ids 0,2,4,6,8.
    CHECK(shard_error("auto", {{"SLURM_ARRAY_TASK_ID", "6"},
                               {"SLURM_ARRAY_TASK_MIN", "0"},
                               {"SLURM_ARRAY_TASK_MAX", "8"},
                               {"SLURM_ARRAY_TASK_STEP", "2"}}) == "shard 3/5");
    CHECK(shard_error("auto", {{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_COUNT", "3"}}) ==
          "shard 2/3");
    CHECK(shard_error("auto/7", {{"JOB_COMPLETION_INDEX", "5"}}) == "shard 5/7");
    // Slurm wins over Kubernetes.
    CHECK(shard_error("auto/7", {{"JOB_COMPLETION_INDEX", "5"},
                                 {"SLURM_ARRAY_TASK_ID", "0"},
                                 {"SLURM_ARRAY_TASK_COUNT", "2"}}) == "shard 0/2");
}

TEST_CASE("--shard auto: bad environment values are one clear line", "[animate]") {
    CHECK(shard_error("auto", {}) ==
          "--shard auto: neither SLURM_ARRAY_TASK_ID nor JOB_COMPLETION_INDEX is set");
    CHECK(shard_error("auto", {{"SLURM_ARRAY_TASK_ID", "3a"}}) ==
          "SLURM_ARRAY_TASK_ID: expected a whole number, got '3a'");
    CHECK(shard_error("auto", {{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_MIN", "x"}}) ==
          "SLURM_ARRAY_TASK_MIN: expected a whole number, got 'x'");
    CHECK(shard_error("auto", {{"SLURM_ARRAY_TASK_ID", "1"}}) ==
          "SLURM_ARRAY_TASK_ID is set but neither SLURM_ARRAY_TASK_MIN/_MAX nor SLURM_ARRAY_TASK_COUNT is");
    CHECK(shard_error(
              "auto",
              {{"SLURM_ARRAY_TASK_ID", "9"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_MAX", "4"}}) ==
          "SLURM_ARRAY_TASK_ID 9 is not in the array 1-4:1");
    CHECK(
        shard_error("auto", {{"SLURM_ARRAY_TASK_ID", "7"},
                             {"SLURM_ARRAY_TASK_MIN", "1"},
                             {"SLURM_ARRAY_TASK_MAX", "7"},
                             {"SLURM_ARRAY_TASK_COUNT", "3"}}) ==
        "SLURM_ARRAY_TASK_COUNT 3 does not match the array 1-7:1 (an irregular --array list: use ids 0-N or "
        "--shard I/N)");
    CHECK(shard_error("auto", {{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_COUNT", "3"}}) ==
          "SLURM_ARRAY_TASK_ID: shard 3 is not below the count 3");
    CHECK(shard_error("auto", {{"JOB_COMPLETION_INDEX", "0"}}) ==
          "JOB_COMPLETION_INDEX is set but the shard count is not: use --shard auto/N");
    CHECK(shard_error("auto/2", {{"JOB_COMPLETION_INDEX", "-1"}}) ==
          "JOB_COMPLETION_INDEX: expected a whole number, got '-1'");
    CHECK(shard_error("auto/2", {{"JOB_COMPLETION_INDEX", "2"}}) ==
          "JOB_COMPLETION_INDEX: shard 2 is not below the count 2");
    CHECK(shard_error("auto/x", {}) == "--shard: expected I/N (0 <= I < N), auto or auto/N, got 'auto/x'");
}
