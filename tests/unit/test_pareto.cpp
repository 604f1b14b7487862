// Pareto.*: the front of a sweep (lower is better on both axes) and its plot.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/render/pareto.h"

namespace rg1::test {

namespace {
size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}
}  // namespace

TEST(Pareto, FrontHoldsThePointsNoOtherBeatsOnBothAxes) {
  const std::vector<render::ParetoPoint> p = {
      {0, 1.0, 9.0, "fast, coarse"}, {1, 2.0, 4.0, "mid"},        {2, 3.0, 4.0, "slower, same error"},
      {3, 4.0, 1.0, "slow, fine"},   {4, 2.5, 5.0, "dominated"},  {5, 1.0, 9.0, "tie with 0"},
  };
  const std::vector<bool> f = render::pareto_front(p);
  EXPECT_EQ(f, (std::vector<bool>{true, true, false, true, false, true}));  // equal points both stay
  EXPECT_TRUE(render::pareto_front({}).empty());
}

TEST(Pareto, PlotShowsEveryPointWithTheDominatedFaded) {
  const std::vector<render::ParetoPoint> p = {{0, 1, 3, "a<b"}, {1, 2, 1, "c"}, {2, 3, 3, "d"}};
  const std::vector<bool> f = render::pareto_front(p);
  const std::string svg = render::pareto_svg(p, f, "t", "x", "y");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_EQ(count(svg, "<circle class=\"front\""), 2u);
  EXPECT_EQ(count(svg, "<circle class=\"dominated\""), 1u);
  EXPECT_EQ(count(svg, "fill-opacity=\"0.25\""), 1u);
  EXPECT_NE(svg.find("a&lt;b"), std::string::npos);  // labels are escaped
  EXPECT_EQ(count(svg, "<polyline"), 1u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

}  // namespace rg1::test
