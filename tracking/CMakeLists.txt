add_library(followsim_tracking STATIC
  camera_model.cc
  types.cc
  tracker.cc
  trackers.cc
  oracle_tracker.cc
  opencv_trackers.cc
  stereo_range.cc
  depth_scan.cc
  ground_kalman.cc
  assignment.cc
  other_people.cc
  appearance_model.cc
  hog_person_detector.cc
  stereo_person_tracker.cc
  plugin_library.cc
  tracker_plugin.cc
)
add_library(followsim::tracking ALIAS followsim_tracking)
target_include_directories(followsim_tracking PUBLIC ${PROJECT_SOURCE_DIR})
# dlopen, for plugins (tracking/plugin_library.h).
target_link_libraries(followsim_tracking PUBLIC ${OpenCV_LIBS} Eigen3::Eigen ${CMAKE_DL_LIBS})
followsim_warnings(followsim_tracking)
