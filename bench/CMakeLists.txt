# Google Benchmark harness (not part of make test). Each bench/<name>_bench.cpp becomes
# build/bin/ase_bench_<name>; side-by-side scripts live beside them (docs/benchmarks.md).
file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(_b IN LISTS _benches)
  get_filename_component(_n ${_b} NAME_WE)
  string(REPLACE "_bench" "" _n ${_n})
  add_executable(ase_bench_${_n} ${_b})
  target_link_libraries(ase_bench_${_n} PRIVATE asekit benchmark::benchmark)
endforeach()
