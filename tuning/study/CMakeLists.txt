# The switching-altitude study (hydestoc-hswitch) and its statistical tests.
add_library(hydestoc_study STATIC statistics.cpp switching_study.cpp)
target_link_libraries(hydestoc_study PUBLIC hydestoc_campaign Boost::headers)
add_executable(hydestoc-hswitch hswitch_main.cpp)
target_link_libraries(hydestoc-hswitch PRIVATE hydestoc_study)
