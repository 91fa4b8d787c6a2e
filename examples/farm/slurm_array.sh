#!/bin/bash
# A Slurm job array: 4 tasks, each renders a quarter of the shot. Submit
# from the repository root with
#   sbatch examples/farm/slurm_array.sh
# `--shard auto` reads SLURM_ARRAY_TASK_ID/_MIN/_MAX; each task writes its
# frames (atomically) and examples/farm/frames/manifest_I_of_4.toml (the
# scene file's output path is relative to its folder). When all are done:
#   canopy check-manifests examples/farm/frames/manifest_*_of_4.toml --verify
# Arguments after the script's name go to `canopy animate` (they win over
# the scene file), e.g. a smaller shot somewhere else:
#   sbatch examples/farm/slurm_array.sh --size 256x256 -o /scratch/f_%04d.png
# `make test-farm` (docs/farm.md) runs this script on a single-node Slurm.
#SBATCH --job-name=canopy-turntable
#SBATCH --array=0-3
#SBATCH --cpus-per-task=2
#SBATCH --output=canopy-%A_%a.log
set -euo pipefail
# --skip-existing: a requeued task resumes where it stopped.
canopy animate examples/farm/turntable.toml --shard auto --skip-existing \
  --threads "${SLURM_CPUS_PER_TASK:-0}" --quiet "$@"
