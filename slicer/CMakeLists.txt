# cornrow_slice_geometry: the slicers' plain C++ (plane / box polygons, the slice plan), GL-free and
# tested without a context; cornrow_slicer draws it.
add_library(cornrow_slice_geometry STATIC slice_geometry.cpp slice_plan.cpp)
target_link_libraries(cornrow_slice_geometry PUBLIC cornrow_core)
add_library(cornrow_slicer STATIC slice_renderer.cpp slice_view.cpp)
target_link_libraries(cornrow_slicer PUBLIC cornrow_slice_geometry cornrow_gl)
