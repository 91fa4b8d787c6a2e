canopy_module(gallery)
target_link_libraries(canopy_gallery ${CANOPY_SCOPE} canopy_core canopy_raster canopy_plant canopy_npr canopy_scene)
