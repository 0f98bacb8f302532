# Benchmarks: each prints a table and writes bench/results/NAME.json (see README "Benchmarks").
foreach(b bench_halo bench_steady bench_march bench_kernels bench_incidence)
  add_executable(${b} ${b}.cpp)
  target_include_directories(${b} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${b} PRIVATE hopf_io)
  set_target_properties(${b} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endforeach()
