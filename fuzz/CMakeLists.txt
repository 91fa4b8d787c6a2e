# libFuzzer targets (clang only): every fuzz_*.cpp here is one executable.
# `make fuzz` / `make fuzz-replay` use build-asan: the whole library
# under ASan + UBSan and -fsanitize=fuzzer-no-link, so coverage reaches into
# the code under test; see docs/fuzzing.md.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CANOPY_FUZZ needs clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
file(GLOB fuzz_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${fuzz_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE canopy_io)
  if(name STREQUAL "fuzz_render")
    target_link_libraries(${name} PRIVATE canopy_cli)
  endif()
  if(name STREQUAL "fuzz_image")
    # stb_image 2.27 (Debian 12's) has two known arithmetic faults on corrupt
    # JPEG scans, both fixed upstream in 2.28: a shift by 32 when the bit
    # reader drains more bits than it has, and DC predictions added without
    # an overflow check. Neither reaches memory (ASan sees nothing) and
    # regression tests pin what the files give. Only these two checks are off,
    # only in the TU holding stb's code, so the fuzzer looks past them for real
    # bugs. docs/fuzzing.md, findings 7 and 8.
    target_compile_options(${name} PRIVATE -fno-sanitize=shift-exponent,signed-integer-overflow)
  endif()
endforeach()
