file(GLOB FOLLOWSIM_TOOLS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(followsim ${FOLLOWSIM_TOOLS_SOURCES})
target_link_libraries(followsim PRIVATE followsim::scenarios CLI11::CLI11 fmt::fmt)
followsim_warnings(followsim)
