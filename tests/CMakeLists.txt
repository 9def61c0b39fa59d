include(GoogleTest)
set(ASE_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Folder of the shared reference data (../shared)")

add_library(ase_test_support STATIC support/test_support.cpp)
target_include_directories(ase_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ase_test_support PUBLIC asekit_core GTest::gtest)
# Where the tests find the sources, ../shared and the built tools, compiled in (the environment
# variables ASE_SOURCE_DIR, ASE_SHARED_DIR and ASE_BIN_DIR override them): gtest_discover_tests
# cannot give a test more than one ENVIRONMENT entry (it splits the list into separate bracket
# arguments), so the tests of another build folder used to run the tools of build/bin.
target_compile_definitions(ase_test_support PRIVATE
  ASE_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ASE_TEST_SHARED_DIR="${ASE_SHARED_DIR}"
  ASE_TEST_BIN_DIR="${CMAKE_BINARY_DIR}/bin")

# One suite per folder, mirroring lib/. Each names the domains it tests.
ase_test_suite(core DEPS asekit_core)
ase_test_suite(io DEPS asekit_io)
ase_test_suite(linalg DEPS asekit_linalg)
ase_test_suite(analysis DEPS asekit_analysis asekit_io)
ase_test_suite(periodic DEPS asekit_periodic asekit_io)
ase_test_suite(structure DEPS asekit_structure asekit_io)
ase_test_suite(aero DEPS asekit_aero asekit_io)
ase_test_suite(aeroelastic DEPS asekit_aeroelastic asekit_io)
ase_test_suite(panel DEPS asekit_panel asekit_io)
ase_test_suite(rotor DEPS asekit_rotor)
ase_test_suite(reduce DEPS asekit_reduce asekit_io)
ase_test_suite(control DEPS asekit_control asekit_io)
ase_test_suite(study DEPS asekit_study)
ase_test_suite(flight DEPS asekit_flight)
ase_test_suite(kinds DEPS asekit_kinds asekit_io)
# Tests that run the built tools and the example scripts; the sanitizer pass of CI turns them off.
option(ASE_TOOL_TESTS "Test the command-line tools and run the examples" ON)
if(ASE_TOOL_TESTS)
  ase_test_suite(tools DEPS asekit_io asekit_periodic asekit_kinds asekit_reduce)
endif()
# Validation against published results, one suite per domain (tests/validation/DOMAIN/).
ase_test_suite(validation/core DEPS asekit_core asekit_io)
ase_test_suite(validation/analysis DEPS asekit_analysis asekit_io)
ase_test_suite(validation/periodic DEPS asekit_periodic asekit_io)
ase_test_suite(validation/structure DEPS asekit_structure asekit_io)
ase_test_suite(validation/aero DEPS asekit_aero asekit_io)
ase_test_suite(validation/aeroelastic DEPS asekit_aeroelastic asekit_io)
ase_test_suite(validation/panel DEPS asekit_panel asekit_io)
ase_test_suite(validation/rotor DEPS asekit_rotor asekit_periodic)
ase_test_suite(validation/flight DEPS asekit_flight)
ase_test_suite(validation/reduce DEPS asekit_reduce asekit_io)
ase_test_suite(validation/control DEPS asekit_control asekit_io)

# Every examples/NAME/run.sh runs end to end as a test: `bash run.sh BIN_DIR OUT_DIR`, exit 0
# required; the script itself checks its results (examples/README.md).
set(_examples "")
if(ASE_TOOL_TESTS)
  file(GLOB _examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*/run.sh)
endif()
foreach(_ex IN LISTS _examples)
  get_filename_component(_dir ${_ex} DIRECTORY)
  get_filename_component(_name ${_dir} NAME)
  add_test(NAME example_${_name}
           COMMAND bash ${_ex} ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/examples-out/${_name}
           WORKING_DIRECTORY ${_dir})
  set_tests_properties(example_${_name} PROPERTIES LABELS example
    ENVIRONMENT "ASE_SOURCE_DIR=${PROJECT_SOURCE_DIR};ASE_SHARED_DIR=${ASE_SHARED_DIR};ASE_QUIET=1")
endforeach()
