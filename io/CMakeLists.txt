add_library(hopf_io case_file.cpp plot3d.cpp output.cpp grid_setup.cpp h5.cpp solution.cpp checkpoint.cpp results.cpp convergence.cpp run_guard.cpp)
target_link_libraries(hopf_io PUBLIC hopf_core nlohmann_json::nlohmann_json ${HDF5_C_LIBRARIES}
  PRIVATE PkgConfig::TOMLPP)
target_include_directories(hopf_io PUBLIC ${HDF5_C_INCLUDE_DIRS})
