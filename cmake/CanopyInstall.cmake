# `cmake --install`: the public headers under include/canopy/ (module layout
# kept: include/canopy/raster/rasterizer.hpp), the libraries, the CMake
# package (find_package(Canopy CONFIG) -> Canopy::canopy, Canopy::core ...
# Canopy::io, Canopy::flags) and canopy.pc for pkg-config; the program when
# CANOPY_CLI is on. docs/embedding.md.
include(CMakePackageConfigHelpers)

set(CANOPY_MODULES core raster plant npr io scene gallery)
set(CANOPY_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Canopy)

# Headers no public header includes and no library user needs: the stages of
# one implementation, SIMD row layouts and helpers private to a module. The
# SIMD kernels' -inl.h files (Highway foreach_target includes) are never
# installed; cli/ is a program, not a library. Every other header of the seven
# modules is public, and `make test-install` compiles all installed headers
# together, so one that includes a header left out here fails there.
set(CANOPY_PRIVATE_HEADERS
    raster/pipeline.hpp           # the rasterizer's internal stages (rasterizer.hpp is the API)
    raster/shade_phong.hpp        # canopy::raster::detail: the SIMD shading rows
    plant/lsystem/grammar.hpp     # the compiled grammar, private to plant/lsystem
    plant/lsystem/expr.hpp        # its expression bytecode
    plant/lsystem/preprocess.hpp  # the cpp subset the parser runs first
    plant/presets/preset_sources.hpp # the preset texts (plant/presets.hpp is the API)
    npr/regions/lookup.hpp        # the region style's per-pixel SIMD kernel
    npr/blobs/blob_work.hpp       # one blob's passes and the frame's loop: their shared parts
    npr/blobs/grow_plane.hpp      # a G-buffer plane grown in place, for two of the blob passes
    io/toml_values.hpp            # toml++ helpers shared by io's style readers
    gallery/no_throw.hpp          # the figure makers' exception guard
)

foreach(module ${CANOPY_MODULES})
  file(GLOB_RECURSE headers RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/${module}/*.hpp)
  list(REMOVE_ITEM headers ${CANOPY_PRIVATE_HEADERS})
  foreach(header ${headers})
    get_filename_component(dir ${header} DIRECTORY)
    install(FILES ${PROJECT_SOURCE_DIR}/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/canopy/${dir}
            COMPONENT devel)
  endforeach()
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/generated/canopy/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/canopy
        COMPONENT devel)

# In the tree, headers include each other from the repository root
# ("raster/camera.hpp"); installed, that is include/canopy/, which is not on a
# consumer's include path (it would put Canopy's core/ and io/ beside the
# consumer's own folders). So the installed copies say "canopy/raster/camera.hpp"
# and need -I<prefix>/include only. Only the #include lines change.
install(
  CODE "
  set(canopy_inc \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_INCLUDEDIR}/canopy\")
  file(GLOB_RECURSE canopy_headers \"\${canopy_inc}/*.hpp\")
  foreach(h \${canopy_headers})
    file(READ \"\${h}\" text)
    string(REGEX REPLACE \"#include \\\"(core|raster|plant|npr|io|scene|gallery)/\" \"#include \\\"canopy/\\\\1/\" fixed \"\${text}\")
    if(NOT fixed STREQUAL text)
      file(WRITE \"\${h}\" \"\${fixed}\")
    endif()
  endforeach()"
  COMPONENT devel)

set(CANOPY_EXPORTED canopy_flags canopy_all)
foreach(module ${CANOPY_MODULES})
  list(APPEND CANOPY_EXPORTED canopy_${module})
endforeach()
install(
  TARGETS ${CANOPY_EXPORTED}
  EXPORT CanopyTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT devel
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(EXPORT CanopyTargets NAMESPACE Canopy:: DESTINATION ${CANOPY_CMAKE_DIR} COMPONENT devel)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/CanopyConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/CanopyConfig.cmake INSTALL_DESTINATION ${CANOPY_CMAKE_DIR})
# 0.x: a minor version may change the API, so only the same 0.minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/CanopyConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/CanopyConfig.cmake ${PROJECT_BINARY_DIR}/CanopyConfigVersion.cmake
        DESTINATION ${CANOPY_CMAKE_DIR} COMPONENT devel)

# canopy.pc: the libraries in link order (gallery needs scene needs io needs npr
# needs plant needs raster needs core), then the dependencies' own .pc files. A static Canopy
# needs their libraries at link time, so they are Requires; a shared one
# carries its links itself, so only glm (the headers include it) is.
string(REPLACE ";" " " CANOPY_PC_CFLAGS "${CANOPY_DETERMINISM_FLAGS}")
set(CANOPY_PC_LIBS "")
foreach(module gallery scene io npr plant raster core)
  string(APPEND CANOPY_PC_LIBS " -lcanopy_${module}")
endforeach()
if(CANOPY_SHARED)
  set(CANOPY_PC_REQUIRES "glm")
  set(CANOPY_PC_REQUIRES_PRIVATE "libhwy stb libdeflate tomlplusplus")
  set(CANOPY_PC_LIBS_PRIVATE "-pthread")
  set(CANOPY_PC_THREADS "")
else()
  set(CANOPY_PC_REQUIRES "glm libhwy stb libdeflate tomlplusplus")
  set(CANOPY_PC_REQUIRES_PRIVATE "")
  set(CANOPY_PC_LIBS_PRIVATE "")
  set(CANOPY_PC_THREADS " -pthread")
endif()
file(RELATIVE_PATH CANOPY_PC_TO_PREFIX /root/${CMAKE_INSTALL_LIBDIR}/pkgconfig /root)
string(REGEX REPLACE "/$" "" CANOPY_PC_TO_PREFIX "${CANOPY_PC_TO_PREFIX}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/canopy.pc.in ${PROJECT_BINARY_DIR}/canopy.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/canopy.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT devel)

if(CANOPY_CLI)
  install(TARGETS canopy RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
endif()
