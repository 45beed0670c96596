// The HTML report: markdown to HTML, the episodes' binary records in report-data.js, the page's parts, the size
// limit, and the files written.
#include "io/json_fields.hpp"
#include "study/viewer.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

using namespace evonav;
namespace fs = std::filesystem;

namespace {

std::vector<std::uint8_t> unbase64(const std::string& s) {
  std::vector<std::uint8_t> out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (char c : s) {
    int v = c >= 'A' && c <= 'Z'   ? c - 'A'
            : c >= 'a' && c <= 'z' ? c - 'a' + 26
            : c >= '0' && c <= '9' ? c - '0' + 52
            : c == '+'             ? 62
            : c == '/'             ? 63
                                   : -1;
    if (v < 0) continue;
    acc = (acc << 6) | v;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<std::uint8_t>(acc >> bits));
    }
  }
  return out;
}

float f32_at(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint32_t u = 0;
  for (int i = 0; i < 4; ++i) u |= static_cast<std::uint32_t>(b[at + i]) << (8 * i);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

study::ViewerEpisode episode(int steps) {
  study::ViewerEpisode e;
  e.group = "cpnc-moop";
  e.label = "run 1";
  e.maze = "m";
  for (int i = 0; i <= steps; ++i) {
    engine::StepRecord s;
    s.step = i;
    s.pose = {1.0 + i, 2.0, 0.25 * i};
    s.wheel_left = -0.5;
    s.wheel_right = 0.125;
    s.f1_term = 0.75;
    s.f2_term = 0.0625;
    s.controller_class = i == 0 ? -1 : 4;
    s.inputs[0] = 1.0;
    s.inputs[15] = 0.5;
    if (i == 2) s.touched = {3}, s.collided = false;
    if (i == 3) s.collided = true, s.reappeared = true;
    e.episode.trajectory.push_back(s);
  }
  e.episode.steps = steps;
  return e;
}

nlohmann::json data_json(const study::ViewerData& d) {
  const auto js = study::viewer_data_js(d);
  const std::string prefix = "window.EVONAV_DATA = ";
  EXPECT_EQ(js.compare(0, prefix.size(), prefix), 0);
  return nlohmann::json::parse(js.substr(prefix.size(), js.rfind('}') + 1 - prefix.size()));
}

}  // namespace

TEST(Viewer, MarkdownBecomesHeadingsTablesListsFiguresAndInlineMarks) {
  const std::string md =
      "# Report\n\nA *paper* with **bold**, `a|b` and a <tag> & [link](x.csv).\n\n## Setup\n\n"
      "| case | value |\n|---|---|\n| cpnc-moop | `p|q` |\n| ffnc | 2 |\n\n- one\n- two\n\n"
      "![a figure](figures/f.png)\n";
  const auto html = study::markdown_html(md);
  EXPECT_NE(html.find("<h1>Report</h1>"), std::string::npos) << html;
  EXPECT_NE(html.find("<h2>Setup</h2>"), std::string::npos);
  EXPECT_NE(html.find("<em>paper</em>"), std::string::npos);
  EXPECT_NE(html.find("<strong>bold</strong>"), std::string::npos);
  EXPECT_NE(html.find("<code>a|b</code>"), std::string::npos);
  EXPECT_NE(html.find("a &lt;tag&gt; &amp; <a href=\"x.csv\">link</a>"), std::string::npos);
  EXPECT_NE(html.find("<thead><tr><th>case</th><th>value</th></tr></thead>"), std::string::npos);
  EXPECT_NE(html.find("<tr><td>cpnc-moop</td><td><code>p|q</code></td></tr>"), std::string::npos);  // one cell
  EXPECT_NE(html.find("<ul>\n<li>one</li>\n<li>two</li>\n</ul>"), std::string::npos);
  EXPECT_NE(html.find("<figure><img src=\"figures/f.png\" alt=\"a figure\""), std::string::npos);
  EXPECT_NE(html.find("<figcaption>a figure</figcaption>"), std::string::npos);
}

TEST(Viewer, EachTrajectoryEntryIsOneLittleEndianRecordOf46Bytes) {
  study::ViewerData d;
  d.mazes["m"] = evonav::testing::arena(50, 40);
  study::add_episode(d, episode(3));
  const auto j = data_json(d);
  ASSERT_EQ(j["episodes"].size(), 1u);
  const auto& e = j["episodes"][0];
  EXPECT_EQ(e["n"], 4);
  EXPECT_EQ(e["touches"], nlohmann::json::parse("[[2, 3]]"));
  const auto b = unbase64(e["data"].get<std::string>());
  ASSERT_EQ(b.size(), 4u * 46);
  for (int k = 0; k < 4; ++k) {
    const std::size_t o = 46u * k;
    EXPECT_EQ(f32_at(b, o), 1.0f + k);
    EXPECT_EQ(f32_at(b, o + 4), 2.0f);
    EXPECT_EQ(f32_at(b, o + 8), 0.25f * k);
    EXPECT_EQ(f32_at(b, o + 12), -0.5f);
    EXPECT_EQ(f32_at(b, o + 16), 0.125f);
    EXPECT_EQ(f32_at(b, o + 20), 0.75f);
    EXPECT_EQ(f32_at(b, o + 24), 0.0625f);
    EXPECT_EQ(static_cast<std::int8_t>(b[o + 28]), k == 0 ? -1 : 4);
    EXPECT_EQ(b[o + 29], k == 3 ? 3 : 0);  // collided | reappeared
    EXPECT_EQ(b[o + 30], 255);             // input 0 at 1.0
    EXPECT_EQ(b[o + 45], 128);             // input 15 at 0.5, rounded
  }
  // The maze's walls include its border: 4 segments for an empty arena.
  EXPECT_EQ(j["mazes"]["m"]["segments"].size(), 4u);
  EXPECT_EQ(j["mazes"]["m"]["width"], 50.0);
}

TEST(Viewer, PageHoldsTheViewerOnlyWithEpisodesAndFetchesNothing) {
  const auto with = study::report_html("# R\n", "title <x>", 3, 2);
  EXPECT_NE(with.find("<title>title &lt;x&gt;</title>"), std::string::npos);
  EXPECT_NE(with.find("id=\"viewer-canvas\" width=\"720\" height=\"400\""), std::string::npos);
  EXPECT_NE(with.find("<script src=\"report-data.js\"></script>"), std::string::npos);
  EXPECT_NE(with.find("3 episodes; 2 more left out"), std::string::npos);
  EXPECT_EQ(with.find("http://"), std::string::npos);
  EXPECT_EQ(with.find("https://"), std::string::npos);
  EXPECT_EQ(with.find("@import"), std::string::npos);
  const auto without = study::report_html("# R\n", "t", 0);
  EXPECT_EQ(without.find("id=\"viewer-canvas\""), std::string::npos);
  EXPECT_EQ(without.find("report-data.js"), std::string::npos);
  EXPECT_NE(without.find("sortTable"), std::string::npos);  // tables still sort
}

TEST(Viewer, EpisodesPastTheSizeLimitAreCountedNotKept) {
  study::ViewerData d;
  const std::size_t per = 100'001;  // entries per episode
  auto big = episode(static_cast<int>(per) - 1);
  for (int i = 0; i < 4; ++i) study::add_episode(d, big);
  EXPECT_EQ(d.episodes.size(), study::kViewerMaxSteps / per);
  EXPECT_EQ(d.left_out, 4 - study::kViewerMaxSteps / per);
  study::add_episode(d, study::ViewerEpisode{});  // no trajectory: nothing to replay
  EXPECT_EQ(d.left_out, 5 - study::kViewerMaxSteps / per);
}

TEST(Viewer, WritesThePageAndItsDataAndRemovesStaleData) {
  const auto dir = ::testing::TempDir() + "evonav_viewer_page";
  fs::remove_all(dir);
  fs::create_directories(dir);
  study::ViewerData d;
  d.mazes["m"] = evonav::testing::arena(50, 40);
  study::add_episode(d, episode(5));
  study::add_episode(d, episode(2));
  const auto page = study::write_report_html(dir, "# R\n", "t", d);
  EXPECT_EQ(page, dir + "/report.html");
  ASSERT_TRUE(fs::exists(dir + "/report-data.js"));
  EXPECT_EQ(study::report_data_counts(dir), std::make_pair(std::size_t{2}, std::size_t{0}));
  study::write_report_html(dir, "# R\n", "t", {});
  EXPECT_FALSE(fs::exists(dir + "/report-data.js"));
  EXPECT_EQ(study::report_data_counts(dir), std::nullopt);
  std::ofstream(dir + "/report-data.js") << "alert(1);\n";
  EXPECT_NE(evonav::testing::input_error([&] { study::report_data_counts(dir); }).find("not a report-data.js"),
            std::string::npos);
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.path().string().find(".tmp") == std::string::npos;
  EXPECT_EQ(files, 2u);  // the page and the bad data file: no temporary left
}
