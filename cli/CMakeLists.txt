# The commands as a library (everything but main.cpp), so the fuzz target
# fuzz_render runs the very `canopy render` code; main.cpp defines main and
# cli::report (the fuzz target brings a quiet report of its own, as does the
# golden runner tests/golden_runner, which runs `canopy render` in-process).
file(GLOB_RECURSE cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER cli_srcs EXCLUDE REGEX "/main\\.cpp$")
add_library(canopy_cli STATIC ${cli_srcs})
target_include_directories(canopy_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(canopy_cli PUBLIC canopy_gallery canopy_scene canopy_io canopy_npr canopy_plant canopy_raster canopy_core CLI11::CLI11
                                         PkgConfig::HWY PkgConfig::LIBDEFLATE)
# stb's versions for --version (cli/version_text.cpp): stb says them only in
# each header's first line ("stb_image - v2.27 - ...").
foreach(h stb_image stb_image_write)
  find_file(CANOPY_${h}_H ${h}.h PATHS ${STB_INCLUDE_DIRS} NO_DEFAULT_PATH)
  set(v "unknown")
  if(CANOPY_${h}_H)
    file(STRINGS ${CANOPY_${h}_H} first LIMIT_COUNT 1)
    if(first MATCHES " v([0-9.]+) ")
      set(v ${CMAKE_MATCH_1})
    endif()
  endif()
  string(TOUPPER ${h} H)
  set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/version_text.cpp APPEND PROPERTY COMPILE_DEFINITIONS
               CANOPY_${H}_VERSION="${v}")
endforeach()

add_executable(canopy main.cpp)
set_target_properties(canopy PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(canopy PRIVATE canopy_cli)
