// The HTML report: one self-contained page a person opens offline (rg1 render / quality /
// sweep-merge --html). It is fed by the same data as the JSON report: the report object itself
// (its per_frame and per_region tables as traces/region_tables.h writes them, read back through
// traces::summarize), the images, and the counter timeline (traces/timeline.h). The page inlines
// its images as data: PNG URIs and Chart.js (cmake/chartjs.cmake, compiled into the tool), so it
// needs no network and no file beside it. A small script in the page checks, once loaded, that
// every chart drew and every image decoded, and writes the verdict into the element
// #rg1-check (data-status "ok" or "fail"): what the browser test reads (tests/html/).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/compare/image.h"
#include "traces/timeline.h"

namespace rg1::report {

struct PageImage {
  std::string caption;  // "chip", "golden (spec mode)", "difference"
  Image image;
};

// rg1 render: `report` is the object --report writes (with add_timing_json's fields for a timed
// run); the images are shown side by side; the timeline's tracks are charted (`max_intervals`:
// the thinning limit it was kept with, for the page's note).
std::string render_page(const nlohmann::json& report, const std::vector<PageImage>& images, const traces::Timeline& timeline,
                        size_t max_intervals);

// rg1 quality: the object its --report writes (rows of configurations with error and cycles).
std::string quality_page(const nlohmann::json& report);

// rg1 sweep-merge: the point results (point_<i>.json) of a sweep, in index order.
std::string sweep_page(const std::vector<nlohmann::json>& points);

// Writes a page; throws std::runtime_error naming the path when it cannot.
void write_page(const std::string& path, const std::string& html);

// The charting library the pages inline: its release, and its size in bytes.
const char* chartjs_version();
size_t chartjs_bytes();

}  // namespace rg1::report
