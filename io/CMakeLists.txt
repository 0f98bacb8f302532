add_library(hopf_io case_file.cpp plot3d.cpp output.cpp grid_setup.cpp)
target_link_libraries(hopf_io PUBLIC hopf_core nlohmann_json::nlohmann_json PRIVATE PkgConfig::TOMLPP
  ${HDF5_C_LIBRARIES})
target_include_directories(hopf_io PRIVATE ${HDF5_C_INCLUDE_DIRS})
