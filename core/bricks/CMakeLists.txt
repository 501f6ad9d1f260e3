# Bricks, GL-free: the layout (with aprons), the visibility order, the value ranges that tell
# empty space.
add_library(cornrow_bricks STATIC brick_layout.cpp brick_order.cpp brick_ranges.cpp)
target_link_libraries(cornrow_bricks PUBLIC cornrow_scene)
