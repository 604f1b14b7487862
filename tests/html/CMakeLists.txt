# The HTML report in a real browser (tests/html/browser_check.py): headless Chromium loads each
# page; any console message, a blank chart or an image that did not decode fails the test. It is
# skipped (exit 77) where no Chromium is installed; scripts/setup.sh installs Debian's chromium.
set(RG1_HTML_OUT ${CMAKE_CURRENT_BINARY_DIR})
set(RG1_HTML_ENV SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)

# rg1_html_test(NAME CHARTS IMAGES RG1_ARGS...): `rg1 RG1_ARGS... --html` makes a page with
# CHARTS charts and IMAGES images, all of which render.
function(rg1_html_test name charts images)
  add_test(NAME Html.${name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_check.py $<TARGET_FILE:rg1> ${RG1_HTML_OUT}
            ${name} ${charts} ${images} -- ${ARGN})
  set_tests_properties(Html.${name} PROPERTIES LABELS html SKIP_RETURN_CODE 77 ENVIRONMENT ${RG1_HTML_ENV})
endfunction()

# render: 6 unit charts, memory busy and bandwidth; chip, golden and the heat map.
rg1_html_test(RenderDemo 8 3 render ${PROJECT_SOURCE_DIR}/scenes/demo.json)
# A scene of 4 frames at its own swap interval, so the vsync waits show.
rg1_html_test(RenderMultiFrame 8 3 render ${PROJECT_SOURCE_DIR}/scenes/spin.json)
# The functional fidelity has no time: images only.
rg1_html_test(RenderFunctional 0 1 render ${PROJECT_SOURCE_DIR}/tests/cli/tiny.json --fidelity functional --no-golden)

# sweep-merge: the error-against-frame-time chart of a small sweep made first.
add_test(NAME Html.Setup_Sweep
  COMMAND $<TARGET_FILE:rg1> sweep ${PROJECT_SOURCE_DIR}/tests/cli/tiny.json --set pipes=1,2 --set aa=none,quincunx
          --out-dir ${RG1_HTML_OUT}/sweep)
set_tests_properties(Html.Setup_Sweep PROPERTIES FIXTURES_SETUP rg1_html_sweep LABELS html ENVIRONMENT ${RG1_HTML_ENV})
rg1_html_test(SweepMerge 1 0 sweep-merge ${RG1_HTML_OUT}/sweep --csv ${RG1_HTML_OUT}/sweep.csv)
set_tests_properties(Html.SweepMerge PROPERTIES FIXTURES_REQUIRED rg1_html_sweep)

# quality: the error-against-frame-time chart of its configurations.
rg1_html_test(Quality 1 0 quality ${PROJECT_SOURCE_DIR}/tests/cli/tiny.json --samples-per-axis 2)
