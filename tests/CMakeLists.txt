# One Catch2 executable per module folder under tests/ (tests/raster -> test_raster),
# each run by ctest. The Catch2 main is compiled once and shared.
add_library(canopy_catch_main STATIC catch_main.cpp)
target_link_libraries(canopy_catch_main PUBLIC Catch2::Catch2)

set(CANOPY_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(CANOPY_GOLDEN ${CMAKE_CURRENT_SOURCE_DIR}/golden)

file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  get_filename_component(name ${dir} NAME)
  if(NOT IS_DIRECTORY ${dir} OR name STREQUAL "data" OR name STREQUAL "golden")
    continue()
  endif()
  file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT srcs)
    continue()
  endif()
  add_executable(test_${name} ${srcs})
  target_include_directories(test_${name} PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_${name} PRIVATE canopy_catch_main canopy_io canopy_npr canopy_plant canopy_raster canopy_core)
  target_compile_definitions(test_${name} PRIVATE
    CANOPY_TEST_DATA="${CANOPY_TEST_DATA}" CANOPY_GOLDEN="${CANOPY_GOLDEN}"
    CANOPY_BINARY="$<TARGET_FILE:canopy>")
  add_dependencies(test_${name} canopy)
  add_test(NAME ${name} COMMAND test_${name})
  # A hang fails the run instead of stalling CI (the slowest suite takes
  # well under a minute, under the sanitizers too).
  set_tests_properties(${name} PROPERTIES TIMEOUT 600)
endforeach()
