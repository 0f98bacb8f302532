add_executable(bench_halo bench_halo.cpp)
target_include_directories(bench_halo PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_halo PRIVATE hopf_io)
set_target_properties(bench_halo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
