#!/usr/bin/env bash
# Installs, by Debian package name, everything Canopy builds and tests with.
# Idempotent and silent when all is present; needs root (or sudo) only when
# something is missing.
set -euo pipefail
pkgs=(build-essential cmake make pkg-config git clang libclang-rt-14-dev
      libglm-dev libhwy-dev libstb-dev libdeflate-dev libcli11-dev libtomlplusplus-dev catch2
      libbenchmark-dev libosmesa6-dev parallel chromium)
# --cross (make test-cross): also arm64: the cross compiler, qemu-user, and
# the :arm64 builds of the libraries Canopy links (multiarch; GLM, CLI11 and
# Catch2 are header-only and serve both).
cross=0
if [ "${1:-}" = "--cross" ]; then
  cross=1
  pkgs+=(crossbuild-essential-arm64 qemu-user libc6:arm64 libstdc++6:arm64
         libhwy-dev:arm64 libstb-dev:arm64 libdeflate-dev:arm64
         libtomlplusplus-dev:arm64)
fi
missing=()
for p in "${pkgs[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "setup: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
if [ "$cross" = 1 ] && ! dpkg --print-foreign-architectures | grep -qx arm64; then
  $sudo dpkg --add-architecture arm64
fi
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
