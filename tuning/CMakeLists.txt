# Offline tools: they link the simulation and the component logic in
# process, never DDS.
add_executable(hydestoc-policy policy_main.cpp)
target_link_libraries(hydestoc-policy PRIVATE hydestoc_ddpg hydestoc_tool)

add_library(hydestoc_training STATIC checkpoint.cpp landing_env.cpp trainer.cpp)
target_link_libraries(hydestoc_training PUBLIC hydestoc_campaign hydestoc_ddpg)
# Recorded in every policy it trains: a policy's bits depend on the build.
target_compile_definitions(hydestoc_training PRIVATE HYDESTOC_BUILD="${HYDESTOC_BUILD_DESCRIPTION}")
# The hyper-parameter flags of every tool that trains.
add_library(hydestoc_trainer_options STATIC trainer_options.cpp)
target_link_libraries(hydestoc_trainer_options PUBLIC hydestoc_training hydestoc_tool)
add_executable(hydestoc-train train_main.cpp)
target_link_libraries(hydestoc-train PRIVATE hydestoc_trainer_options)

add_library(hydestoc_pidfit STATIC pid_fit.cpp)
target_link_libraries(hydestoc_pidfit PUBLIC hydestoc_rig Ceres::ceres)
add_executable(hydestoc-pidfit pidfit_main.cpp)
target_link_libraries(hydestoc-pidfit PRIVATE hydestoc_pidfit hydestoc_campaign)

add_library(hydestoc_study STATIC statistics.cpp switching_study.cpp)
target_link_libraries(hydestoc_study PUBLIC hydestoc_campaign Boost::headers)
add_executable(hydestoc-hswitch hswitch_main.cpp)
target_link_libraries(hydestoc-hswitch PRIVATE hydestoc_study)

add_library(hydestoc_report STATIC report.cpp)
target_link_libraries(hydestoc_report PUBLIC hydestoc_vehicle hydestoc_tool nlohmann_json::nlohmann_json)
add_executable(hydestoc-report report_main.cpp)
target_link_libraries(hydestoc-report PRIVATE hydestoc_report hydestoc_tool)

add_executable(hydestoc-ga ga_main.cpp)
target_sources(hydestoc_training PRIVATE ga.cpp)
target_link_libraries(hydestoc-ga PRIVATE hydestoc_training hydestoc_tool hydestoc_trainer_options)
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
target_sources(hydestoc_training PRIVATE crossval.cpp)
add_executable(hydestoc-crossval crossval_main.cpp)
target_link_libraries(hydestoc-crossval PRIVATE hydestoc_training hydestoc_tool)

# The trainer's pass rate over seeds on the point mass (the learning test's
# measurements).
target_sources(hydestoc_training PRIVATE learning_check.cpp point_mass_env.cpp)
add_executable(hydestoc-learncheck learncheck_main.cpp)
target_link_libraries(hydestoc-learncheck PRIVATE hydestoc_trainer_options)

if(HYDESTOC_BUILD_PYTHON)
  add_subdirectory(python)
endif()
