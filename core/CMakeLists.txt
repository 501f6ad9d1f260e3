# cornrow_core: the GL-free model (volumes, images, classification maths, shader composition).
add_library(cornrow_core STATIC
  atomic_file.cpp
  brick_layout.cpp
  brick_order.cpp
  brick_ranges.cpp
  camera.cpp
  gradient_volume.cpp
  image.cpp
  image_io.cpp
  input_limits.cpp
  mapped_file.cpp
  image_labels.cpp
  image_metrics.cpp
  orientation.cpp
  preintegration.cpp
  render_scale.cpp
  shader_composer.cpp
  text_file.cpp
  texture_data.cpp
  tiff_errors.cpp
  transfer_function.cpp
  volume.cpp
  volume_statistics.cpp)
target_link_libraries(cornrow_core
  PUBLIC cornrow_defaults cornrow_shaders glm::glm Threads::Threads
  PRIVATE TIFF::TIFF PNG::PNG nlohmann_json::nlohmann_json)

# cornrow_gl: thin RAII wrappers over GL 3.3 core, loaded through GLEW. It does not choose a GL
# provider: link exactly one of the context back ends below into an executable.
add_library(cornrow_gl STATIC
  gl/brick_cache.cpp
  gl/chunk_binders.cpp
  gl/frame_timer.cpp
  gl/framebuffer.cpp
  gl/gl_info.cpp
  gl/program.cpp
  gl/program_cache.cpp
  gl/reduced_resolution.cpp
  gl/sampling_roofline.cpp
  gl/saturation_stencil.cpp
  gl/scene_textures.cpp
  gl/scoped_render_state.cpp
  gl/stage_clock.cpp
  gl/texture_upload.cpp
  gl/volume_texture.cpp)
target_link_libraries(cornrow_gl PUBLIC cornrow_core GLEW::GLEW)

# The back ends are object libraries: their objects always link (HeadlessContext::create and the
# glXGetProcAddressARB interposer live there). The OSMesa back end. OSMesa must come before GLEW's libGL in the link so that its gl* symbols
# are the ones the process uses.
add_library(cornrow_context_osmesa OBJECT gl/osmesa_context.cpp)
target_link_libraries(cornrow_context_osmesa PUBLIC PkgConfig::OSMESA cornrow_gl)

if(CORNROW_BUILD_EGL)
  add_library(cornrow_context_egl OBJECT gl/egl_context.cpp)
  target_link_libraries(cornrow_context_egl PUBLIC OpenGL::EGL OpenGL::OpenGL cornrow_gl)
endif()
