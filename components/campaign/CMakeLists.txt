# Campaigns on the local rig: the campaign's options and record, its result
# files (episodes, summaries, trajectories) and progress, merging and the
# paired comparison; and their tools.
add_library(hydestoc_campaign STATIC
  campaign.cpp
  campaign_merge.cpp
  campaign_record.cpp
  paired_comparison.cpp
  progress.cpp
  results.cpp
  trajectory_csv.cpp)
target_link_libraries(hydestoc_campaign PUBLIC hydestoc_rig hydestoc_source_registry hydestoc_tool
  nlohmann_json::nlohmann_json)

foreach(tool mc sim merge compare)
  add_executable(hydestoc-${tool} ${tool}_main.cpp)
  target_link_libraries(hydestoc-${tool} PRIVATE hydestoc_campaign)
endforeach()
