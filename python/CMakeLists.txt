# The Python package `asekit` (docs/python.md): a thin pybind11 layer over the library.
# Build tree: build/python/asekit/ holds the extension and the pure-Python files, so
# PYTHONPATH=build/python imports it; cmake --install copies the package to site-packages.
# NO_EXTRAS: no link-time optimization (it doubled the link time on the 2-core CI machine).
pybind11_add_module(asekit_python MODULE NO_EXTRAS src/module.cpp src/models.cpp src/analysis.cpp
                    src/studies.cpp src/aero.cpp src/rotor.cpp)
set_target_properties(asekit_python PROPERTIES
  OUTPUT_NAME _asekit
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/asekit
  CXX_VISIBILITY_PRESET hidden)
target_link_libraries(asekit_python PRIVATE asekit_io asekit_analysis asekit_reduce asekit_kinds
                      asekit_control asekit_aero asekit_panel asekit_aeroelastic asekit_periodic
                      asekit_rotor asekit_structure)

# Pure-Python files beside the extension (copied again when they change).
foreach(_f asekit/__init__.py asekit/__init__.pyi asekit/py.typed)
  configure_file(${_f} ${CMAKE_BINARY_DIR}/python/${_f} COPYONLY)
endforeach()

# Install directory: the interpreter's platlib, relative to the install prefix when it lies
# under it (so `cmake --install build --prefix DIR` relocates it); -DASE_PYTHON_INSTALL_DIR=...
# overrides.
execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE _ase_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
cmake_path(IS_PREFIX CMAKE_INSTALL_PREFIX "${_ase_platlib}" NORMALIZE _ase_under_prefix)
if(_ase_under_prefix)
  cmake_path(RELATIVE_PATH _ase_platlib BASE_DIRECTORY ${CMAKE_INSTALL_PREFIX})
endif()
set(ASE_PYTHON_INSTALL_DIR "${_ase_platlib}" CACHE PATH "Where cmake --install puts the asekit package")
install(TARGETS asekit_python LIBRARY DESTINATION ${ASE_PYTHON_INSTALL_DIR}/asekit)
install(FILES asekit/__init__.py asekit/__init__.pyi asekit/py.typed
        DESTINATION ${ASE_PYTHON_INSTALL_DIR}/asekit)

if(ASE_BUILD_TESTS)
  # pytest with the interpreter the module was built for (never the python3 first on PATH).
  add_test(NAME python_pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(python_pytest PROPERTIES LABELS python ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;ASE_SOURCE_DIR=${PROJECT_SOURCE_DIR};ASE_BIN_DIR=${CMAKE_BINARY_DIR}/bin;ASE_PYTHON_OUT=${CMAKE_BINARY_DIR}/python-out")
endif()
