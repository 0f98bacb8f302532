add_executable(hopf app/main.cpp app/cmd_mesh.cpp app/cmd_steady.cpp app/cmd_point.cpp app/cmd_export.cpp app/cmd_sweep.cpp
               app/cmd_march.cpp app/cmd_check.cpp)
target_include_directories(hopf PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(hopf PRIVATE hopf_io)
set_target_properties(hopf PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
