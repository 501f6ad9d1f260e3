# cornrow_levers: the lever registry and everything derived from it (parsing, help, the copied
# render line, the state file), GL-free: front ends that own no GL context use it too.
add_library(cornrow_levers STATIC codecs.cpp command_line.cpp help.cpp number_text.cpp parse.cpp registry.cpp
  state_json.cpp)
target_link_libraries(cornrow_levers PUBLIC cornrow_scene_builder cornrow_datasets nlohmann_json::nlohmann_json)
