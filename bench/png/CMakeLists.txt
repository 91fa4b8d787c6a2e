# canopy_png_bench: PNG encoding of real renders, io/png_encode (libdeflate)
# beside stb_image_write (docs/benchmarks.md). A measurement, not a test: not
# registered with ctest. Links the CLI to render its frames in-process.
add_executable(canopy_png_bench png_bench.cpp)
target_include_directories(canopy_png_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(canopy_png_bench PRIVATE canopy_cli PkgConfig::STB)
