#include "sim/report/html_report.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "rtl_model/sc/work_batch.h"
#include "sim/compare/png_io.h"
#include "sim/render/pareto.h"
#include "traces/region_tables.h"
#include "traces/trace_summary.h"

namespace rg1::report {

// Chart.js, compiled in by sim/report/embed_text.py (cmake/chartjs.cmake pins the release).
extern const unsigned char kChartJs[];
extern const size_t kChartJs_size;
extern const char kChartJs_version[];

const char* chartjs_version() { return kChartJs_version; }
size_t chartjs_bytes() { return kChartJs_size; }

namespace {

std::string escape(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string base64(const std::vector<uint8_t>& in) {
  static const char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string o;
  o.reserve((in.size() + 2) / 3 * 4);
  for (size_t i = 0; i < in.size(); i += 3) {
    const uint32_t n = uint32_t{in[i]} << 16 | (i + 1 < in.size() ? uint32_t{in[i + 1]} << 8 : 0u) |
                       (i + 2 < in.size() ? uint32_t{in[i + 2]} : 0u);
    o += kDigits[n >> 18 & 63];
    o += kDigits[n >> 12 & 63];
    o += i + 1 < in.size() ? kDigits[n >> 6 & 63] : '=';
    o += i + 2 < in.size() ? kDigits[n & 63] : '=';
  }
  return o;
}

// JSON inside a <script> element: "</script" would end the element early and "<!--" changes how
// the browser scans it. '<' only occurs inside JSON strings, where \u003c is the same character.
std::string script_json(const nlohmann::json& j) {
  const std::string s = j.dump();
  std::string o;
  o.reserve(s.size());
  for (const char c : s) {
    if (c == '<')
      o += "\\u003c";
    else
      o += c;
  }
  return o;
}

double num(const nlohmann::json& j, const char* key, double fallback = 0.0) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : fallback;
}

std::string fixed(double v, int digits) { return fmt::format("{:.{}f}", v, digits); }
std::string pct(double part, double whole) { return whole > 0 ? fixed(100.0 * part / whole, 1) : "0.0"; }

// Colours: one per unit state (busy, starved, blocked, memory wait) and a categorical palette.
const char* state_color(const std::string& key) {
  if (key == "busy") return "#2ca02c";
  if (key == "starved") return "#c7c7c7";
  if (key == "blocked") return "#ff7f0e";
  if (key == "mem_wait") return "#9467bd";
  return "#1f77b4";
}
const char* palette(size_t i) {
  static const char* const p[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};
  return p[i % (sizeof p / sizeof p[0])];
}

// A page being put together: sections of HTML, chart specifications for the script, images.
class Page {
 public:
  explicit Page(std::string title) : title_(std::move(title)) {}

  void html(const std::string& h) { body_ += h; }
  void heading(const std::string& text) { body_ += "<h2>" + escape(text) + "</h2>\n"; }
  void note(const std::string& text) { body_ += "<p class=\"note\">" + escape(text) + "</p>\n"; }

  // A chart drawn by the page's script from `spec` (see kScript for its fields).
  void chart(nlohmann::json spec, bool wide = false, const std::string& css_class = "") {
    spec["id"] = "chart-" + std::to_string(charts_.size());
    body_ += fmt::format("<div class=\"chart{}{}\"><canvas id=\"{}\"></canvas></div>\n", wide ? " wide" : "",
                         css_class.empty() ? "" : " " + css_class, spec["id"].get<std::string>());
    charts_.push_back(std::move(spec));
  }
  void begin_grid() { body_ += "<div class=\"grid\">\n"; }
  void end_grid() { body_ += "</div>\n"; }

  void images(const std::vector<PageImage>& images) {
    body_ += "<div class=\"images\">\n";
    for (const PageImage& im : images)
      body_ += fmt::format(
          "<figure><img alt=\"{0}\" width=\"{1}\" height=\"{2}\" src=\"data:image/png;base64,{3}\">"
          "<figcaption>{0} ({1}x{2})</figcaption></figure>\n",
          escape(im.caption), im.image.width, im.image.height, base64(encode_png(im.image)));
    body_ += "</div>\n";
  }

  // The run's regions, for the "regions" chart and the strips of charts with markers.
  void regions(nlohmann::json r) { regions_ = std::move(r); }

  std::string finish() const;

 private:
  std::string title_, body_;
  nlohmann::json charts_ = nlohmann::json::array();
  nlohmann::json regions_ = nlohmann::json::array();
};

const char* const kStyle = R"(
body { font: 14px/1.4 sans-serif; margin: 1.5em auto; max-width: 1400px; padding: 0 1em; color: #222; }
h1 { font-size: 1.5em; margin-bottom: 0.2em; } h2 { font-size: 1.2em; margin-top: 1.6em; border-bottom: 1px solid #ccc; }
.note { color: #555; margin: 0.3em 0; }
dl.facts { display: grid; grid-template-columns: max-content auto; gap: 0.1em 1em; margin: 0.5em 0; }
dl.facts dt { color: #555; } dl.facts dd { margin: 0; }
.images { display: flex; flex-wrap: wrap; gap: 1em; }
figure { margin: 0; flex: 1 1 0; min-width: 240px; }
figure img { width: 100%; height: auto; image-rendering: pixelated; border: 1px solid #ccc; display: block; }
figcaption { color: #555; font-size: 0.9em; }
.grid { display: grid; grid-template-columns: repeat(auto-fill, minmax(420px, 1fr)); gap: 0.5em 1.5em; }
.chart { position: relative; height: 210px; } .chart.wide { height: 380px; grid-column: 1 / -1; }
.chart.wide.lanes { height: 170px; }
table { border-collapse: collapse; margin: 0.5em 0; font-size: 13px; }
th, td { padding: 2px 7px; border-bottom: 1px solid #e4e4e4; text-align: right; white-space: nowrap; }
th { background: #f2f2f2; position: sticky; top: 0; } td.l, th.l { text-align: left; }
td.lim { background: #ffd36b; font-weight: bold; } td.bad { background: #f8b4b4; } td.front { color: #1f5fbf; font-weight: bold; }
tr.frame td { background: #eef4fb; }
#rg1-check { color: #777; font-size: 0.85em; margin-top: 2em; }
)";

// Draws every chart of the page from its specification, then checks what rendered.
//   spec: {id, title, kind: "area" (stacked steps) | "line" (steps) | "scatter" | "regions"
//   (one lane of floating bars per region kind), x, y (axis titles), ymax (optional), xs
//   (shared x values of the steps: n + 1 interval bounds), markers (draw the regions' strip),
//   series: [{label, color, y: [n values]} | {label, color, line, points: [{x, y, label}]}]}
//   The regions (#rg1-regions: [{kind, lane, label, b, e, color}], ms) are drawn as the
//   "regions" chart's bars and, on every chart with `markers`, as a strip along the top of its
//   plot area, one row per lane (a kind, or one of its rows where its regions overlap), so
//   each busy/starved pattern lines up with the draw or clear causing it.
// The check: every series of every chart drew points at finite positions, each canvas holds
// ink, every region drew its bar (one pixel wide at least) and its strip mark on each chart
// with markers (the pixel in the middle of each mark wider than 3 px has the region's colour),
// each image decoded (naturalWidth), and nothing reached window.onerror or console.error; the
// verdict goes into #rg1-check (and to the embedding page, if any, as a message).
const char* const kScript = R"(
(function () {
  'use strict';
  var charts = [];
  var regions = JSON.parse(document.getElementById('rg1-regions').textContent);
  // One lane per kind and overlap (the page's writer assigned them), in order of appearance.
  var lanes = [];
  regions.forEach(function (r) { if (lanes.indexOf(r.lane) < 0) lanes.push(r.lane); });
  lanes.sort(function (a, b) {
    var ka = regions.find(function (r) { return r.lane === a; }).kind, kb = regions.find(function (r) { return r.lane === b; }).kind;
    var oa = regions.findIndex(function (r) { return r.kind === ka; }), ob = regions.findIndex(function (r) { return r.kind === kb; });
    return oa !== ob ? oa - ob : (a < b ? -1 : 1);
  });
  var kStripRow = 3;  // px per lane in the strip
  // Where a region's strip mark goes on chart c: null when it lies outside the x range.
  function stripRect(c, r) {
    var a = c.chartArea, x = c.scales.x;
    var x0 = Math.max(a.left, x.getPixelForValue(r.b)), x1 = Math.min(a.right, x.getPixelForValue(r.e));
    if (!(x1 >= x0)) return null;
    return {x: x0, y: a.top + kStripRow * lanes.indexOf(r.lane), w: Math.max(1, x1 - x0), h: kStripRow};
  }
  var strip = {
    id: 'rg1RegionStrip',
    afterDatasetsDraw: function (c) {
      var g = c.ctx, n = 0;
      g.save();
      regions.forEach(function (r) {
        var q = stripRect(c, r);
        if (!q) return;
        g.fillStyle = r.color;
        g.fillRect(q.x, q.y, q.w, q.h);
        n++;
      });
      g.restore();
      c.$rg1Marks = n;
    }
  };
  function laneChart(s) {
    var ds = lanes.map(function (k) {
      var mine = regions.filter(function (r) { return r.lane === k; });
      return {label: k, backgroundColor: mine.map(function (r) { return r.color; }), borderWidth: 0, minBarLength: 1, grouped: false,
              barPercentage: 0.9, categoryPercentage: 1,
              data: mine.map(function (r) { return {x: [r.b, r.e], y: k, label: r.label}; })};
    });
    charts.push(new Chart(document.getElementById(s.id), {
      type: 'bar',
      data: {labels: lanes, datasets: ds},
      options: {
        animation: false, responsive: true, maintainAspectRatio: false, indexAxis: 'y',
        plugins: {title: {display: true, text: s.title}, legend: {display: false},
                  tooltip: {callbacks: {label: function (c) {
                    return c.raw.label + ': ' + c.raw.x[0].toFixed(3) + ' to ' + c.raw.x[1].toFixed(3) + ' ms';
                  }}}},
        scales: {x: {type: 'linear', min: s.xs[0], max: s.xs[s.xs.length - 1], title: {display: true, text: s.x}},
                 y: {type: 'category', labels: lanes}}
      }
    }));
  }
  function steps(xs, ys) {
    var pts = [];
    if (!ys.length) return pts;
    for (var k = 0; k < xs.length; k++) pts.push({x: xs[k], y: ys[Math.min(k, ys.length - 1)]});
    return pts;
  }
  function draw(s) {
    if (s.kind === 'regions') return laneChart(s);
    var stacked = s.kind === 'area', scatter = s.kind === 'scatter';
    var datasets = s.series.map(function (d, i) {
      return {
        label: d.label, data: d.points || steps(s.xs, d.y), borderColor: d.color,
        backgroundColor: stacked ? d.color + 'b0' : d.color, borderWidth: scatter ? 1.5 : 1,
        fill: stacked ? (i === 0 ? 'origin' : '-1') : false, stepped: scatter ? false : 'after',
        pointRadius: scatter ? 4 : 0, showLine: scatter ? !!d.line : true
      };
    });
    var tooltip = scatter ? {callbacks: {label: function (c) {
      return (c.raw.label ? c.raw.label + ': ' : '') + c.parsed.x.toPrecision(4) + ', ' + c.parsed.y.toPrecision(4);
    }}} : {};
    charts.push(new Chart(document.getElementById(s.id), {
      type: scatter ? 'scatter' : 'line',
      data: {datasets: datasets},
      plugins: s.markers ? [strip] : [],
      options: {
        animation: false, responsive: true, maintainAspectRatio: false,
        interaction: scatter ? {mode: 'nearest', intersect: true} : {mode: 'index', intersect: false},
        plugins: {title: {display: true, text: s.title}, legend: {position: 'right', labels: {boxWidth: 12}}, tooltip: tooltip},
        scales: {
          x: {type: 'linear', min: s.xs ? s.xs[0] : undefined, max: s.xs ? s.xs[s.xs.length - 1] : undefined,
              title: {display: true, text: s.x}},
          y: {stacked: stacked, beginAtZero: true, max: s.ymax, title: {display: true, text: s.y}}
        }
      }
    }));
  }
  function check() {
    var problems = window.rg1Errors.slice();
    charts.forEach(function (c) {
      // Every series drew, and with numbers: a series of missing values draws only axes.
      c.data.datasets.forEach(function (d, i) {
        var drawn = c.getDatasetMeta(i).data.filter(function (e) { return isFinite(e.x) && isFinite(e.y); });
        if (!drawn.length) problems.push(c.canvas.id + ' "' + d.label + '": no points drawn');
      });
    });
    // Each canvas read back once (a second readback makes Chromium log a console warning).
    var readback = {};
    function pixels(cv) {
      if (!readback[cv.id]) readback[cv.id] = cv.getContext('2d').getImageData(0, 0, cv.width, cv.height);
      return readback[cv.id];
    }
    // Every region drew: its bar in the lanes, its mark in the strip of each chart with markers.
    var marks = 0;
    charts.forEach(function (c) {
      var id = c.canvas.id;
      if (c.config.type === 'bar') {
        c.data.datasets.forEach(function (d, i) {
          var bars = c.getDatasetMeta(i).data;
          if (bars.length !== d.data.length) problems.push(id + ' "' + d.label + '": ' + bars.length + ' of ' + d.data.length + ' bars');
          bars.forEach(function (b, k) {
            if (!(isFinite(b.x) && isFinite(b.base) && Math.abs(b.x - b.base) >= 1))
              problems.push(id + ' ' + d.data[k].label + ': no bar drawn');
          });
        });
        return;
      }
      if (c.$rg1Marks === undefined) return;
      var inRange = regions.filter(function (r) { return stripRect(c, r); });
      if (c.$rg1Marks !== inRange.length || !inRange.length)
        problems.push(id + ': ' + c.$rg1Marks + ' region marks drawn of ' + inRange.length);
      var img = pixels(c.canvas), dpr = c.currentDevicePixelRatio || 1;
      inRange.forEach(function (r) {
        var q = stripRect(c, r);
        if (q.w <= 3) return;  // too thin to sample apart from its neighbours' edges
        var at = 4 * (Math.floor((q.y + q.h / 2) * dpr) * img.width + Math.floor((q.x + q.w / 2) * dpr));
        var p = img.data.slice(at, at + 4);
        var want = [1, 3, 5].map(function (o) { return parseInt(r.color.substr(o, 2), 16); });
        if (p[3] !== 255 || want.some(function (v, j) { return Math.abs(v - p[j]) > 2; }))
          problems.push(id + ' ' + r.label + ': its mark is not on the canvas (pixel ' + Array.prototype.join.call(p, ',') + ')');
        else
          marks++;
      });
    });
    var canvases = document.querySelectorAll('canvas');
    canvases.forEach(function (cv) {
      if (!cv.width || !cv.height) { problems.push(cv.id + ': zero size'); return; }
      var px = pixels(cv).data, ink = 0;
      for (var i = 3; i < px.length; i += 4) if (px[i]) ink++;
      if (!ink) problems.push(cv.id + ': blank');
    });
    var images = document.querySelectorAll('img');
    images.forEach(function (im) {
      if (!im.complete || !im.naturalWidth) problems.push((im.alt || 'image') + ': not decoded');
    });
    var el = document.getElementById('rg1-check');
    el.setAttribute('data-status', problems.length ? 'fail' : 'ok');
    el.setAttribute('data-charts', String(canvases.length));
    el.setAttribute('data-images', String(images.length));
    el.setAttribute('data-regions', String(regions.length));
    el.setAttribute('data-marks', String(marks));
    el.textContent = problems.length ? 'page check failed: ' + problems.join('; ')
                                     : 'page check: ' + canvases.length + ' charts, ' + images.length + ' images and ' +
                                       regions.length + ' regions (' + marks + ' marks sampled) rendered';
    // A page that embeds this one (the browser test opens several pages at once) gets the verdict.
    if (window.parent !== window)
      window.parent.postMessage({rg1Check: el.getAttribute('data-status'), text: el.textContent,
                                 charts: canvases.length, images: images.length, regions: regions.length,
                                 marks: marks}, '*');
  }
  try {
    JSON.parse(document.getElementById('rg1-charts').textContent).forEach(draw);
  } catch (e) {
    window.rg1Errors.push(String(e && e.stack || e));
  }
  window.addEventListener('load', function () { setTimeout(check, 0); });
})();
)";

// First in <head>: collects errors of every later script (Chart.js's included).
const char* const kErrorCatcher = R"(
window.rg1Errors = [];
window.addEventListener('error', function (e) { window.rg1Errors.push('error: ' + e.message); });
(function () {
  var original = console.error;
  console.error = function () {
    window.rg1Errors.push('console.error: ' + Array.prototype.join.call(arguments, ' '));
    return original.apply(console, arguments);
  };
})();
)";

std::string Page::finish() const {
  std::string o = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + escape(title_) +
                  "</title>\n<style>" + kStyle + "</style>\n<script>" + kErrorCatcher + "</script>\n";
  o += "<script>/* Chart.js " + std::string(kChartJs_version) + " (MIT licence), inlined by rg1 */\n";
  o.append(reinterpret_cast<const char*>(kChartJs), kChartJs_size);
  o += "\n</script>\n</head>\n<body>\n<h1>" + escape(title_) + "</h1>\n" + body_;
  o += "<p id=\"rg1-check\" data-status=\"pending\">page check: not run (scripts disabled?)</p>\n";
  o += "<script type=\"application/json\" id=\"rg1-charts\">" + script_json(charts_) + "</script>\n";
  o += "<script type=\"application/json\" id=\"rg1-regions\">" + script_json(regions_) + "</script>\n";
  o += std::string("<script>") + kScript + "</script>\n</body>\n</html>\n";
  return o;
}

void facts(Page& p, const std::vector<std::pair<std::string, std::string>>& rows) {
  std::string h = "<dl class=\"facts\">\n";
  for (const auto& [k, v] : rows) h += "<dt>" + escape(k) + "</dt><dd>" + escape(v) + "</dd>\n";
  p.html(h + "</dl>\n");
}

// The units in pipeline order, then memory: the columns of every unit table.
std::vector<std::string> unit_columns() {
  std::vector<std::string> v;
  for (int u = 0; u < sc::kUnitCount; ++u) v.push_back(sc::unit_name(u));
  v.push_back("memory");
  return v;
}

uint64_t busy_of(const nlohmann::json& stretch, const std::string& unit) {
  if (unit == "memory") return stretch.value("memory_busy", uint64_t{0});
  if (!stretch.contains("units") || !stretch["units"].contains(unit)) return 0;
  return stretch["units"][unit].value("busy", uint64_t{0});
}

// A frame or region table: the summary's columns (traces/trace_summary.h, the same rows `rg1
// trace summary` prints) with each unit's busy share, the limiter's cell marked.
void stretch_table(Page& p, const std::vector<traces::SummaryRow>& rows, const nlohmann::json& stretches, bool frames,
                   const nlohmann::json& frame_errors) {
  const std::vector<std::string> units = unit_columns();
  std::string h = "<table>\n<tr><th class=\"l\">" + std::string(frames ? "frame" : "region") + "</th>";
  if (!frames) h += "<th>frame</th>";
  h += "<th>begin ms</th><th>ms</th><th>cycles</th>";
  for (const std::string& u : units) h += "<th>" + u + " %</th>";
  h += "<th class=\"l\">limiter</th><th>margin</th><th class=\"l\">next</th>";
  h += frames ? "<th>vsync wait</th>" : "<th>triangles</th><th>samples</th><th>bytes</th>";
  if (frames && !frame_errors.empty()) h += "<th>PSNR dB</th><th>max err</th>";
  h += "</tr>\n";
  for (size_t i = 0; i < rows.size(); ++i) {
    const traces::SummaryRow& r = rows[i];
    const nlohmann::json& s = i < stretches.size() ? stretches[i] : nlohmann::json::object();
    h += fmt::format("<tr class=\"{}\"><td class=\"l\">{}</td>", escape(r.kind), escape(r.label));
    if (!frames) h += fmt::format("<td>{}</td>", r.frame);
    h += fmt::format("<td>{:.3f}</td><td>{:.3f}</td><td>{}</td>", r.begin_ms, r.end_ms - r.begin_ms, r.cycles);
    // traces::limiter_of names no unit where none had work of its own (a swap waiting for the
    // pipe to drain): nothing to mark.
    const bool limited = r.limiter != traces::kNoUnit;
    for (const std::string& u : units)
      h += fmt::format("<td{}>{}</td>", limited && u == r.limiter ? " class=\"lim\"" : "",
                       pct(static_cast<double>(busy_of(s, u)), static_cast<double>(r.cycles)));
    h += fmt::format("<td class=\"l{}\">{}</td><td>{:.1f}</td><td class=\"l\">{}</td>", limited ? " lim" : "", escape(r.limiter), r.margin_pct,
                     escape(r.next));
    if (frames)
      h += fmt::format("<td>{}</td>", r.vsync_wait_cycles);
    else
      h += fmt::format("<td>{}</td><td>{}</td><td>{}</td>", r.triangles, r.samples, r.bytes);
    if (frames && !frame_errors.empty()) {
      const nlohmann::json& e = i < frame_errors.size() ? frame_errors[i] : nlohmann::json::object();
      const bool bad = !e.value("within_bound", true);
      h += fmt::format("<td>{}</td><td{}>{}</td>",
                       e.contains("psnr_db") && e["psnr_db"].is_number() ? fixed(e["psnr_db"].get<double>(), 2) : "inf",
                       bad ? " class=\"bad\"" : "", e.value("max_abs_error", 0));
    }
    h += "</tr>\n";
  }
  p.html(h + "</table>\n");
}

// A region's colour by kind, every second one of a kind lighter: back-to-back draws overlap
// (the next starts while the last one's pixels drain), and alternate shades keep them apart.
const char* region_color(const std::string& kind, size_t nth) {
  const bool light = nth % 2 == 1;
  if (kind == "draw") return light ? "#6baed6" : "#1f77b4";
  if (kind == "clear") return light ? "#c49c94" : "#8c564b";
  if (kind == "resolve") return light ? "#f7b6d2" : "#e377c2";
  if (kind == "swap") return light ? "#dbdb8d" : "#bcbd22";
  return light ? "#c7c7c7" : "#7f7f7f";
}

// The timeline's tracks as charts: the regions (draws, clears, resolves, swaps) as lanes, then
// each unit's states stacked (they add up to 100 %), memory busy, bandwidth per client stacked,
// each with the regions' strip along its top.
void timeline_charts(Page& p, const traces::Timeline& t, const std::vector<traces::SummaryRow>& regions) {
  nlohmann::json xs = nlohmann::json::array();
  const nlohmann::json tj = traces::to_json(t);
  xs.push_back(tj["begin_ms"]);
  for (const auto& x : tj["end_ms"]) xs.push_back(x);
  // Each region goes in the first lane of its kind free at its start, so overlapping regions
  // (a draw starts while the last one drains) never hide each other.
  std::map<std::string, std::vector<double>> lane_end;
  std::vector<size_t> lane_of;
  for (const traces::SummaryRow& r : regions) {
    std::vector<double>& ends = lane_end[r.kind];
    size_t l = 0;
    while (l < ends.size() && ends[l] > r.begin_ms) ++l;
    if (l == ends.size()) ends.push_back(0);
    ends[l] = r.end_ms;
    lane_of.push_back(l);
  }
  nlohmann::json marks = nlohmann::json::array();
  std::map<std::string, size_t> nth;
  for (size_t i = 0; i < regions.size(); ++i) {
    const traces::SummaryRow& r = regions[i];
    const std::string lane = lane_end[r.kind].size() == 1 ? r.kind : fmt::format("{} ({})", r.kind, lane_of[i] + 1);
    marks.push_back({{"kind", r.kind}, {"lane", lane}, {"label", r.label}, {"b", std::round(r.begin_ms * 1e6) / 1e6},
                     {"e", std::round(r.end_ms * 1e6) / 1e6}, {"color", region_color(r.kind, nth[r.kind]++)}});
  }
  const bool markers = !marks.empty();
  if (markers)
    p.chart({{"title", "regions: draws, clears, resolves and swaps (hover for each)"}, {"kind", "regions"},
             {"x", "simulated ms"}, {"xs", xs}, {"series", nlohmann::json::array()}},
            true, "lanes");
  p.regions(std::move(marks));
  p.begin_grid();
  for (const nlohmann::json& tr : tj["tracks"]) {
    const std::string name = tr["name"];
    const bool bandwidth = name.rfind("bandwidth", 0) == 0;
    const bool states = tr["series"].size() == 4 && tr["series"][0]["key"] == "busy";
    nlohmann::json spec = {{"title", states ? name + ": busy / starved / blocked / memory wait" : name},
                           {"kind", states || bandwidth ? "area" : "line"},
                           {"x", "simulated ms"},
                           {"y", tr["series"][0]["unit"]},
                           {"xs", xs},
                           {"markers", markers}};
    if (states || tr["series"][0]["unit"] == "%") spec["ymax"] = 100;
    nlohmann::json series = nlohmann::json::array();
    size_t i = 0;
    for (const nlohmann::json& s : tr["series"]) {
      const std::string key = s["key"];
      series.push_back({{"label", key}, {"color", states ? state_color(key) : palette(i++)}, {"y", s["value"]}});
    }
    spec["series"] = std::move(series);
    p.chart(std::move(spec));
  }
  p.end_grid();
}

// Error against time as a scatter: the Pareto front (no point better on both) joined in blue,
// the others grey. `label` names each point in its tooltip.
void error_time_chart(Page& p, const std::vector<render::ParetoPoint>& pts, const std::string& title, const std::string& x,
                      const std::string& y) {
  const std::vector<bool> front = render::pareto_front(pts);
  std::vector<size_t> on;
  nlohmann::json dominated = nlohmann::json::array(), best = nlohmann::json::array();
  for (size_t i = 0; i < pts.size(); ++i)
    if (front[i]) on.push_back(i);
    else dominated.push_back({{"x", pts[i].x}, {"y", pts[i].y}, {"label", pts[i].label}});
  std::sort(on.begin(), on.end(), [&](size_t a, size_t b) { return pts[a].x < pts[b].x; });
  for (const size_t i : on) best.push_back({{"x", pts[i].x}, {"y", pts[i].y}, {"label", pts[i].label}});
  nlohmann::json series = nlohmann::json::array();
  series.push_back({{"label", "Pareto front"}, {"color", "#1f5fbf"}, {"line", true}, {"points", best}});
  if (!dominated.empty()) series.push_back({{"label", "dominated"}, {"color", "#aaaaaa"}, {"points", dominated}});
  p.chart({{"title", title}, {"kind", "scatter"}, {"x", x}, {"y", y}, {"series", series}}, true);
}

std::string ms_text(const nlohmann::json& rep) {
  return rep.contains("chip_seconds") && rep["chip_seconds"].is_number() ? fixed(rep["chip_seconds"].get<double>() * 1e3, 3) + " ms"
                                                                         : "n/a";
}

}  // namespace

std::string render_page(const nlohmann::json& rep, const std::vector<PageImage>& images, const traces::Timeline& timeline,
                        size_t max_intervals) {
  Page p("RG-1 render: " + rep.value("scene", std::string("?")));
  std::vector<std::pair<std::string, std::string>> f = {
      {"fidelity", rep.value("fidelity", std::string("?"))},
      {"viewport", fmt::format("{}x{}", rep.value("width", 0), rep.value("height", 0))},
      {"frames", std::to_string(rep.value("frames", 0))}};
  const bool timed = rep.contains("total_cycles") && rep["total_cycles"].is_number();
  if (timed) {
    f.emplace_back("cycles", fmt::format("{} ({} at {:.0f} MHz)", rep["total_cycles"].get<uint64_t>(), ms_text(rep),
                                         num(rep, "clock_hz") * 1e-6));
    f.emplace_back("bottleneck (whole run)", rep.value("bottleneck", std::string("?")));
  } else {
    f.emplace_back("cycles", "n/a (the functional fidelity has no time)");
  }
  if (rep.contains("error")) {
    const nlohmann::json& e = rep["error"];
    f.emplace_back("vs golden (worst frame)",
                   fmt::format("PSNR {} dB, max abs error {} LSB, mean {:.4f} LSB, SSIM {:.5f}, {} pixels differ",
                               e["psnr_db"].is_number() ? fixed(e["psnr_db"].get<double>(), 2) : "inf",
                               e.value("max_abs_error", 0), num(e, "mean_abs_error"), num(e, "ssim"),
                               e.value("differing_pixels", 0)));
    f.emplace_back("verdict", e.value("verdict", std::string()));
  }
  f.emplace_back("wall", fixed(num(rep, "wall_seconds"), 3) + " s (driver + chip)");
  f.emplace_back("rg1 version", rep.value("version", std::string("?")));
  facts(p, f);

  if (!images.empty()) {
    p.heading("Last frame: chip, golden model, difference");
    if (images.size() > 2)
      p.note("The heat map is each pixel's largest channel difference between chip and golden on a log scale: black "
             "equal, blue 1 LSB, through cyan, green and yellow to red at the frame's largest difference.");
    p.images(images);
  }
  if (!timed) {
    p.note("No timing: the functional fidelity runs the cores without time (rg1 render --fidelity approx).");
    return p.finish();
  }
  const traces::Summary s = traces::summarize(rep);
  if (!timeline.tracks.empty() && !timeline.end_ms.empty()) {
    p.heading("Timeline");
    p.note(fmt::format("Each unit's share of its time working, starved of input, blocked by a full output FIFO and "
                       "waiting for memory, and the memory's busy share and bandwidth per client, in {} intervals: "
                       "the counter samples (rg1 render --trace-interval), thinned evenly when there are more than {}.",
                       timeline.end_ms.size(), max_intervals));
    p.note("The regions chart shows when each draw, clear, resolve and swap ran; the coloured strip along the top of "
           "every chart below marks the same stretches (one row per lane, same colours), so a unit's busy or starved "
           "spell can be read against the draw that caused it.");
    timeline_charts(p, timeline, s.regions);
  }
  const nlohmann::json no_errors = nlohmann::json::array();
  p.heading("Frames");
  p.note("Busy share of each unit per frame; the limiter (most cycles of its own work) is highlighted, the margin is "
         "the gap to the next in points.");
  stretch_table(p, s.frames, rep.value("per_frame", nlohmann::json::array()), true,
                rep.contains("error") ? rep["error"].value("per_frame", no_errors) : no_errors);
  p.heading("Draws, clears, resolves and swaps");
  stretch_table(p, s.regions, rep.value("per_region", nlohmann::json::array()), false, no_errors);
  if (!s.bytes.empty()) {
    std::string h = "<table>\n<tr><th class=\"l\">memory client</th><th>bytes</th><th>MB/s over the run</th></tr>\n";
    for (const auto& [client, bytes] : s.bytes)
      h += fmt::format("<tr><td class=\"l\">{}</td><td>{}</td><td>{:.1f}</td></tr>\n", escape(client), bytes,
                       s.seconds > 0 ? static_cast<double>(bytes) / s.seconds * 1e-6 : 0.0);
    p.heading("Memory traffic");
    p.html(h + "</table>\n");
  }
  return p.finish();
}

std::string quality_page(const nlohmann::json& rep) {
  Page p("RG-1 quality: " + rep.value("scene", std::string("?")));
  facts(p, {{"reference", fmt::format("golden ideal mode: per-pixel Phong, exact depth, {0}x{0} samples per pixel",
                                      rep.value("ideal_samples_per_axis", 0))},
            {"chip", "approx fidelity, swap interval 0"},
            {"rg1 version", rep.value("version", std::string("?"))}});
  std::vector<render::ParetoPoint> pts;
  std::string h =
      "<table>\n<tr><th class=\"l\">configuration</th><th>golden PSNR</th><th>golden mean</th><th>golden SSIM</th>"
      "<th>golden wall s</th><th>chip PSNR</th><th>chip mean</th><th>chip cycles</th><th>chip frame ms</th></tr>\n";
  const nlohmann::json rows = rep.value("rows", nlohmann::json::array());
  for (size_t i = 0; i < rows.size(); ++i) {
    const nlohmann::json& r = rows[i];
    const nlohmann::json& g = r["golden_vs_ideal"];
    auto db = [](const nlohmann::json& c) { return c["psnr_db"].is_number() ? fixed(c["psnr_db"].get<double>(), 2) : "inf"; };
    h += fmt::format("<tr><td class=\"l\">{}</td><td>{}</td><td>{:.3f}</td><td>{:.4f}</td><td>{:.3f}</td>", escape(r.value("name", "")),
                     db(g), num(g, "mean_abs_error"), num(g, "ssim"), num(r, "golden_wall_seconds"));
    if (r.contains("chip_vs_ideal")) {
      const nlohmann::json& c = r["chip_vs_ideal"];
      h += fmt::format("<td>{}</td><td>{:.3f}</td><td>{}</td><td>{:.3f}</td></tr>\n", db(c), num(c, "mean_abs_error"),
                       r.value("chip_cycles", uint64_t{0}), num(r, "chip_frame_ms"));
      pts.push_back({i, num(r, "chip_frame_ms"), num(c, "mean_abs_error"), r.value("name", "")});
    } else {
      h += "<td class=\"l\" colspan=\"4\">chip: " + escape(r.value("chip_missing", "")) + "</td></tr>\n";
    }
  }
  if (!pts.empty()) {
    p.heading("Error against frame time");
    error_time_chart(p, pts, "chip: mean absolute error against the ideal vs simulated frame time", "simulated frame time (ms)",
                     "mean absolute error (LSB)");
  }
  p.heading("Configurations");
  p.html(h + "</table>\n");
  return p.finish();
}

std::string sweep_page(const std::vector<nlohmann::json>& points) {
  const std::string scene = points.empty() ? "?" : points.front().value("scene", std::string("?"));
  Page p("RG-1 sweep: " + scene);
  // The parameters that vary name the points; the others say nothing here.
  std::set<std::string> varying;
  for (const nlohmann::json& j : points)
    for (auto it = j["params"].begin(); it != j["params"].end(); ++it)
      if (it.value() != points.front()["params"].value(it.key(), nlohmann::json())) varying.insert(it.key());
  auto label = [&](const nlohmann::json& params) {
    std::string s;
    for (auto it = params.begin(); it != params.end(); ++it)
      if (varying.count(it.key()) || varying.empty()) s += (s.empty() ? "" : " ") + it.key() + "=" + it.value().get<std::string>();
    return s;
  };
  // The error axis: against the ideal where every measured point has it (sweep --ideal N),
  // else against the golden spec mode.
  bool ideal = false, any_ok = false;
  for (const nlohmann::json& j : points)
    if (!j.contains("error") && j.contains("chip_ms")) {
      ideal = any_ok ? ideal && j.contains("ideal") : j.contains("ideal");
      any_ok = true;
    }
  auto error_of = [&](const nlohmann::json& j) {
    return ideal ? num(j["ideal"], "mean_abs_error") : num(j, "mean_abs_error", num(j, "max_abs_error"));
  };
  const std::string y_title = ideal ? "mean absolute error vs ideal (LSB)" : "mean absolute error vs golden (LSB)";
  std::vector<render::ParetoPoint> pts;
  for (const nlohmann::json& j : points)
    if (!j.contains("error") && j.contains("chip_ms") && (ideal || j.contains("mean_abs_error") || j.contains("max_abs_error")))
      pts.push_back({j.value("index", size_t{0}), num(j, "chip_ms"), error_of(j), label(j["params"])});
  const std::vector<bool> front = render::pareto_front(pts);
  size_t failed = 0;
  for (const nlohmann::json& j : points) failed += j.contains("error");
  facts(p, {{"points", fmt::format("{} ({} ok, {} failed)", points.size(), points.size() - failed, failed)},
            {"varying", varying.empty() ? "nothing" : fmt::format("{}", fmt::join(varying, ", "))},
            {"error axis", y_title}});
  if (!pts.empty()) {
    p.heading("Error against frame time");
    error_time_chart(p, pts, "image error vs simulated frame time (hover a point for its parameters)",
                     "simulated frame time (ms)", y_title);
  } else {
    p.note("No point has both a frame time and an error (sweep without --no-golden, or with --ideal N).");
  }
  const std::vector<std::string> units = unit_columns();
  std::string h = "<table>\n<tr><th>point</th><th class=\"l\">parameters</th><th class=\"l\">status</th><th>cycles</th>"
                  "<th>frame ms</th><th>error</th>";
  for (const std::string& u : units) h += "<th>" + u + " %</th>";
  h += "</tr>\n";
  size_t k = 0;
  for (const nlohmann::json& j : points) {
    const bool ok = !j.contains("error");
    h += fmt::format("<tr><td>{}</td><td class=\"l\">{}</td>", j.value("index", size_t{0}), escape(label(j["params"])));
    if (!ok) {
      h += "<td class=\"l bad\" colspan=\"" + std::to_string(4 + units.size()) + "\">failed: " +
           escape(j["error"].is_string() ? j["error"].get<std::string>() : j["error"].dump()) + "</td></tr>\n";
      continue;
    }
    const bool plotted = k < pts.size() && pts[k].index == j.value("index", size_t{0});
    const bool on_front = plotted && front[k];
    h += fmt::format("<td class=\"l\">ok</td><td>{}</td><td>{:.3f}</td><td{}>{}</td>", j.value("cycles", uint64_t{0}),
                     num(j, "chip_ms"), on_front ? " class=\"front\" title=\"on the Pareto front\"" : "",
                     plotted ? fixed(pts[k].y, 3) : "");
    if (plotted) ++k;
    std::string top;
    double top_v = -1;
    const nlohmann::json busy = j.value("busy_pct", nlohmann::json::object());
    for (const std::string& u : units)
      if (num(busy, u.c_str(), -1) > top_v) top_v = num(busy, u.c_str(), -1), top = u;
    for (const std::string& u : units)
      h += fmt::format("<td{}>{:.1f}</td>", u == top ? " class=\"lim\"" : "", num(busy, u.c_str()));
    h += "</tr>\n";
  }
  p.heading("Points");
  p.note("Busy share of each unit over the point's run; the busiest is highlighted. Blue errors are on the Pareto front.");
  p.html(h + "</table>\n");
  return p.finish();
}

void write_page(const std::string& path, const std::string& html) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot write the HTML report " + path);
  f << html;
  f.close();
  if (!f) throw std::runtime_error("cannot write the HTML report " + path);
}

}  // namespace rg1::report
