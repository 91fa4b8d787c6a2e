#!/bin/bash
# One machine, GNU parallel: 3 shards side by side (1 thread each), then
# the manifests checked. The frames are the bytes one process would write.
set -euo pipefail
parallel --will-cite --halt now,fail=1 \
  canopy animate examples/farm/turntable.toml --shard {}/3 --threads 1 --quiet ::: 0 1 2
canopy check-manifests examples/farm/frames/manifest_{0,1,2}_of_3.toml --verify
