// npr/animate/shard: which share of a shot this process renders, from
// `--shard I/N` or from the job array a farm started it in.
//
// "I/N": shard I (0-based) of N. "auto": Slurm's array variables
// (SLURM_ARRAY_TASK_ID with SLURM_ARRAY_TASK_MIN/_MAX and, if set,
// SLURM_ARRAY_TASK_STEP; or with SLURM_ARRAY_TASK_COUNT alone, ids 0..N-1).
// "auto/N": the same, or Kubernetes' JOB_COMPLETION_INDEX (an Indexed Job,
// whose completion count the pod is not told, hence N). Slurm wins when both
// are set. The environment comes through a lookup function so the library
// never reads the process state itself; errors name the variable and value.
#pragma once

#include <functional>
#include <string_view>

#include "core/status.hpp"

namespace canopy::npr::animate {

struct Shard {
    int index = 0; // 0 .. count - 1
    int count = 1;
};

// Returns a variable's value, or nullptr when it is not set (std::getenv).
using EnvLookup = std::function<const char*(const char*)>;

Result<Shard> parse_shard(std::string_view text, const EnvLookup& env);

} // namespace canopy::npr::animate
