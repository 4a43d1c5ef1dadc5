file(GLOB FOLLOWSIM_SCENARIOS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(followsim_scenarios STATIC ${FOLLOWSIM_SCENARIOS_SOURCES})
add_library(followsim::scenarios ALIAS followsim_scenarios)
target_include_directories(followsim_scenarios PUBLIC ${PROJECT_SOURCE_DIR})
# ISA-L (Debian libisal-dev): igzip and CRC-32 for the dataset's PNG encoder (png_writer.cc).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ISAL REQUIRED IMPORTED_TARGET libisal)
target_link_libraries(followsim_scenarios
  PUBLIC followsim::sim followsim::tracking followsim::control yaml-cpp nlohmann_json::nlohmann_json
         ${OpenCV_LIBS} Eigen3::Eigen
  PRIVATE fmt::fmt PkgConfig::ISAL)
target_compile_definitions(followsim_scenarios PRIVATE
  FOLLOWSIM_DEFAULT_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")
followsim_warnings(followsim_scenarios)
