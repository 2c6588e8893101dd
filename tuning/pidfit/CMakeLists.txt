# The PID gains fitted by Ceres over a seeded ensemble (hydestoc-pidfit).
add_library(hydestoc_pidfit STATIC pid_fit.cpp)
target_link_libraries(hydestoc_pidfit PUBLIC hydestoc_rig Ceres::ceres)
add_executable(hydestoc-pidfit pidfit_main.cpp)
target_link_libraries(hydestoc-pidfit PRIVATE hydestoc_pidfit hydestoc_campaign)
