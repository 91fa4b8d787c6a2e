# canopy_anim_bench: whole animation runs per style and mode (docs/benchmarks.md).
# A measurement, not a test: not registered with ctest.
add_executable(canopy_anim_bench anim_bench.cpp)
target_include_directories(canopy_anim_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(canopy_anim_bench PRIVATE canopy_scene canopy_io canopy_npr canopy_plant canopy_raster canopy_core
                                                glm::glm)
