# One test executable per module folder: tests/<module>/*_test.cc.
function(followsim_module_tests module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  add_executable(${module}_tests ${sources})
  target_link_libraries(${module}_tests PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${module}_tests PRIVATE
    FOLLOWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FOLLOWSIM_BINARY="$<$<TARGET_EXISTS:followsim>:$<TARGET_FILE:followsim>>")
  followsim_warnings(${module}_tests)
  gtest_discover_tests(${module}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

followsim_module_tests(tracking followsim::tracking)
followsim_module_tests(control followsim::control)
if(FOLLOWSIM_BUILD_SIM)
  followsim_module_tests(sim followsim::sim)
  followsim_module_tests(scenarios followsim::scenarios)
  followsim_module_tests(tools followsim::scenarios)
endif()
