// Pareto.*: the front of a sweep (lower is better on both axes) and its plot.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/render/pareto.h"
#include "sim/render/pareto_plot.h"
#include "tests/common/temp_path.h"

namespace rg1::test {

namespace {
size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

TEST(Pareto, FrontHoldsThePointsNoOtherBeatsOnBothAxes) {
  const std::vector<render::ParetoPoint> p = {
      {0, 1.0, 9.0, "fast, coarse"}, {1, 2.0, 4.0, "mid"},        {2, 3.0, 4.0, "slower, same error"},
      {3, 4.0, 1.0, "slow, fine"},   {4, 2.5, 5.0, "dominated"},  {5, 1.0, 9.0, "tie with 0"},
  };
  const std::vector<bool> f = render::pareto_front(p);
  EXPECT_EQ(f, (std::vector<bool>{true, true, false, true, false, true}));  // equal points both stay
  EXPECT_TRUE(render::pareto_front({}).empty());
}

// The SVG's elements with an attribute of exactly `attr="value"`; `tag` is the element's name.
size_t elements_with(const std::string& svg, const std::string& tag, const std::string& attr) {
  size_t n = 0;
  for (size_t at = svg.find("<" + tag); at != std::string::npos; at = svg.find("<" + tag, at + 1)) {
    const size_t end = svg.find('>', at);
    if (svg.substr(at, end - at).find(attr) != std::string::npos) ++n;
  }
  return n;
}

TEST(Pareto, PlotShowsEveryPointWithTheDominatedFaded) {
  const std::vector<render::ParetoPoint> p = {{0, 1, 3, "a<b #1"}, {1, 2, 1, "c"}, {2, 3, 3, "d"}, {3, 2.5, 2.5, "e"}};
  const std::vector<bool> f = render::pareto_front(p);
  const std::string path = rg1::test::temp_path("pareto_plot_test.svg").string();
  render::write_pareto_plot(path, p, f, {"title & more", "x", "y"});
  std::ifstream in(path);
  const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  // PLplot draws a filled circle as a filled polyline: 2 on the front, 2 faded.
  const std::string front_fill = std::string("fill=\"") + render::kFrontColor + "\"";
  const std::string dominated_fill = std::string("fill=\"") + render::kDominatedColor + "\"";
  EXPECT_EQ(elements_with(svg, "polyline", front_fill), 2u);
  EXPECT_EQ(elements_with(svg, "polyline", dominated_fill), 2u);
  EXPECT_EQ(count(svg, dominated_fill + "\n      fill-opacity=\"0.300000\""), 2u);
  // PLplot writes text as character references: '<' and '&' cannot break the XML.
  EXPECT_NE(svg.find("&#x3c;"), std::string::npos);
  EXPECT_NE(svg.find("&#x26;"), std::string::npos);
  EXPECT_EQ(svg.find("title &"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(Pareto, PlotToAnUnwritablePathIsAnErrorNamingIt) {
  const std::vector<render::ParetoPoint> p = {{0, 1, 3, "a"}};
  try {
    render::write_pareto_plot("/no/such/dir/p.svg", p, render::pareto_front(p), {"t", "x", "y"});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/dir/p.svg"), std::string::npos);
  }
}

}  // namespace
}  // namespace rg1::test
