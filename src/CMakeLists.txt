# One library per subfolder, each linking only the ones below it (src/check_layers.cmake checks the
# includes at every build, so a wrong-way include is a build error):
#   physics (point kernels) <- discretisation (+ linalg, mpi) <- solvers <- march <- flutter <- python
#   physics <- structure <- march
#   linalg <- hopf (the Hopf solver over an abstract problem: no grid) <- flutter
add_library(hopf_linalg INTERFACE)  # block-sparse matrices, BILU(0), Krylov: header-only templates
target_link_libraries(hopf_linalg INTERFACE hopf_mpi)

add_library(hopf_physics physics/flow_params.cpp)  # point kernels (gas, MUSCL, Osher, boundaries): headers
target_link_libraries(hopf_physics PUBLIC hopf_blocks)
# binary128 arithmetic of the extended-precision residual (physics/quad.hpp): GCC's libquadmath on x86-64
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_link_libraries(hopf_physics PUBLIC quadmath)
endif()

# the discretisation over the grid: faces, residual, Jacobians, products, loads, fields over the ranks
add_library(hopf_discretisation discretisation/grid.cpp discretisation/residual.cpp discretisation/jacobians.cpp
            discretisation/loads.cpp discretisation/global_state.cpp)
target_link_libraries(hopf_discretisation PUBLIC hopf_physics hopf_linalg hopf_mpi)

add_library(hopf_structure structure/structure_params.cpp structure/structure_model.cpp structure/grid_motion.cpp)
target_link_libraries(hopf_structure PUBLIC hopf_physics)

add_library(hopf_solvers solvers/steady_params.cpp solvers/steady.cpp solvers/implicit.cpp)
target_link_libraries(hopf_solvers PUBLIC hopf_discretisation)

add_library(hopf_march march/march_params.cpp march/response_fit.cpp march/time_march.cpp)
target_link_libraries(hopf_march PUBLIC hopf_solvers hopf_structure)

add_library(hopf_hopf hopf/hopf_params.cpp hopf/bordered.cpp hopf/hopf_solver.cpp hopf/continuation.cpp)
target_link_libraries(hopf_hopf PUBLIC hopf_linalg)

add_library(hopf_flutter flutter/aeroelastic.cpp flutter/linear_theory.cpp flutter/model.cpp flutter/start.cpp flutter/spectrum.cpp flutter/point.cpp flutter/sweep.cpp flutter/levels.cpp
            flutter/sweep_params.cpp flutter/response.cpp flutter/vg.cpp flutter/arnoldi.cpp
            flutter/lyapunov.cpp flutter/criticality.cpp flutter/statics.cpp flutter/equilibrium.cpp flutter/trace.cpp)
target_link_libraries(hopf_flutter PUBLIC hopf_hopf hopf_march hopf_solvers hopf_structure)

# everything below the command line, for tests and benchmarks
add_library(hopf_core INTERFACE)
target_link_libraries(hopf_core INTERFACE hopf_flutter)

# the include check: fails the build on an include that points up the layers
add_custom_target(hopf_layers ALL
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake
  COMMENT "Checking that includes point down the layers")
