add_library(cornrow_raycaster STATIC brick_proxy.cpp ray_caster.cpp ray_scene_check.cpp)
target_link_libraries(cornrow_raycaster PUBLIC cornrow_gl)
