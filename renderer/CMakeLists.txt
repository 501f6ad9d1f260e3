# cornrow_renderer: the middle every front end shares. The mode list, the sampling description
# and the scene builder are GL-free; the Renderer facade drives the slicers, the ray caster and
# the reference.
add_library(cornrow_renderer STATIC mode.cpp scene_builder.cpp renderer.cpp)
target_link_libraries(cornrow_renderer PUBLIC cornrow_slicer cornrow_raycaster cornrow_reference cornrow_gradients)
