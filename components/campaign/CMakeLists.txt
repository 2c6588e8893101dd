# Campaigns on the local rig: the campaign's options and record, its result
# files (episodes, summaries, trajectories) and progress, merging and the
# paired comparison; and their tools.
add_library(hydestoc_campaign STATIC
  campaign.cpp
  campaign_options.cpp
  campaign_merge.cpp
  drops_csv.cpp
  execution_account.cpp
  latency_histogram.cpp
  old_spellings.cpp
  campaign_record.cpp
  paired_comparison.cpp
  progress.cpp
  results.cpp
  step_timing.cpp
  trajectory_csv.cpp)
target_link_libraries(hydestoc_campaign PUBLIC hydestoc_rig hydestoc_source_registry hydestoc_tool
  nlohmann_json::nlohmann_json)

foreach(tool mc sim merge compare)
  add_executable(hydestoc-${tool} ${tool}_main.cpp)
  target_link_libraries(hydestoc-${tool} PRIVATE hydestoc_campaign)
endforeach()

# The MPI farm (mpi_farm.h), below every tool that farms work over mpirun;
# only where MPI was found (the top level's HYDESTOC_MPI).
if(HYDESTOC_MPI AND MPI_C_FOUND)
  add_library(hydestoc_mpi_farm STATIC mpi_farm.cpp)
  target_link_libraries(hydestoc_mpi_farm PUBLIC hydestoc_base PRIVATE MPI::MPI_C)
  # Its users build their mpirun code paths; mpi.h, the C API only (it
  # would otherwise pull in the removed C++ bindings).
  target_compile_definitions(hydestoc_mpi_farm PUBLIC HYDESTOC_WITH_MPI
    PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
endif()
