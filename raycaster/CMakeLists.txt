# cornrow_ray_geometry: what the ray caster decides without GL (the visible bricks' faces, the
# scenes it refuses); cornrow_raycaster draws.
add_library(cornrow_ray_geometry STATIC brick_proxy.cpp ray_scene_check.cpp)
target_link_libraries(cornrow_ray_geometry PUBLIC cornrow_core)
add_library(cornrow_raycaster STATIC ray_caster.cpp)
target_link_libraries(cornrow_raycaster PUBLIC cornrow_ray_geometry cornrow_gl)
