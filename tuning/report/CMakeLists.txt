# Campaign reports: one HTML page over campaign folders (hydestoc-report).
add_library(hydestoc_report STATIC report.cpp)
target_link_libraries(hydestoc_report PUBLIC hydestoc_vehicle hydestoc_tool nlohmann_json::nlohmann_json)
add_executable(hydestoc-report report_main.cpp)
target_link_libraries(hydestoc-report PRIVATE hydestoc_report hydestoc_tool)
