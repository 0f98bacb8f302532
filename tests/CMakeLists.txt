find_package(GTest REQUIRED)
find_program(MPIEXEC_EXE NAMES mpiexec mpirun REQUIRED)

# One test executable per layer; MPI tests run under mpiexec with a given rank count.
# Root and oversubscription are allowed through the environment, so ctest works as root on 2 cores.
set(HOPF_MPI_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")

add_library(hopf_gtest_mpi_main STATIC gtest_mpi_main.cpp)
target_link_libraries(hopf_gtest_mpi_main PUBLIC GTest::gtest MPI::MPI_CXX)

function(hopf_test name)
  cmake_parse_arguments(T "" "" "SOURCES;RANKS;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${T_LIBS} hopf_gtest_mpi_main)
  foreach(np ${T_RANKS})
    add_test(NAME ${name}_np${np}
             COMMAND ${MPIEXEC_EXE} -n ${np} $<TARGET_FILE:${name}>
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(${name}_np${np} PROPERTIES ENVIRONMENT "${HOPF_MPI_ENV}" PROCESSORS ${np} TIMEOUT 600)
  endforeach()
endfunction()

hopf_test(test_blocks SOURCES test_airfoil.cpp test_cmesh.cpp test_connectivity.cpp test_partition.cpp
          RANKS 1 LIBS hopf_blocks)
hopf_test(test_halo SOURCES test_halo.cpp RANKS 1 2 3 LIBS hopf_mpi hopf_io)
hopf_test(test_euler SOURCES test_euler.cpp RANKS 1 2 3 LIBS hopf_core)
hopf_test(test_linalg SOURCES test_linalg.cpp RANKS 1 LIBS hopf_core)
hopf_test(test_multilevel SOURCES test_multilevel.cpp RANKS 1 2 3 LIBS hopf_core)
hopf_test(test_steady SOURCES test_steady.cpp RANKS 1 2 3 LIBS hopf_core)
hopf_test(test_hopf_toy SOURCES test_hopf_toy.cpp test_trace_toy.cpp RANKS 1 2 3 LIBS hopf_core)
hopf_test(test_structure SOURCES test_structure.cpp RANKS 1 LIBS hopf_core)
hopf_test(test_vg SOURCES test_vg.cpp test_lyapunov.cpp test_levels.cpp RANKS 1 LIBS hopf_core)
hopf_test(test_aeroelastic SOURCES test_aeroelastic.cpp RANKS 1 2 LIBS hopf_core)
hopf_test(test_general_hopf SOURCES test_general_hopf.cpp RANKS 1 2 LIBS hopf_core)
hopf_test(test_march SOURCES test_march.cpp RANKS 2 LIBS hopf_core)
hopf_test(test_io SOURCES test_case_file.cpp test_plot3d.cpp test_checkpoint.cpp RANKS 1 LIBS hopf_io)

# The command line: bad input gives one clear line and a non-zero exit; good input writes results.
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh $<TARGET_FILE:hopf> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli PROPERTIES ENVIRONMENT "${HOPF_MPI_ENV};MPIEXEC=${MPIEXEC_EXE}" TIMEOUT 1200)
add_test(NAME sweep_restart COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_restart.sh $<TARGET_FILE:hopf> ${PROJECT_SOURCE_DIR})
set_tests_properties(sweep_restart PROPERTIES ENVIRONMENT "${HOPF_MPI_ENV};MPIEXEC=${MPIEXEC_EXE}" TIMEOUT 900)
add_test(NAME levels COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_levels.sh $<TARGET_FILE:hopf> ${PROJECT_SOURCE_DIR})
add_test(NAME bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_bad_input.sh $<TARGET_FILE:hopf> ${PROJECT_SOURCE_DIR})
set_tests_properties(bad_input PROPERTIES ENVIRONMENT "${HOPF_MPI_ENV};MPIEXEC=${MPIEXEC_EXE}" TIMEOUT 1200)
# hopf trace: the continuation in (Mach, Ubar) against the sweep, restart, ranks, bad input.
add_test(NAME trace COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_trace.sh $<TARGET_FILE:hopf> ${PROJECT_SOURCE_DIR})
set_tests_properties(trace PROPERTIES ENVIRONMENT "${HOPF_MPI_ENV};MPIEXEC=${MPIEXEC_EXE}" TIMEOUT 600)
# hopf trace through a change of the flutter mode (coarse heavy, M 0.825-0.83): continuous, against hopf point.
add_test(NAME trace_modes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_trace_modes.sh $<TARGET_FILE:hopf> ${PROJECT_SOURCE_DIR})
set_tests_properties(trace_modes PROPERTIES ENVIRONMENT "${HOPF_MPI_ENV};MPIEXEC=${MPIEXEC_EXE}" TIMEOUT 600)
# Damping diagrams (hopf vg): the crossing at the Hopf point, damping and frequency against time marching.
add_test(NAME vg COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_vg.sh $<TARGET_FILE:hopf> ${PROJECT_SOURCE_DIR})
set_tests_properties(vg PROPERTIES ENVIRONMENT "${HOPF_MPI_ENV};MPIEXEC=${MPIEXEC_EXE}" TIMEOUT 900)
if(TARGET hopf_python)
  add_test(NAME python COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_python.sh $<TARGET_FILE:hopf> ${PROJECT_SOURCE_DIR}
                                    ${Python_EXECUTABLE} ${PROJECT_BINARY_DIR}/python)
  set_tests_properties(python PROPERTIES ENVIRONMENT "${HOPF_MPI_ENV};MPIEXEC=${MPIEXEC_EXE}" TIMEOUT 600)
endif()
add_test(NAME errors COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_errors.sh $<TARGET_FILE:hopf> ${PROJECT_SOURCE_DIR}
                                  $<$<TARGET_EXISTS:hopf_python>:${Python_EXECUTABLE}> $<$<TARGET_EXISTS:hopf_python>:${PROJECT_BINARY_DIR}/python>)
set_tests_properties(errors PROPERTIES ENVIRONMENT "${HOPF_MPI_ENV};MPIEXEC=${MPIEXEC_EXE}" TIMEOUT 900)
# A wrong-way include fails the build: the include check on a planted one.
add_test(NAME layers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_layers.sh ${CMAKE_COMMAND} ${PROJECT_SOURCE_DIR})
# The C++ example (cases/example_point.cpp): the Hopf point, and its eigenvalue decaying below, growing above.
add_test(NAME example_point COMMAND ${MPIEXEC_EXE} -n 2 $<TARGET_FILE:example_point> ${PROJECT_SOURCE_DIR}/cases/naca0012_light.toml)
set_tests_properties(example_point PROPERTIES ENVIRONMENT "${HOPF_MPI_ENV}" PROCESSORS 2 TIMEOUT 300
  PASS_REGULAR_EXPRESSION "Hopf point: converged[^\n]*\n  at 0.98 Ubar[*]: eigenvalue -[^\n]*\n  at 1.02 Ubar[*]: eigenvalue [+]")
