add_library(hopf_core
  physics/flow_params.cpp physics/euler.cpp structure/structure_params.cpp solvers/steady_params.cpp solvers/steady.cpp physics/loads.cpp hopf/sweep_params.cpp)
target_link_libraries(hopf_core PUBLIC hopf_blocks hopf_mpi)
