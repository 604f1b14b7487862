# Trace writers: observers of the timing model that turn its counters into files users open in
# the tools they have (Perfetto / chrome://tracing, pandas or a spreadsheet).
add_library(rg1_traces STATIC chrome_trace.cpp csv_trace.cpp region_tables.cpp trace_summary.cpp trace_files.cpp
  timeline.cpp)
target_link_libraries(rg1_traces PUBLIC rg1_sc nlohmann_json::nlohmann_json PRIVATE rg1_options ZLIB::ZLIB)
target_include_directories(rg1_traces PUBLIC ${PROJECT_SOURCE_DIR})
