# rg1_report: the HTML report (html_report.h), with Chart.js compiled in (cmake/chartjs.cmake).
include(${PROJECT_SOURCE_DIR}/cmake/chartjs.cmake)
set(rg1_chartjs_cpp ${CMAKE_CURRENT_BINARY_DIR}/chartjs_embedded.cpp)
add_custom_command(OUTPUT ${rg1_chartjs_cpp}
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.py ${RG1_CHARTJS} ${rg1_chartjs_cpp}
          rg1::report kChartJs ${RG1_CHARTJS_VERSION}
  DEPENDS ${RG1_CHARTJS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.py
  COMMENT "Embedding Chart.js ${RG1_CHARTJS_VERSION} for the HTML report")
add_library(rg1_report STATIC html_report.cpp ${rg1_chartjs_cpp})
target_link_libraries(rg1_report PUBLIC rg1_compare rg1_traces nlohmann_json::nlohmann_json
  PRIVATE rg1_render fmt::fmt rg1_options)
