canopy_module(scene)
target_link_libraries(canopy_scene ${CANOPY_SCOPE} canopy_core canopy_raster canopy_plant canopy_npr canopy_io)
