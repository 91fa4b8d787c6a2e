# canopy_memory_bench: heap allocations of a repeated frame per style (docs/embedding.md).
add_executable(canopy_memory_bench memory_bench.cpp)
target_include_directories(canopy_memory_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(canopy_memory_bench PRIVATE canopy_scene)
