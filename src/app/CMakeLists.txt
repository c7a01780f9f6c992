# App layer: the viewer's tools, camera and scripting; depends on render (and so on core).
add_library(skin_app STATIC
  orbit_controller.cpp
  script.cpp
  joint_picking.cpp
  animation_player.cpp
  settings.cpp
)
target_link_libraries(skin_app PUBLIC skin_render PRIVATE nlohmann_json::nlohmann_json)
