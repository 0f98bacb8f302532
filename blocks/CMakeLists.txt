add_library(hopf_blocks
  airfoil.cpp stretching.cpp block.cpp cmesh.cpp connectivity.cpp partition.cpp layout.cpp prolong.cpp agglomerate.cpp)
target_include_directories(hopf_blocks PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hopf_blocks PUBLIC Eigen3::Eigen PRIVATE metis_dep)
