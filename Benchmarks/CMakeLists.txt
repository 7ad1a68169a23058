# Benchmarks and the demo, not tests (the Makefile runs them: make demo, make
# bench, make bench-quick, make bench-paraview; ctest runs bench.py --quick as
# BenchQuick). The Python ones import ppi_scenes and ppi_check from
# Testing/Python, and bench_paraview.py ppi_paraview from Testing/ParaView.

# build/bin/BenchSort [cells]: times the per-frame visibility sorts
add_executable(BenchSort BenchSort.cxx)
target_link_libraries(BenchSort PRIVATE PPICore)
target_include_directories(BenchSort PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Cxx") # ppiJitteredGrid.h
target_compile_options(BenchSort PRIVATE ${ppi_warnings})
