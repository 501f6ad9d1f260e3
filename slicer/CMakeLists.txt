add_library(cornrow_slicer STATIC slice_geometry.cpp slice_plan.cpp slice_renderer.cpp slice_view.cpp)
target_link_libraries(cornrow_slicer PUBLIC cornrow_gl)
