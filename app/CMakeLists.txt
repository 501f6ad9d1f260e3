# The command-line program, built twice from the same sources: `cornrow` on OSMesa and
# `cornrow-egl` on EGL. One process holds one GL provider, so the choice is made at link time.
add_library(cornrow_app STATIC bench_command.cpp compare_command.cpp info_command.cpp render_command.cpp render_options.cpp)
target_link_libraries(cornrow_app PUBLIC cornrow_datasets cornrow_gradients cornrow_slicer cornrow_raycaster cornrow_gl
  PRIVATE nlohmann_json::nlohmann_json)

add_executable(cornrow main.cpp)
target_link_libraries(cornrow PRIVATE cornrow_context_osmesa cornrow_app)

if(CORNROW_BUILD_EGL)
  add_executable(cornrow-egl main.cpp)
  target_link_libraries(cornrow-egl PRIVATE cornrow_context_egl cornrow_app)
endif()
