# What one frame shows, GL-free: each part here has a GLSL twin in shaders/common_*.glsl.
add_library(cornrow_scene STATIC camera.cpp label_layer.cpp label_table.cpp preintegration.cpp render_scale.cpp sample_filter.cpp transfer_function.cpp
            transfer_function_2d.cpp)
target_link_libraries(cornrow_scene PUBLIC cornrow_volume PRIVATE nlohmann_json::nlohmann_json)
