file(GLOB FOLLOWSIM_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(followsim_sim STATIC ${FOLLOWSIM_SIM_SOURCES})
add_library(followsim::sim ALIAS followsim_sim)
target_include_directories(followsim_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(followsim_sim
  PUBLIC followsim::tracking followsim::mujoco ${OpenCV_LIBS} Eigen3::Eigen
  PRIVATE OpenGL::EGL OpenGL::OpenGL fmt::fmt)
target_compile_definitions(followsim_sim PRIVATE
  FOLLOWSIM_DEFAULT_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
followsim_warnings(followsim_sim)
# The mask scan's row loops vectorize at -O3 only.
set_source_files_properties(instance_masks.cc PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno;-fno-trapping-math")
