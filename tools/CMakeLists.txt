# One thin main per tool: parse, call the library, write files. Binaries land in build/bin/.
add_library(asekit_toolsupport STATIC support/tool_main.cpp support/tool_output.cpp
            support/operating_overrides.cpp)
target_include_directories(asekit_toolsupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(asekit_toolsupport PUBLIC asekit_io CLI11::CLI11)
configure_file(support/version.hpp.in ${PROJECT_BINARY_DIR}/generated/ase_version.hpp @ONLY)

# Each tool names the domains it calls; add a line here with a new tools/ase-NAME.cpp.
foreach(_tool_line IN ITEMS
    "ase-export|asekit_io"
    "ase-fit|asekit_io;asekit_aero"
    "ase-gust|asekit_io;asekit_analysis;asekit_kinds"
    "ase-study|asekit_io;asekit_analysis;asekit_study"
    "ase-tune|asekit_io;asekit_control;asekit_kinds"
    "ase-beam|asekit_io;asekit_structure"
    "ase-modes|asekit_io;asekit_analysis;asekit_structure"
    "ase-periodic|asekit_io;asekit_periodic"
    "ase-rlocus|asekit_io;asekit_analysis;asekit_kinds"
    "ase-response|asekit_io;asekit_analysis"
    "ase-reduce|asekit_io;asekit_reduce"
    "ase-trim|asekit_io;asekit_rotor;asekit_flight"
    "ase-simulate|asekit_io;asekit_rotor"
    "ase-linearize|asekit_io;asekit_kinds"
    "ase-flutter|asekit_io;asekit_aeroelastic"
    "ase-dlm|asekit_io;asekit_aero;asekit_panel")
  string(REPLACE "|" ";" _parts "${_tool_line}")
  list(POP_FRONT _parts _name)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_name}.cpp)
    ase_tool(${_name} DEPS ${_parts})
  endif()
endforeach()
