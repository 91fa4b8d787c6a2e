# canopy_mesh_bench: inferring a tree from a big mesh, io/mesh_tree, on a
# generated tree of 200 000 leaf cards (docs/benchmarks.md). A measurement,
# not a test: not registered with ctest.
add_executable(canopy_mesh_bench mesh_bench.cpp)
target_include_directories(canopy_mesh_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(canopy_mesh_bench PRIVATE canopy_io)
