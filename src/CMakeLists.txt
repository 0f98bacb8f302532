add_library(hopf_core
  physics/flow_params.cpp physics/euler.cpp structure/structure_params.cpp structure/structure_model.cpp structure/grid_motion.cpp solvers/steady_params.cpp solvers/steady.cpp solvers/implicit.cpp march/march_params.cpp march/response_fit.cpp march/time_march.cpp physics/loads.cpp hopf/sweep_params.cpp hopf/hopf_params.cpp hopf/bordered.cpp hopf/hopf_solver.cpp hopf/aeroelastic.cpp hopf/linear_theory.cpp)
target_link_libraries(hopf_core PUBLIC hopf_blocks hopf_mpi)
# binary128 arithmetic of the extended-precision residual (physics/quad.hpp): GCC's libquadmath on x86-64
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_link_libraries(hopf_core PUBLIC quadmath)
endif()
