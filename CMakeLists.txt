cmake_minimum_required(VERSION 3.25)
project(asekit VERSION 0.1.0 LANGUAGES C CXX Fortran
        DESCRIPTION "Aeroservoelastic, rotorcraft and wind-turbine linear models and their analysis")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_program(CCACHE_PROGRAM ccache)
# optional: speeds up rebuilds in several build folders; a launcher given on the command line
# (-DCMAKE_CXX_COMPILER_LAUNCHER=..., a timing wrapper say) is kept.
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(ASE_WERROR "Treat warnings as errors" OFF)
option(ASE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ASE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(ASE_BUILD_BENCH "Build the Google Benchmark harness" ON)
# The Python package (python/, docs/python.md): on by default when Debian's Python 3 headers and
# pybind11 are found. The interpreter is /usr/bin/python3 unless Python_EXECUTABLE is given, never
# the python3 that comes first on PATH (a virtualenv or pyenv shim without NumPy).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Interpreter of the asekit Python package")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
set(_ase_python_default OFF)
if(pybind11_FOUND AND Python_Development.Module_FOUND)
  set(_ase_python_default ON)
endif()
option(ASE_PYTHON "Build the asekit Python package (pybind11)" ${_ase_python_default})
if(ASE_PYTHON AND NOT _ase_python_default)
  message(FATAL_ERROR "ASE_PYTHON=ON needs pybind11 and the Python 3 headers "
                      "(Debian: pybind11-dev python3-dev; scripts/setup.sh installs them)")
endif()
option(ASE_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang only; see tests/fuzz/README.md)" OFF)

add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra>)
# GCC 12 reports false -Wrestrict/-Wstringop-overflow warnings inside libstdc++'s string
# concatenation at -O2 (GCC bug 105329); they would break -Werror builds on Debian 12.
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-restrict> $<$<COMPILE_LANGUAGE:CXX>:-Wno-stringop-overflow>)
if(ASE_WERROR)
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Werror>)
endif()
if(ASE_SANITIZE)
  # Eigen binds a reference to the first coefficient of empty blocks (benign, but UBSan's null
  # check reports it on every empty G or H matrix), so that check is off. Address errors abort;
  # the other checks stay recoverable here and CI makes them fatal at run time
  # (UBSAN_OPTIONS=halt_on_error=1 in .ci/run), so a local run can still list every report.
  # The alignment check is off too: GCC instruments every Eigen load and store with it, which
  # made the sanitizer build about 35 % slower to compile (measured on the Eigen-heavy sources,
  # user time: reduction_error.cpp 18.1 s -> 10.9 s), while Eigen asserts the alignment of its
  # fixed-size vectorizable objects itself and x86-64 tolerates unaligned scalar access; the
  # address, bounds, overflow, shift and vptr checks stay on.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=null,alignment
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=null,alignment)
endif()

if(ASE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ASE_FUZZ needs clang (libFuzzer): configure a separate build folder with "
                        "-DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Every library is instrumented for coverage and checked by ASan and UBSan; UBSan reports abort
  # (-fno-sanitize-recover) so the fuzzer sees them. Eigen's empty-block reference is the known
  # benign null report (see ASE_SANITIZE).
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-fsanitize=fuzzer-no-link,address,undefined>
                      $<$<COMPILE_LANGUAGE:CXX>:-fno-sanitize=null>
                      $<$<COMPILE_LANGUAGE:CXX>:-fno-sanitize-recover=all>
                      $<$<COMPILE_LANGUAGE:CXX>:-fno-omit-frame-pointer> $<$<COMPILE_LANGUAGE:CXX>:-g>)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(AseDependencies)
include(AseHelpers)

add_subdirectory(lib)
add_subdirectory(tools)
if(ASE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ASE_PYTHON)
  add_subdirectory(python)
endif()
if(ASE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(ASE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(AseInstall)
