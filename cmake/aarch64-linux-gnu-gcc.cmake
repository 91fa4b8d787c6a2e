# Cross build for arm64 with Debian's crossbuild-essential-arm64 against the
# multiarch :arm64 packages (scripts/setup-cross.sh installs both). Tests and
# the golden runner run under qemu-user with -cpu max (NEON, SVE, SVE2), so
# ctest in such a build runs the suite emulated. docs/determinism.md.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
if(NOT CMAKE_CXX_COMPILER)
  set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
endif()
# The :arm64 .pc files only (Debian ships no aarch64-linux-gnu-pkg-config
# wrapper); arch-independent ones (glm, CLI11) are found by CMake config.
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/aarch64-linux-gnu/pkgconfig:/usr/share/pkgconfig)
set(ENV{PKG_CONFIG_PATH} "")
# The arm64 loader and libraries are the multiarch ones (libc6:arm64 and
# the rest, pulled in by the :arm64 -dev packages), so qemu needs no -L.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64;-cpu;max)
