add_subdirectory(input)    # rg1_input: input limits, the bounded file reader
add_subdirectory(scene)    # rg1_scene: scene file loader, meshes, scene matrices
add_subdirectory(compare)  # rg1_compare: PNG I/O, image metrics, diff maps
add_subdirectory(golden)   # rg1_golden: independent double-precision reference renderer
add_subdirectory(capture)  # rg1_capture: register-stream capture, replay, dump
add_subdirectory(render)   # rg1_render: scene -> driver -> chip, reports
add_subdirectory(report)   # rg1_report: the HTML report, Chart.js inlined
add_subdirectory(calibrate)  # rg1_calibrate: cost tables fitted to the RTL
add_subdirectory(cli)      # rg1: the command-line tool
if(RG1_BENCH)
  add_subdirectory(bench)  # rg1_bench: Google Benchmark, against Mesa llvmpipe
endif()
