# The reward-shaping study: the PbGA search (hydestoc-ga) and the
# cross-validation of agents against RSFs (hydestoc-crossval).
add_library(hydestoc_ga STATIC
  crossval.cpp
  ga.cpp
  ga_checkpoint.cpp
  ga_outputs.cpp)
target_link_libraries(hydestoc_ga PUBLIC hydestoc_training)

add_executable(hydestoc-ga ga_main.cpp)
target_link_libraries(hydestoc-ga PRIVATE hydestoc_ga hydestoc_tool hydestoc_trainer_options)
# mpirun -np N hydestoc-ga: its evaluations over the MPI farm, where there
# is one (the top level's HYDESTOC_MPI).
if(TARGET hydestoc_mpi_farm)
  target_sources(hydestoc-ga PRIVATE ga_farm.cpp)
  target_link_libraries(hydestoc-ga PRIVATE hydestoc_mpi_farm)
endif()

add_executable(hydestoc-crossval crossval_main.cpp)
target_link_libraries(hydestoc-crossval PRIVATE hydestoc_ga hydestoc_tool)
