# One Catch2 executable per module folder under tests/ (tests/raster -> test_raster),
# each run by ctest. The Catch2 main is compiled once and shared.
add_library(canopy_catch_main STATIC catch_main.cpp)
target_link_libraries(canopy_catch_main PUBLIC Catch2::Catch2)

set(CANOPY_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(CANOPY_GOLDEN ${CMAKE_CURRENT_SOURCE_DIR}/golden)

file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  get_filename_component(name ${dir} NAME)
  if(NOT IS_DIRECTORY ${dir} OR name STREQUAL "data" OR name STREQUAL "golden" OR name STREQUAL "golden_runner"
     OR name STREQUAL "install_consumer")
    continue()
  endif()
  file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT srcs)
    continue()
  endif()
  add_executable(test_${name} ${srcs})
  target_include_directories(test_${name} PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_${name} PRIVATE canopy_catch_main canopy_gallery canopy_scene canopy_io canopy_npr canopy_plant canopy_raster canopy_core)
  target_compile_definitions(test_${name} PRIVATE
    CANOPY_TEST_DATA="${CANOPY_TEST_DATA}" CANOPY_GOLDEN="${CANOPY_GOLDEN}"
    CANOPY_BINARY="$<TARGET_FILE:canopy>")
  add_dependencies(test_${name} canopy)
  add_test(NAME ${name} COMMAND test_${name})
  # A hang fails the run instead of stalling CI (the slowest suite takes
  # well under a minute, under the sanitizers too).
  set_tests_properties(${name} PROPERTIES TIMEOUT 600)
endforeach()

# canopy_golden: every golden scene on every compiled Highway target against
# tests/golden/HASHES; also the program each leg of `make test-cross` runs
# (docs/determinism.md). Not Catch2: it has its own main and options.
add_executable(canopy_golden golden_runner/golden_runner.cpp)
target_include_directories(canopy_golden PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(canopy_golden PRIVATE canopy_cli PkgConfig::HWY)
target_compile_definitions(canopy_golden PRIVATE CANOPY_TEST_DATA="${CANOPY_TEST_DATA}"
                                                 CANOPY_GOLDEN="${CANOPY_GOLDEN}")
add_test(NAME golden_hashes COMMAND canopy_golden --targets all)
set_tests_properties(golden_hashes PROPERTIES TIMEOUT 600)

# A consumer's flags (docs/determinism.md): the same runner built as a
# program of theirs would be, against the library built with Canopy's own
# flags; `make test-cross` builds and runs these (not part of `all`:
# -march=native is this machine's). Later flags win over the project's
# -ffp-contract=off -fno-fast-math, and CANOPY_OWN_FP_FLAGS keeps the
# libraries' INTERFACE (Canopy::flags) from adding them again after these.
foreach(leg consumer fastmath)
  add_executable(canopy_golden_${leg} EXCLUDE_FROM_ALL golden_runner/golden_runner.cpp)
  target_include_directories(canopy_golden_${leg} PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(canopy_golden_${leg} PRIVATE canopy_cli)
  target_compile_definitions(canopy_golden_${leg} PRIVATE CANOPY_GOLDEN_CONSUMER
    CANOPY_TEST_DATA="${CANOPY_TEST_DATA}" CANOPY_GOLDEN="${CANOPY_GOLDEN}")
  target_compile_options(canopy_golden_${leg} PRIVATE -O3 -march=native -ffp-contract=fast)
  set_target_properties(canopy_golden_${leg} PROPERTIES CANOPY_OWN_FP_FLAGS ON)
endforeach()
target_compile_options(canopy_golden_fastmath PRIVATE -ffast-math)
