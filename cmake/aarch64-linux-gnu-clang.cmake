# As aarch64-linux-gnu-gcc.cmake, with clang --target=aarch64-linux-gnu, which
# takes its C++ library, crt files and linker from the gcc cross toolchain.
set(CMAKE_CXX_COMPILER clang++)
set(CMAKE_CXX_COMPILER_TARGET aarch64-linux-gnu)
include(${CMAKE_CURRENT_LIST_DIR}/aarch64-linux-gnu-gcc.cmake)
