# canopy_bench: the rasterizer side by side with Mesa's llvmpipe (docs/benchmarks.md).
# Not registered with ctest: timings are measurements, not tests. Builds
# without OSMesa too, and then measures Canopy alone.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(bench_srcs)
  add_executable(canopy_bench ${bench_srcs})
  target_include_directories(canopy_bench PRIVATE ${PROJECT_SOURCE_DIR})
  # Only what it measures: the bench must not wait for (or break with) the other modules.
  target_link_libraries(canopy_bench PRIVATE canopy_raster canopy_core glm::glm Threads::Threads)
  if(OSMESA_FOUND)
    target_link_libraries(canopy_bench PRIVATE PkgConfig::OSMESA)
    target_compile_definitions(canopy_bench PRIVATE CANOPY_HAVE_OSMESA=1)
  else()
    message(STATUS "canopy_bench: OSMesa not found, the llvmpipe peer is left out")
  endif()
endif()
add_subdirectory(blobs) # canopy_blob_bench (bench/blobs/)
add_subdirectory(regions) # canopy_region_bench (bench/regions/)
add_subdirectory(animate) # canopy_anim_bench (bench/animate/)
add_subdirectory(png) # canopy_png_bench (bench/png/)
add_subdirectory(mesh) # canopy_mesh_bench (bench/mesh/)
add_subdirectory(memory) # canopy_memory_bench (bench/memory/)
