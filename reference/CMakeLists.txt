# cornrow_reference: the CPU reference renderer in double precision, GL-free: it links the model
# (core) and nothing of GL, so it runs where no context can be made.
add_library(cornrow_reference STATIC reference_renderer.cpp)
target_link_libraries(cornrow_reference PUBLIC cornrow_core)
