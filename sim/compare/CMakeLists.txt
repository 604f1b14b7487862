# rg1_compare: PNG I/O, image metrics (PSNR, SSIM, edge/interior split), diff heat maps, and
# the body of the `rg1 compare` subcommand.
add_library(rg1_compare STATIC
  png_io.cpp
  metrics.cpp
  report_json.cpp
  compare_cli.cpp)
target_include_directories(rg1_compare PUBLIC ${PROJECT_SOURCE_DIR})
# report_json.h exposes nlohmann::json, so its users need the headers too; png.h stays private.
find_package(Threads REQUIRED)  # metrics run in bands of rows (parallel.h)
target_link_libraries(rg1_compare
  PUBLIC nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE rg1_options PNG::PNG)
