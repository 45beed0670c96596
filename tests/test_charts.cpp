// Charts: gnuplot runs without a shell (a folder named with a quote and $(...) is only a folder), its PNG appears
// only when it succeeded, and a failing script leaves none.
#include "io/files.hpp"
#include "render/charts.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>

using namespace evonav;
namespace fs = std::filesystem;

namespace {

std::string hostile_dir() {
  const auto d =
      ::testing::TempDir() + "evonav charts x'; touch pwned; echo '$(touch pwned2)" + std::to_string(::getpid());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

render::ChartSpec line_chart() {
  render::ChartSpec spec;
  spec.kind = render::ChartKind::lines;
  spec.title = "t";
  spec.xlabel = "x";
  spec.ylabel = "y";
  spec.png = "chart.png";
  spec.series.push_back({"data.csv:2", "a", "#1f77b4", ""});
  return spec;
}

}  // namespace

TEST(Charts, GnuplotRunsWithoutAShellAndRenamesItsPngIntoPlace) {
  if (!render::gnuplot_available()) GTEST_SKIP() << "gnuplot with pngcairo is not installed";
  const auto d = hostile_dir();
  io::write_file_atomic(d + "/data.csv", "x,y\n1,0.5\n2,0.7\n3,0.2\n");
  render::write_chart_script(line_chart(), d + "/chart.gp");
  ASSERT_TRUE(render::run_gnuplot(d + "/chart.gp"));
  EXPECT_GT(fs::file_size(d + "/chart.png"), 1000u);
  for (const auto& e : fs::directory_iterator(d)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();  // no temporary left
  }
  EXPECT_FALSE(fs::exists("pwned"));
  EXPECT_FALSE(fs::exists("pwned2"));
  EXPECT_FALSE(fs::exists(fs::path(d).parent_path() / "pwned"));
}

TEST(Charts, AScriptThatExitsZeroWithoutAWholePngLeavesNoPng) {
  // As gnuplot does when the disk fills: exit 0, and the output cut short (here, text instead of a PNG).
  if (!render::gnuplot_available()) GTEST_SKIP() << "gnuplot with pngcairo is not installed";
  const auto d = hostile_dir();
  io::write_file_atomic(d + "/chart.gp", "if (!exists('out')) out = 'chart.png'\nset terminal dumb\nset output out\n"
                                         "plot x\n");
  EXPECT_FALSE(render::run_gnuplot(d + "/chart.gp"));
  EXPECT_FALSE(fs::exists(d + "/chart.png"));
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(d)) files += e.path().extension() != ".gp";
  EXPECT_EQ(files, 0u);
}

TEST(Charts, AWholePngHasItsSignatureFirstAndItsEndChunkLast) {
  if (!render::gnuplot_available()) GTEST_SKIP() << "gnuplot with pngcairo is not installed";
  const auto d = hostile_dir();
  io::write_file_atomic(d + "/data.csv", "x,y\n1,0.5\n2,0.7\n3,0.2\n");
  render::write_chart_script(line_chart(), d + "/chart.gp");
  ASSERT_TRUE(render::run_gnuplot(d + "/chart.gp"));
  EXPECT_TRUE(render::whole_png(d + "/chart.png"));
  const std::string bytes = io::read_text_file(d + "/chart.png", io::kAnySize);
  io::write_file_atomic(d + "/cut.png", bytes.substr(0, bytes.size() - 1));
  EXPECT_FALSE(render::whole_png(d + "/cut.png"));
  io::write_file_atomic(d + "/empty.png", "");
  EXPECT_FALSE(render::whole_png(d + "/empty.png"));
  EXPECT_FALSE(render::whole_png(d + "/missing.png"));
}

TEST(Charts, AFailingScriptLeavesNoPng) {
  if (!render::gnuplot_available()) GTEST_SKIP() << "gnuplot with pngcairo is not installed";
  const auto d = hostile_dir();
  render::write_chart_script(line_chart(), d + "/chart.gp");  // data.csv is missing: gnuplot exits non-zero
  EXPECT_FALSE(render::run_gnuplot(d + "/chart.gp"));
  EXPECT_FALSE(fs::exists(d + "/chart.png"));
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(d)) files += e.path().extension() != ".gp";
  EXPECT_EQ(files, 0u);
}

TEST(Charts, AMarkIsADashedLineAtItsXWithItsLabelQuoted) {
  const auto d = hostile_dir();
  auto spec = line_chart();
  spec.marks = {{136, "1 large 112 (stagnation)"}, {300, "it's 2"}};
  const auto script = d + "/chart.gp";
  render::write_chart_script(spec, script);
  const auto text = io::read_text_file(script);
  EXPECT_NE(text.find("set arrow from 136, graph 0 to 136, graph 1 nohead dt 2"), std::string::npos) << text;
  EXPECT_NE(text.find("set label '1 large 112 (stagnation)' at 136, graph 0.98 rotate by 90"), std::string::npos);
  EXPECT_NE(text.find("set label 'it''s 2' at 300,"), std::string::npos) << text;  // a quote written twice
  EXPECT_NE(text.find("set arrow from 300,"), std::string::npos);
}
