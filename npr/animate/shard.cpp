#include "npr/animate/shard.hpp"

#include <charconv>
#include <optional>
#include <string>

#include "core/text.hpp"
#include "npr/animate/limits.hpp"

namespace canopy::npr::animate {
namespace {

Error bad(const std::string& m) {
    return make_error(ErrorKind::InvalidInput, m);
}

// A whole number (0 .. 10^9) filling `s`, else nullopt.
std::optional<long long> whole(std::string_view s) {
    if (s.empty() || s.size() > 9) return std::nullopt;
    for (char c : s)
        if (c < '0' || c > '9') return std::nullopt;
    long long v = 0;
    std::from_chars(s.data(), s.data() + s.size(), v);
    return v;
}

// A variable's whole-number value: nullopt when unset, an error when malformed.
Result<std::optional<long long>> env_number(const EnvLookup& env, const char* name) {
    const char* v = env(name);
    if (!v) return std::optional<long long>();
    auto n = whole(v);
    if (!n) return bad(std::string(name) + ": expected a whole number, got '" + quote_input(v) + "'");
    return std::optional<long long>(*n);
}

Result<Shard> checked(long long index, long long count, const std::string& from) {
    if (count < 1 || count > limits::kMaxShards)
        return make_error(ErrorKind::LimitExceeded, from + ": the shard count must be 1 to " +
                                                        std::to_string(limits::kMaxShards) + ", got " +
                                                        std::to_string(count));
    if (index < 0 || index >= count)
        return bad(from + ": shard " + std::to_string(index) + " is not below the count " +
                   std::to_string(count));
    return Shard{int(index), int(count)};
}

Result<std::optional<Shard>> from_slurm(const EnvLookup& env) {
    auto id = env_number(env, "SLURM_ARRAY_TASK_ID");
    if (!id) return id.error();
    if (!*id) return std::optional<Shard>();
    auto lo = env_number(env, "SLURM_ARRAY_TASK_MIN");
    auto hi = env_number(env, "SLURM_ARRAY_TASK_MAX");
    auto step = env_number(env, "SLURM_ARRAY_TASK_STEP");
    auto count = env_number(env, "SLURM_ARRAY_TASK_COUNT");
    for (auto* r : {&lo, &hi, &step, &count})
        if (!*r) return r->error();
    const long long task = **id;
    if (*lo && *hi) {
        const long long s = *step ? **step : 1;
        if (s < 1) return bad("SLURM_ARRAY_TASK_STEP: expected at least 1, got " + std::to_string(s));
        if (**hi < **lo)
            return bad("SLURM_ARRAY_TASK_MAX " + std::to_string(**hi) + " is below SLURM_ARRAY_TASK_MIN " +
                       std::to_string(**lo));
        if (task < **lo || task > **hi || (task - **lo) % s != 0)
            return bad("SLURM_ARRAY_TASK_ID " + std::to_string(task) + " is not in the array " +
                       std::to_string(**lo) + "-" + std::to_string(**hi) + ":" + std::to_string(s));
        const long long n = (**hi - **lo) / s + 1;
        if (*count && **count != n)
            return bad("SLURM_ARRAY_TASK_COUNT " + std::to_string(**count) + " does not match the array " +
                       std::to_string(**lo) + "-" + std::to_string(**hi) + ":" + std::to_string(s) +
                       " (an irregular --array list: use ids 0-N or --shard I/N)");
        auto sh = checked((task - **lo) / s, n, "SLURM_ARRAY_TASK_ID");
        if (!sh) return sh.error();
        return std::optional<Shard>(*sh);
    }
    if (*count) {
        auto sh = checked(task, **count, "SLURM_ARRAY_TASK_ID");
        if (!sh) return sh.error();
        return std::optional<Shard>(*sh);
    }
    return bad(
        "SLURM_ARRAY_TASK_ID is set but neither SLURM_ARRAY_TASK_MIN/_MAX nor SLURM_ARRAY_TASK_COUNT is");
}

} // namespace

Result<Shard> parse_shard(std::string_view text, const EnvLookup& env) {
    const std::string usage =
        "--shard: expected I/N (0 <= I < N), auto or auto/N, got '" + quote_input(text) + "'";
    const size_t slash = text.find('/');
    const std::string_view head = text.substr(0, slash);
    std::optional<long long> n;
    if (slash != std::string_view::npos) {
        n = whole(text.substr(slash + 1));
        if (!n) return bad(usage);
    }
    if (head != "auto") {
        auto i = whole(head);
        if (!i || !n) return bad(usage);
        return checked(*i, *n, "--shard " + quote_input(text));
    }
    auto slurm = from_slurm(env);
    if (!slurm) return slurm.error();
    if (*slurm) return **slurm;
    auto k8s = env_number(env, "JOB_COMPLETION_INDEX");
    if (!k8s) return k8s.error();
    if (*k8s) {
        if (!n) return bad("JOB_COMPLETION_INDEX is set but the shard count is not: use --shard auto/N");
        return checked(**k8s, *n, "JOB_COMPLETION_INDEX");
    }
    return bad("--shard auto: neither SLURM_ARRAY_TASK_ID nor JOB_COMPLETION_INDEX is set");
}

} // namespace canopy::npr::animate
