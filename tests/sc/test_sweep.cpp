// Sweep.*: points, shards and the merge of a parameter sweep.
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sim/cli/commands.h"
#include "sim/render/sweep.h"
#include "tests/sc/approx_test_util.h"
#include "tests/common/temp_path.h"

namespace rg1::test {

namespace fs = std::filesystem;

TEST(Sweep, PointsAreTheCartesianProductAndShardsPartitionThem) {
  const std::vector<render::SweepAxis> axes = {render::parse_axis("pipes=1,2,4"), render::parse_axis("aa=none,quincunx")};
  ASSERT_EQ(render::sweep_size(axes), 6u);
  EXPECT_EQ(render::sweep_point(axes, 0), (std::map<std::string, std::string>{{"pipes", "1"}, {"aa", "none"}}));
  EXPECT_EQ(render::sweep_point(axes, 5), (std::map<std::string, std::string>{{"pipes", "4"}, {"aa", "quincunx"}}));
  std::set<std::map<std::string, std::string>> seen;
  for (size_t i = 0; i < 6; ++i) seen.insert(render::sweep_point(axes, i));
  EXPECT_EQ(seen.size(), 6u);
  EXPECT_EQ(render::parse_shard("2/3"), (std::pair<size_t, size_t>{2, 3}));
  EXPECT_THROW(render::parse_shard("4/3"), std::invalid_argument);
  EXPECT_THROW(render::parse_axis("pipes=3"), std::invalid_argument);    // a value the chip does not have
  EXPECT_THROW(render::parse_axis("colour=rgb565"), std::invalid_argument);  // an unknown parameter
  EXPECT_THROW(render::parse_axis("pipes"), std::invalid_argument);
}

TEST(Sweep, PointsRunAndTheMergeFindsMissingOnes) {
  const scene::Scene s = quad_scene(0.5, 0.5);
  const fs::path dir = rg1::test::temp_path("sweep_test");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::vector<render::SweepAxis> axes = {render::parse_axis("clock_mhz=50,100")};
  double chip_ms[2] = {};
  for (size_t i = 0; i < 2; ++i) {
    nlohmann::json j = render::run_point(s, {}, render::sweep_point(axes, i), i, true);
    j["points"] = 2;
    ASSERT_FALSE(j.contains("error")) << j.dump();
    EXPECT_TRUE(j["within_bound"].get<bool>());
    chip_ms[i] = j["chip_ms"].get<double>();
    std::ofstream(dir / ("point_" + std::to_string(i) + ".json")) << j.dump();
  }
  EXPECT_GT(chip_ms[0], 1.5 * chip_ms[1]);  // half the clock, about twice the frame time
  const std::string csv = (dir / "table.csv").string();
  std::ostringstream log;
  EXPECT_EQ(cli::sweep_merge({dir.string()}, csv, false, log), 0);
  std::ifstream f(csv);
  std::string header, row0, row1, extra;
  std::getline(f, header);
  std::getline(f, row0);
  std::getline(f, row1);
  EXPECT_FALSE(std::getline(f, extra));
  EXPECT_EQ(header.rfind("index,status,clock_mhz,", 0), 0u) << header;
  EXPECT_EQ(row1.rfind("1,ok,100,", 0), 0u) << row1;
  EXPECT_EQ(header.back(), '\r');  // RFC 4180 records end in CRLF
  fs::remove(dir / "point_1.json");
  EXPECT_EQ(cli::sweep_merge({dir.string()}, csv, false, log), cli::kExitPointsMissing);  // point 1 of 2 is missing
  fs::remove_all(dir);
}

// The board of the default configuration has 4 MiB; rotated-grid 4x supersampling at 320x240
// does not fit in 1 MiB. Such a point is a result (failed, with render_scene's message), counted
// and listed; the sweep fails unless --keep-going and the merge marks the row.
TEST(Sweep, AFailedPointFailsTheSweepAndIsMarkedInTheMerge) {
  const fs::path dir = rg1::test::temp_path("sweep_fail_test");
  fs::remove_all(dir);
  cli::SweepArgs a;
  a.scene = std::string(RG1_SOURCE_DIR) + "/scenes/aa_edges.json";
  a.sets = {"memory_mib=1,4"};
  a.out_dir = dir.string();
  a.no_golden = true;
  std::ostringstream log;
  EXPECT_EQ(cli::sweep_command(a, log), cli::kExitPointsFailed) << log.str();
  EXPECT_NE(log.str().find("2 points, 1 ok, 1 failed"), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("out of video memory"), std::string::npos) << log.str();
  // The same words as rg1 render: at the scene's viewport, with the option that fits the point.
  EXPECT_NE(log.str().find("aa_edges.json:"), std::string::npos) << log.str();
  EXPECT_NE(log.str().find(": error: out of video memory: the framebuffer"), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("would fit it (now 1)"), std::string::npos) << log.str();
  a.keep_going = true;
  EXPECT_EQ(cli::sweep_command(a, log), 0);

  const std::string csv = (dir / "table.csv").string();
  EXPECT_EQ(cli::sweep_merge({dir.string()}, csv, false, log), cli::kExitPointsFailed);
  EXPECT_EQ(cli::sweep_merge({dir.string()}, csv, true, log), 0);
  std::ifstream f(csv);
  std::string header, row0, row1;
  std::getline(f, header);
  std::getline(f, row0);
  std::getline(f, row1);
  EXPECT_EQ(row0.rfind("0,failed,1,", 0), 0u) << row0;
  EXPECT_NE(row0.find("out of video memory"), std::string::npos) << row0;
  EXPECT_EQ(row1.rfind("1,ok,4,", 0), 0u) << row1;
  fs::remove_all(dir);
}

// Against the ideal image every AA mode has one reference, so they rank: on the sliver scene
// rotated-grid 4x is closer to the ideal than no AA, and slower; both are on the front, while a
// slower clock with the same image is dominated.
TEST(Sweep, IdealErrorRanksAaModesAndTheParetoFrontKeepsTheTradeOff) {
  const fs::path dir = rg1::test::temp_path("sweep_pareto_test");
  fs::remove_all(dir);
  cli::SweepArgs a;
  a.scene = std::string(RG1_SOURCE_DIR) + "/scenes/aa_edges.json";
  a.sets = {"aa=none,rotated4", "clock_mhz=50,100", "width=80", "height=60"};
  a.out_dir = dir.string();
  a.no_golden = true;
  a.ideal_samples = 4;
  std::ostringstream log;
  ASSERT_EQ(cli::sweep_command(a, log), 0) << log.str();
  auto point = [&](size_t i) { return nlohmann::json::parse(std::ifstream(dir / ("point_" + std::to_string(i) + ".json"))); };
  // Points: 0 none@50, 1 none@100, 2 rotated4@50, 3 rotated4@100.
  const double none_err = point(1)["ideal"]["mean_abs_error"].get<double>();
  const double aa_err = point(3)["ideal"]["mean_abs_error"].get<double>();
  EXPECT_LT(aa_err, 0.8 * none_err);
  EXPECT_EQ(point(0)["ideal"]["mean_abs_error"].get<double>(), none_err);  // the clock does not change the image
  const std::string prefix = (dir / "front").string();
  ASSERT_EQ(cli::sweep_merge({dir.string()}, (dir / "t.csv").string(), false, log, prefix), 0) << log.str();
  std::ifstream f(prefix + ".csv");
  std::string line;
  std::map<std::string, std::string> front;  // index -> front_frame_time (no field here needs quoting)
  std::getline(f, line);
  EXPECT_EQ(line, "index,params,chip_ms,ideal_mean_abs_error,ideal_psnr_db,wall_seconds,front_frame_time,front_wall_time\r");
  while (std::getline(f, line)) {
    std::vector<std::string> fields;
    std::stringstream ss(line.substr(0, line.size() - 1));
    for (std::string x; std::getline(ss, x, ',');) fields.push_back(x);
    ASSERT_EQ(fields.size(), 8u) << line;
    front[fields[0]] = fields[6];
  }
  EXPECT_EQ(front, (std::map<std::string, std::string>{{"0", "false"}, {"1", "true"}, {"2", "false"}, {"3", "true"}}));
  EXPECT_TRUE(fs::exists(prefix + ".svg"));
  fs::remove_all(dir);
}

}  // namespace rg1::test
