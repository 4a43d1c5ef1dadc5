add_library(followsim_control STATIC
  controller.cc
  follower.cc
  target_search.cc
  local_planner.cc
  path_follower.cc
  scan_people.cc
  target_velocity.cc
  controller_plugin.cc
)
add_library(followsim::control ALIAS followsim_control)
target_include_directories(followsim_control PUBLIC ${PROJECT_SOURCE_DIR})
# Only the tracking/ types are used (header-level); no OpenCV algorithms, no MuJoCo.
target_link_libraries(followsim_control PUBLIC followsim::tracking Eigen3::Eigen)
followsim_warnings(followsim_control)
