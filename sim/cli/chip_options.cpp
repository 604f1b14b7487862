#include "sim/cli/chip_options.h"

#include <fstream>
#include <iostream>
#include <stdexcept>

#include <fmt/format.h>
#include <zlib.h>

#include "sim/cli/subcommand.h"
#include "sim/render/chip_file.h"
#include "sim/render/tunables.h"

namespace rg1::cli {

void add_chip_options(CLI::App* c, const std::shared_ptr<ChipArgs>& a, bool with_set) {
  std::string presets;
  for (const std::string& p : render::chip_presets()) presets += (presets.empty() ? "" : ", ") + p;
  c->add_option("--chip", a->chip, "Chip configuration file (JSON), or a preset: " + presets)->group("Chip");
  if (with_set)
    c->add_option("--set", a->sets, "Chip parameter NAME=VALUE, on top of --chip (repeatable; names in docs/exploration.md)")
        ->group("Chip");
  for (const render::Tunable& t : render::tunables()) {
    const std::string name = t.name;
    c->add_option_function<std::string>(
         t.option(), [a, name](const std::string& v) { a->options.emplace_back(name, v); },
         std::string(t.doc) + " [" + (*t.unit ? std::string(t.unit) + ", " : "") + t.range_text() + "]")
        ->group("Chip");
  }
}

render::RenderOptions chip_options(const ChipArgs& a, render::RenderOptions o) {
  if (a.chip) render::load_chip(*a.chip, o);
  for (const auto& [name, v] : a.options) render::set_tunable(o, name, v);
  for (const std::string& kv : a.sets) render::set_tunable(o, kv);
  render::check_tunables(o);
  return o;
}

std::string file_crc32(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path);
  uLong crc = crc32(0L, Z_NULL, 0);
  char buf[1 << 16];
  while (f) {
    f.read(buf, sizeof buf);
    crc = crc32(crc, reinterpret_cast<const Bytef*>(buf), static_cast<uInt>(f.gcount()));
  }
  return fmt::format("{:08x}", crc);
}

void add_provenance(nlohmann::json& rep, const std::string& input_kind, const std::string& input_path,
                    const render::RenderOptions& o) {
  rep["version"] = RG1_VERSION;
  rep[input_kind + "_crc32"] = file_crc32(input_path);
  rep["config"] = render::config_json(o);
}

}  // namespace rg1::cli

namespace rg1::cli {

Subcommand add_chip(CLI::App& app) {
  struct Args {
    ChipArgs chip;
    bool markdown = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = app.add_subcommand("chip", "Print the effective chip configuration (--chip, options, --set) as a configuration file");
  c->add_flag("--markdown", a->markdown, "Print the table of every tunable for docs/exploration.md instead");
  add_chip_options(c, std::shared_ptr<ChipArgs>(a, &a->chip));
  return {c, [a] {
            if (a->markdown) {
              std::cout << render::tunables_markdown();
            } else {
              std::cout << render::config_json(chip_options(a->chip)).dump(2) << "\n";
            }
            return 0;
          }};
}

}  // namespace rg1::cli
