# Chart.js, the charting library of the HTML report (sim/report/), pinned by version and checksum.
# It comes from Debian 12's libjs-chart.js (scripts/setup.sh installs it) and is compiled into the
# tool, so an installed rg1 writes self-contained pages without the file at run time. Another copy
# of the same release works too: -DRG1_CHARTJS=/path/to/chart.min.js (the checksum must match).
set(RG1_CHARTJS_VERSION 3.9.1)
set(RG1_CHARTJS_SHA256 fbc45926e6b46845a0f905552a0e0b1331049bff1115ecf94dbe0904d895e710)
find_file(RG1_CHARTJS chart.min.js PATHS /usr/share/javascript/chart.js NO_DEFAULT_PATH
  DOC "Chart.js ${RG1_CHARTJS_VERSION}, minified UMD build (Debian: libjs-chart.js)")
if(NOT RG1_CHARTJS)
  message(FATAL_ERROR "Chart.js ${RG1_CHARTJS_VERSION} not found (/usr/share/javascript/chart.js/chart.min.js): "
    "the HTML report embeds it. Run scripts/setup.sh (or apt-get install libjs-chart.js), or pass "
    "-DRG1_CHARTJS=/path/to/chart.min.js")
endif()
file(SHA256 "${RG1_CHARTJS}" rg1_chartjs_sha)
if(NOT rg1_chartjs_sha STREQUAL RG1_CHARTJS_SHA256)
  file(STRINGS "${RG1_CHARTJS}" rg1_chartjs_banner LIMIT_COUNT 1 REGEX "Chart.js v")
  message(FATAL_ERROR "${RG1_CHARTJS} (${rg1_chartjs_banner}) is not the pinned Chart.js ${RG1_CHARTJS_VERSION}: "
    "SHA-256 ${rg1_chartjs_sha}, expected ${RG1_CHARTJS_SHA256}. Install Debian 12's libjs-chart.js, or update "
    "RG1_CHARTJS_VERSION and RG1_CHARTJS_SHA256 in cmake/chartjs.cmake after checking the new release")
endif()
