# cornrow_shaders: every GLSL file of this folder embedded as C++ raw strings (see README.md), and
# the composer that assembles a program's stages from them. GL-free.
file(GLOB shader_files CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag)
add_library(cornrow_shaders STATIC shader_composer.cpp shader_sources.h)
cornrow_embed_shaders(cornrow_shaders cornrow::shaders shaders/shader_sources.h ${shader_files})
target_link_libraries(cornrow_shaders PUBLIC cornrow_defaults)
