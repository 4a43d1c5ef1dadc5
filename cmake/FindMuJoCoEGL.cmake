# Debian's mujocoConfig.cmake names /usr/include/libqhull_r, which only libqhull-dev provides;
# find the library and headers directly so that package is not needed.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
add_library(followsim_mujoco INTERFACE)
target_include_directories(followsim_mujoco SYSTEM INTERFACE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(followsim_mujoco INTERFACE ${MUJOCO_LIBRARY})
add_library(followsim::mujoco ALIAS followsim_mujoco)

find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
