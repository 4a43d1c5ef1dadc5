# One test executable per module folder: tests/<module>/*_test.cc for module folder <module>.
#
# Labels, so a quick check need not run whole scenarios:
#   quick     the tests matching the QUICK gtest filter: unit tests and CLI checks that run no
#             scenario (`ctest -L quick`, well under a minute);
#   scenario  those matching SCENARIO: every repository scenario run closed-loop;
#   slow      the rest (rendering, short runs through the loop, regress end to end).
# QUICK and SCENARIO are lists of positive gtest patterns joined by ':'.
function(followsim_module_tests module)
  cmake_parse_arguments(arg "" "QUICK;SCENARIO" "LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  get_filename_component(name ${module} NAME)
  add_executable(${name}_tests ${sources})
  target_link_libraries(${name}_tests PRIVATE ${arg_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name}_tests PRIVATE
    FOLLOWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FOLLOWSIM_BINARY="$<$<TARGET_EXISTS:followsim>:$<TARGET_FILE:followsim>>")
  followsim_warnings(${name}_tests)
  # One discovery per label; the filters are disjoint, so every test is registered exactly once.
  set(excluded "")
  foreach(label quick scenario)
    string(TOUPPER ${label} key)
    if(arg_${key})
      gtest_discover_tests(${name}_tests TEST_FILTER "${arg_${key}}" DISCOVERY_TIMEOUT 60
                           PROPERTIES TIMEOUT 600 LABELS ${label})
      string(APPEND excluded ":${arg_${key}}")
    endif()
  endforeach()
  if(NOT arg_QUICK STREQUAL "*")
    string(SUBSTRING "${excluded}" 1 -1 excluded)
    gtest_discover_tests(${name}_tests TEST_FILTER "*-${excluded}" DISCOVERY_TIMEOUT 60
                         PROPERTIES TIMEOUT 600 LABELS slow)
  endif()
endfunction()

# The example plugins and tests/plugins' broken ones, for the plugin tests: followsim_plugin_paths().
add_subdirectory(plugins)
followsim_module_tests(tracking QUICK "*" LIBS followsim::tracking)
followsim_module_tests(control QUICK "*" LIBS followsim::control)
followsim_plugin_paths(tracking_tests)
followsim_plugin_paths(control_tests)
followsim_module_tests(scenarios/results QUICK "*" LIBS followsim::results)
followsim_module_tests(scenarios/datasets QUICK "*" LIBS followsim::datasets)
# The command line without the simulator: track and eval (built with FOLLOWSIM_BUILD_SIM=OFF).
followsim_module_tests(tools/nosim QUICK "*" LIBS followsim::datasets)
if(FOLLOWSIM_BUILD_SIM)
  followsim_module_tests(sim QUICK "PersonScript.*:*StaticGeometry*:SocialForce.*:ReactivePeople*:PersonLod.*:LaserScanner*" LIBS followsim::sim)
  followsim_module_tests(scenarios/spec QUICK "ScenarioSpec.*:ScenarioClearance.*:ScenarioBounds.*:ScenarioFiles.*:Sweep.*:RunList.*:*Generator*" LIBS followsim::spec)
  followsim_plugin_paths(spec_tests)
  followsim_module_tests(scenarios/loop
    QUICK "Metrics.*:SafetyMetrics.*:RenderBounds.*"
    SCENARIO "Repository/EveryScenario.*:Scenarios.*:DoorwayFollow.*:FollowerScan.*:CornerOncoming.*:CrowdPath.*:Passing/StereoTrackerChallenge.*:TestSeeds/TestSplitIdentity.*:ChallengeLabels.*"
    LIBS followsim::loop)
  followsim_module_tests(tools/regress QUICK "*" LIBS followsim::regress)
  followsim_module_tests(tools
    QUICK "PluginErrors.*:CliBounds.*:Cli.MissingScenarioFileIsNamed:Cli.UnknownKeyNamesFileLineAndKey:Cli.MalformedYamlNamesFileAndLine:Regress.ListShowsTheShardOfTheSortedRunList:Regress.BadShardAndMissingPathAreBadInput:RegressSweep.ShardsOverASweepFileHoldEveryVariantOnce"
    SCENARIO "RegressThumbnails.*:ChallengeSet.*"
    LIBS followsim::loop)
  followsim_plugin_paths(tools_tests)
endif()

if(FOLLOWSIM_BUILD_SIM)
  # tools/slurm_regress.sh on a real single-node Slurm (tools/slurm_local.sh); skipped, with the
  # reason, where Slurm cannot start (not root, slurm-wlm or munge missing).
  add_test(NAME Slurm.RegressArrayAndMergeOnALocalCluster
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/slurm_regress_test.sh $<TARGET_FILE:followsim>)
  set_tests_properties(Slurm.RegressArrayAndMergeOnALocalCluster PROPERTIES
                       LABELS slow SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
endif()

# The Python package (tests/python/, pytest from /usr/bin/python3 or Python3_EXECUTABLE): short
# runs through the loop, so labelled slow.
if(TARGET followsim_python)
  add_test(NAME python.followsim
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.followsim PROPERTIES LABELS slow TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${FOLLOWSIM_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;FOLLOWSIM_BINARY=$<TARGET_FILE:followsim>")
endif()

# Fuzz targets (tests/fuzz/<name>_fuzz.cc). Every build has a replay executable per target that
# runs its seed corpus and the crash inputs kept as regression tests (tests/fuzz/corpus/<name>/);
# the `fuzz` preset (clang, FOLLOWSIM_FUZZ) builds the libFuzzer executables instead
# (tools/fuzz.sh runs them).
set(fuzz_libs calibration followsim::tracking labels followsim::datasets sequence followsim::datasets
              png followsim::datasets)
if(FOLLOWSIM_BUILD_SIM)
  list(APPEND fuzz_libs scenario followsim::spec)
endif()
while(fuzz_libs)
  list(POP_FRONT fuzz_libs name lib)
  if(FOLLOWSIM_FUZZ)
    add_executable(fuzz_${name} fuzz/${name}_fuzz.cc)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${name} fuzz/${name}_fuzz.cc fuzz/replay_main.cc)
    add_test(NAME Fuzz.${name}.ReplaysItsCorpus COMMAND fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${name})
    set_tests_properties(Fuzz.${name}.ReplaysItsCorpus PROPERTIES LABELS quick TIMEOUT 120)
  endif()
  target_link_libraries(fuzz_${name} PRIVATE ${lib})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
endwhile()
