add_library(hopf_core
  physics/flow_params.cpp physics/euler.cpp structure/structure_params.cpp structure/structure_model.cpp structure/grid_motion.cpp solvers/steady_params.cpp solvers/steady.cpp solvers/implicit.cpp march/march_params.cpp march/response_fit.cpp march/time_march.cpp physics/loads.cpp hopf/sweep_params.cpp hopf/hopf_params.cpp hopf/bordered.cpp hopf/hopf_solver.cpp hopf/aeroelastic.cpp hopf/linear_theory.cpp)
target_link_libraries(hopf_core PUBLIC hopf_blocks hopf_mpi)
