// rg1 trace summary FILE | rg1 trace diff A B | rg1 trace counters: reading runs back.
#include <iostream>
#include <memory>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "rtl_model/sc/timing_counters.h"
#include "sim/cli/subcommand.h"
#include "traces/trace_files.h"
#include "traces/trace_summary.h"

namespace rg1::cli {

namespace {

nlohmann::json read_json(const std::string& path) {
  const std::string text = traces::read_file(path);  // plain or .gz
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not JSON: " + e.what());
  }
}

struct TraceArgs {
  std::string file, a, b;
  bool json = false, markdown = false;
};

}  // namespace

Subcommand add_trace(CLI::App& app) {
  auto t = std::make_shared<TraceArgs>();
  CLI::App* c = app.add_subcommand("trace", "Read runs back: per-frame and per-draw tables, run-to-run changes, the counters");
  c->require_subcommand(1);
  CLI::App* sum = c->add_subcommand("summary", "Frame and draw table of a report or a Chrome trace: limiter of each, vsync waits, bandwidth");
  sum->add_option("file", t->file, "rg1 render --report JSON or --trace JSON")->required();
  sum->add_flag("--json", t->json, "The table as JSON");
  CLI::App* diff = c->add_subcommand("diff", "What changed unit by unit between two reports, sorted by effect on frame time");
  diff->add_option("a", t->a, "Report before")->required();
  diff->add_option("b", t->b, "Report after")->required();
  CLI::App* cnt = c->add_subcommand("counters", "The counter registry: name, unit, kind, register, trace track, doc");
  cnt->add_flag("--markdown", t->markdown, "As the Markdown table in docs/timing.md");
  return {c, [t, sum, diff, cnt] {
            if (sum->parsed()) {
              const traces::Summary s = traces::summarize(read_json(t->file));
              std::cout << (t->json ? traces::summary_json(s).dump(2) + "\n" : traces::summary_text(s));
            } else if (diff->parsed()) {
              std::cout << traces::diff_text(read_json(t->a), read_json(t->b));
            } else if (cnt->parsed()) {
              if (t->markdown) {
                std::cout << sc::counter_docs_table();
              } else {
                for (const sc::CounterInfo& i : sc::counter_registry())
                  std::cout << i.name << "\t" << i.unit << "\t" << sc::kind_name(i.kind) << "\t" << i.reg << "\t" << i.doc << "\n";
              }
            }
            return 0;
          }};
}

}  // namespace rg1::cli
