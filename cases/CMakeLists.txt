add_executable(hopf app/main.cpp app/cmd_mesh.cpp app/cmd_steady.cpp app/cmd_point.cpp app/cmd_export.cpp app/cmd_sweep.cpp app/cmd_levels.cpp app/cmd_trace.cpp
               app/cmd_march.cpp app/cmd_check.cpp app/cmd_vg.cpp app/cmd_static.cpp)
target_include_directories(hopf PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(hopf PRIVATE hopf_io)
set_target_properties(hopf PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The library called from C++ without the command line (README "Calling it from C++ and Python").
add_executable(example_point example_point.cpp)
target_link_libraries(example_point PRIVATE hopf_io)
set_target_properties(example_point PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
