cmake_minimum_required(VERSION 3.25)
project(followsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(FOLLOWSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FOLLOWSIM_BUILD_SIM "Build sim/ and everything that runs it (needs MuJoCo and EGL); without it, tracking/, control/, the result and dataset readers, and a followsim with track and eval" ON)
option(FOLLOWSIM_FUZZ "Build the libFuzzer targets of tests/fuzz/ (clang; the fuzz preset) instead of their replay executables" OFF)
option(FOLLOWSIM_BUILD_PYTHON "Build the Python package followsim (python/) when pybind11 is found; needs the simulator" ON)

include(cmake/FollowsimWarnings.cmake)

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs objdetect video videoio tracking calib3d)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Where the data files live when nothing overrides it (FOLLOWSIM_MODELS_DIR, FOLLOWSIM_SCENARIOS_DIR).
set(FOLLOWSIM_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# Before the module libraries: the Python extension needs them position-independent.
if(FOLLOWSIM_BUILD_SIM AND FOLLOWSIM_BUILD_PYTHON)
  include(cmake/FollowsimPython.cmake)
endif()

find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

# One library per module folder; dependencies point one way:
# tools -> scenarios (loop -> spec, datasets -> results) -> sim, control -> tracking.
add_subdirectory(tracking)
add_subdirectory(control)
if(FOLLOWSIM_BUILD_SIM)
  include(cmake/FindMuJoCoEGL.cmake)
  find_package(yaml-cpp REQUIRED)
  add_subdirectory(sim)
endif()
add_subdirectory(scenarios)
add_subdirectory(tools)
if(FOLLOWSIM_PYTHON)
  add_subdirectory(tools/python)
endif()
add_subdirectory(tools/plugins)  # the example tracker and controller plugins (README, "Plugins")

if(FOLLOWSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
