# The HTML report in a real browser: rg1 writes each page (Html.Page_*, which run with or without
# a browser), then Html.BrowserCheck loads them all in one headless Chromium
# (tests/html/browser_check.py); any console message, a blank chart or an image that did not
# decode fails it. It is skipped (exit 77) where no Chromium is installed; scripts/setup.sh
# installs Debian's chromium, so CI runs it.
set(RG1_HTML_OUT ${CMAKE_CURRENT_BINARY_DIR})
set(RG1_HTML_ENV SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1)
set(RG1_HTML_PAGES "")

# rg1_html_page(NAME CHARTS IMAGES REGIONS RG1_ARGS...): `rg1 RG1_ARGS... --html NAME.html` makes
# a page with CHARTS charts and IMAGES images, all of which must render, and at least REGIONS
# regions (draws, clears, resolves, swaps) marked on its timeline.
function(rg1_html_page name charts images regions)
  add_test(NAME Html.Page_${name} COMMAND $<TARGET_FILE:rg1> ${ARGN} --html ${RG1_HTML_OUT}/${name}.html)
  set_tests_properties(Html.Page_${name} PROPERTIES FIXTURES_SETUP rg1_html_pages LABELS html ENVIRONMENT ${RG1_HTML_ENV})
  set(RG1_HTML_PAGES ${RG1_HTML_PAGES} ${name}:${charts}:${images}:${regions} PARENT_SCOPE)
endfunction()

# render: the regions' lanes, 6 unit charts, memory busy and bandwidth; chip, golden and the heat
# map; the demo's clear, 3 draws and swap (5 regions).
rg1_html_page(demo 9 3 5 render ${PROJECT_SOURCE_DIR}/scenes/demo.json)
# A scene of 4 frames at its own swap interval, so the vsync waits show.
rg1_html_page(spin 9 3 12 render ${PROJECT_SOURCE_DIR}/scenes/spin.json)
# The functional fidelity has no time: the image alone.
rg1_html_page(functional 0 1 0 render ${PROJECT_SOURCE_DIR}/tests/cli/tiny.json --fidelity functional --no-golden)
# quality: the error-against-frame-time chart of its configurations.
rg1_html_page(quality 1 0 0 quality ${PROJECT_SOURCE_DIR}/tests/cli/tiny.json --samples-per-axis 2)
# sweep-merge: the error-against-frame-time chart of a small sweep made first.
# The sweep starts from an empty folder: a folder left by a build with other tunables would be
# refused as another sweep's (as it should be), which is no reason to fail this test.
add_test(NAME Html.Clean_Sweep COMMAND ${CMAKE_COMMAND} -E rm -rf ${RG1_HTML_OUT}/sweep)
set_tests_properties(Html.Clean_Sweep PROPERTIES FIXTURES_SETUP rg1_html_sweep_clean LABELS html)
add_test(NAME Html.Setup_Sweep
  COMMAND $<TARGET_FILE:rg1> sweep ${PROJECT_SOURCE_DIR}/tests/cli/tiny.json --set pipes=1,2 --set aa=none,quincunx
          --out-dir ${RG1_HTML_OUT}/sweep)
set_tests_properties(Html.Setup_Sweep PROPERTIES FIXTURES_SETUP rg1_html_sweep FIXTURES_REQUIRED rg1_html_sweep_clean LABELS html ENVIRONMENT ${RG1_HTML_ENV})
rg1_html_page(sweep 1 0 0 sweep-merge ${RG1_HTML_OUT}/sweep --csv ${RG1_HTML_OUT}/sweep.csv)
set_tests_properties(Html.Page_sweep PROPERTIES FIXTURES_REQUIRED rg1_html_sweep)

add_test(NAME Html.BrowserCheck
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_check.py ${RG1_HTML_OUT} ${RG1_HTML_PAGES})
set_tests_properties(Html.BrowserCheck PROPERTIES FIXTURES_REQUIRED rg1_html_pages LABELS html SKIP_RETURN_CODE 77)

# A page that cannot be written is an error naming it, after the run, in every subcommand.
set(RG1_HTML_UNWRITABLE ${PROJECT_SOURCE_DIR}/tests/cli/tiny.json/no/such.dir/x.html)
function(rg1_html_unwritable name)
  add_test(NAME Html.Unwritable_${name}
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/cli/expect_exit.py 1 "cannot write the HTML report"
            -- $<TARGET_FILE:rg1> ${ARGN} --html ${RG1_HTML_UNWRITABLE})
  set_tests_properties(Html.Unwritable_${name} PROPERTIES LABELS html ENVIRONMENT ${RG1_HTML_ENV})
endfunction()
rg1_html_unwritable(render render ${PROJECT_SOURCE_DIR}/tests/cli/tiny.json)
rg1_html_unwritable(quality quality ${PROJECT_SOURCE_DIR}/tests/cli/tiny.json --samples-per-axis 2)
rg1_html_unwritable(sweep_merge sweep-merge ${RG1_HTML_OUT}/sweep --csv ${RG1_HTML_OUT}/sweep_unwritable.csv)
set_tests_properties(Html.Unwritable_sweep_merge PROPERTIES FIXTURES_REQUIRED rg1_html_sweep)
