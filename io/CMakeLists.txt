canopy_module(io)
target_link_libraries(canopy_io ${CANOPY_SCOPE} canopy_core canopy_raster canopy_plant canopy_npr PkgConfig::STB PkgConfig::LIBDEFLATE tomlplusplus::tomlplusplus)
