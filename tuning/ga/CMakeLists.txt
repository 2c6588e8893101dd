# The reward-shaping study: the PbGA search (hydestoc-ga) and the
# cross-validation of agents against RSFs (hydestoc-crossval).
add_library(hydestoc_ga STATIC
  crossval.cpp
  ga.cpp)
target_link_libraries(hydestoc_ga PUBLIC hydestoc_training)

add_executable(hydestoc-ga ga_main.cpp)
target_link_libraries(hydestoc-ga PRIVATE hydestoc_ga hydestoc_tool hydestoc_trainer_options)
# mpirun -np N hydestoc-ga: with Open MPI (Debian's libopenmpi-dev) when it
# is there (HYDESTOC_MPI=OFF builds without it).
option(HYDESTOC_MPI "Build hydestoc-ga with MPI when MPI is found" ON)
if(HYDESTOC_MPI)
  find_package(MPI COMPONENTS C QUIET)
  if(MPI_C_FOUND)
    target_sources(hydestoc-ga PRIVATE mpi_farm.cpp)
    target_link_libraries(hydestoc-ga PRIVATE MPI::MPI_C)
    # The C API only: mpi.h would otherwise pull in the removed C++ bindings.
    target_compile_definitions(hydestoc-ga PRIVATE HYDESTOC_WITH_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  else()
    message(STATUS "MPI not found: hydestoc-ga without mpirun support")
  endif()
endif()

add_executable(hydestoc-crossval crossval_main.cpp)
target_link_libraries(hydestoc-crossval PRIVATE hydestoc_ga hydestoc_tool)
