add_library(followsim_spec STATIC
  yaml_reader.cc
  spec.cc
  sweep.cc
  randomize.cc
  run_list.cc
  generator.cc
  scene_clearance.cc
)
add_library(followsim::spec ALIAS followsim_spec)
target_include_directories(followsim_spec PUBLIC ${PROJECT_SOURCE_DIR})
# The scene's plain configuration types come from sim/scene_config.h; tracker and follower
# parameters from tracking/ and control/.
target_link_libraries(followsim_spec
  PUBLIC followsim::sim followsim::tracking followsim::control nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp fmt::fmt)
target_compile_definitions(followsim_spec PRIVATE
  FOLLOWSIM_DEFAULT_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")
followsim_warnings(followsim_spec)
