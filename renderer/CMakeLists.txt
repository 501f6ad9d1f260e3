# The middle every front end shares. cornrow_scene_builder, GL-free: the mode list, the sampling
# description and the scene builder (with the renderers' own refusals). cornrow_renderer: the
# Renderer facade that drives the slicers, the ray caster and the reference.
add_library(cornrow_scene_builder STATIC mode.cpp scene_builder.cpp)
target_link_libraries(cornrow_scene_builder PUBLIC cornrow_slice_geometry cornrow_ray_geometry cornrow_reference
  cornrow_gradients)
add_library(cornrow_renderer STATIC renderer.cpp)
target_link_libraries(cornrow_renderer PUBLIC cornrow_scene_builder cornrow_slicer cornrow_raycaster)
