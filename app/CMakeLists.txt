# The command-line program, built twice from the same sources: `cornrow` on OSMesa and
# `cornrow-egl` on EGL. One process holds one GL provider, so the choice is made at link time.
add_library(cornrow_app STATIC
  options.cpp layer_inputs.cpp
  render_command.cpp compare_command.cpp info_command.cpp
  bench/bench_command.cpp bench/bench_report.cpp bench/reference_cache.cpp bench/sampling_roofline.cpp)
cornrow_embed_shaders(cornrow_app cornrow::app::bench::embedded app/bench/shaders/bench_shaders.h
  ${CMAKE_CURRENT_SOURCE_DIR}/bench/shaders/bench_roofline.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/bench/shaders/bench_roofline_slices.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/bench/shaders/bench_roofline_slices.vert)
target_link_libraries(cornrow_app PUBLIC cornrow_levers cornrow_datasets cornrow_renderer cornrow_gl
  PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(cornrow_app PRIVATE CORNROW_VERSION="${PROJECT_VERSION}")

add_executable(cornrow main.cpp)
target_link_libraries(cornrow PRIVATE cornrow_context_osmesa cornrow_app)

if(CORNROW_BUILD_EGL)
  add_executable(cornrow-egl main.cpp)
  target_link_libraries(cornrow-egl PRIVATE cornrow_context_egl cornrow_app)
endif()

# The desktop viewer: GLFW + GLX, its own executable (see docs/design.md on GL providers). Dear ImGui is
# Debian's libimgui-dev; its GLFW and OpenGL 3 backends ship as example sources and are compiled here.
pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
set(imgui_backends /usr/share/doc/libimgui-dev/examples/backends)
if(IMGUI_FOUND AND EXISTS ${imgui_backends}/imgui_impl_glfw.cpp)
  add_library(cornrow_imgui_backends STATIC ${imgui_backends}/imgui_impl_glfw.cpp ${imgui_backends}/imgui_impl_opengl3.cpp)
  target_include_directories(cornrow_imgui_backends PUBLIC /usr/include/imgui /usr/include/imgui/backends)
  # Debian's example sources are not ours to fix: no -Werror for them.
  target_compile_options(cornrow_imgui_backends PRIVATE -w)
  target_link_libraries(cornrow_imgui_backends PUBLIC PkgConfig::IMGUI glfw OpenGL::GL ${CMAKE_DL_LIBS})
  # The viewer's logic as a library, so that tests drive it without an event loop; the GL-free
  # parts (view_state, view_layout, transfer_editor, box_editor, histogram_2d, layer_list,
  # split_view) are tested without a display.
  add_library(cornrow_viewer STATIC
    viewer/viewer.cpp viewer/viewer_input.cpp viewer/viewer_panel.cpp viewer/layer_panel.cpp viewer/transfer_canvas.cpp
    viewer/viewer_frames.cpp viewer/picture_labels.cpp viewer/view_state.cpp viewer/view_layout.cpp viewer/transfer_editor.cpp
    viewer/box_editor.cpp viewer/histogram_2d.cpp viewer/layer_list.cpp viewer/split_view.cpp viewer/label_pick.cpp)
  target_link_libraries(cornrow_viewer PUBLIC cornrow_app cornrow_imgui_backends PRIVATE nlohmann_json::nlohmann_json)
  add_executable(cornrow-view viewer/viewer_main.cpp)
  target_link_libraries(cornrow-view PRIVATE cornrow_viewer)
else()
  message(STATUS "libimgui-dev not found: cornrow-view is not built")
endif()
