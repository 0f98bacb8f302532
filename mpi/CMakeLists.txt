add_library(hopf_mpi comm.cpp field.cpp halo.cpp index_halo.cpp)
target_link_libraries(hopf_mpi PUBLIC hopf_blocks MPI::MPI_CXX)
