// `evonav compare`: two hand-made experiment folders and two hand-made test folders with known medians and a
// rank-sum computed by hand.
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "study/compare.hpp"

#include "test_util.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>

using namespace evonav;
namespace fs = std::filesystem;

namespace {

std::string fresh(const std::string& name) {
  const auto d = ::testing::TempDir() + "evonav_compare_" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// An experiment folder whose case cpnc-moop has runs with these final best_f2 values (best_f1 = 0.1 v, s = v / 2).
std::string experiment(const std::string& name, const std::vector<double>& f2) {
  const auto d = fresh(name);
  io::write_file_atomic(d + "/experiment.json", "{}\n");
  std::string runs = "stage,case,run,seed,dir\n";
  for (std::size_t i = 0; i < f2.size(); ++i) {
    const auto dir = fmt::format("runs/cpnc-moop/run-{:02}", i + 1);
    runs += fmt::format("training,cpnc-moop,{},{},{}\n", i + 1, i + 7, dir);
    fs::create_directories(fs::path(d) / dir);
    io::write_file_atomic(fmt::format("{}/{}/summary.csv", d, dir),
                          fmt::format("generation,best_f1,best_f2,s_measure\n1,0,0,0\n2,{},{},{}\n", 0.1 * f2[i],
                                      f2[i], f2[i] / 2));
  }
  io::write_file_atomic(d + "/runs.csv", runs);
  fs::create_directories(fs::path(d) / "tables");
  io::write_file_atomic(d + "/tables/suite.csv",
                        "case,maze,trials,reached,share,wilson_low,wilson_high\ncpnc-moop,mazes/testing.json,4,1,"
                        "0.25,0,1\n");
  return d;
}

// A test folder: controller g reaches in reached[g] of `trials` mazes.
std::string test_folder(const std::string& name, const std::string& case_name, const std::vector<int>& reached,
                        int trials) {
  const auto d = fresh(name);
  std::string csv = "genome,kind,case,run,seed,maze,start,end,steps\n";
  for (std::size_t g = 0; g < reached.size(); ++g) {
    for (int t = 0; t < trials; ++t) {
      csv += fmt::format("g{}.json,cpnc,{},run,1,m{}.json,\"0\",{},10\n", g, case_name, t,
                         t < reached[g] ? "reached" : "collision");
    }
  }
  io::write_file_atomic(d + "/trials.csv", csv);
  return d;
}

}  // namespace

TEST(Compare, ExperimentFoldersGiveTable1SideBySideWithTheRankSum) {
  // A: 1, 2, 3; B: 4, 5, 6. Every A below every B: U of A = 0, exact two-sided p = 2 / C(6, 3) = 0.1.
  const auto a = experiment("a", {1, 2, 3}), b = experiment("b", {4, 5, 6});
  const auto c = study::compare_folders(a, b);
  EXPECT_EQ(c.kind, "experiment");
  ASSERT_EQ(c.rows.size(), 3u);  // best_f1, best_f2, s_measure of cpnc-moop
  const auto& f2 = c.rows[1];
  EXPECT_EQ(f2.group, "cpnc-moop");
  EXPECT_EQ(f2.quantity, "best_f2");
  EXPECT_EQ(f2.a.n, 3);
  EXPECT_DOUBLE_EQ(f2.a.median, 2.0);
  EXPECT_DOUBLE_EQ(f2.a.q1, 1.5);
  EXPECT_DOUBLE_EQ(f2.b.median, 5.0);
  EXPECT_DOUBLE_EQ(f2.w, 0.0);
  EXPECT_NEAR(f2.p, 0.1, 1e-12);
  EXPECT_TRUE(f2.exact);
  EXPECT_DOUBLE_EQ(c.rows[2].a.median, 1.0);  // s_measure = v / 2
  ASSERT_EQ(c.reach.size(), 1u);
  EXPECT_EQ(c.reach[0].reached_a, 1);
  EXPECT_EQ(c.reach[0].trials_b, 4);
  const auto md = study::comparison_markdown(c);
  EXPECT_NE(md.find("| cpnc-moop | best_f2 | 2 [1.5, 2.5] (n=3) | 5 [4.5, 5.5] (n=3) | 0 | 0.1 (exact) |"),
            std::string::npos)
      << md;
  EXPECT_NE(study::comparison_csv(c).find("cpnc-moop,best_f2,3,2,1.5,2.5,3,5,4.5,5.5,0,0.1"), std::string::npos);
  // The statistic is named for what it is: A's values (1, 2, 3) beat none of B's (4, 5, 6), U = 0; the rank sum
  // would be 1 + 2 + 3 = 6.
  EXPECT_NE(md.find("| case | quantity | A | B | U | p |"), std::string::npos) << md;
  EXPECT_NE(md.find("U: the Mann-Whitney U of A"), std::string::npos) << md;
  EXPECT_EQ(study::comparison_csv(c).rfind("group,quantity,n_a,median_a,q1_a,q3_a,n_b,median_b,q1_b,q3_b,u,p,exact\n", 0),
            0u);
}

TEST(Compare, TestFoldersCompareEachControllersReachShare) {
  // A: shares 0.1, 0.2, 0.3, 0.4 (of 10 mazes); B: 0, 0, 0.1, 0.1, 0.5. Medians 0.25 and 0.1.
  const auto a = test_folder("ta", "cpnc-moop", {1, 2, 3, 4}, 10);
  const auto b = test_folder("tb", "ffnc-moop", {0, 0, 1, 1, 5}, 10);
  const auto c = study::compare_folders(a, b);
  EXPECT_EQ(c.kind, "test");
  ASSERT_EQ(c.rows.size(), 1u);  // one case each: paired
  EXPECT_EQ(c.rows[0].group, "cpnc-moop / ffnc-moop");
  EXPECT_DOUBLE_EQ(c.rows[0].a.median, 0.25);
  EXPECT_DOUBLE_EQ(c.rows[0].b.median, 0.1);
  // U of A by hand: pairs (a, b) with a > b count 1, ties 1/2: 0.1 beats 0, 0 and ties 0.1 twice: 3; 0.2, 0.3,
  // 0.4 beat 4 each: 12; total 15.
  EXPECT_DOUBLE_EQ(c.rows[0].w, 15.0);
  EXPECT_TRUE(c.rows[0].exact);  // small samples: exact, ties and all
  ASSERT_EQ(c.reach.size(), 1u);
  EXPECT_EQ(c.reach[0].reached_a, 10);
  EXPECT_EQ(c.reach[0].trials_a, 40);
  EXPECT_EQ(c.reach[0].reached_b, 7);
  const auto per = study::controller_reach(a + "/trials.csv");
  ASSERT_EQ(per.size(), 4u);
  EXPECT_DOUBLE_EQ(per[2].share(), 0.3);
}

TEST(Compare, HeavilyTiedSmallSamplesGetTheExactP) {
  // 3 controllers that each reach 5 of 10 mazes against 15 that reach none. Mid-ranks: the 15 zeros 8 each, the
  // three 17 each. Of the C(18, 3) = 816 ways to give A three places, only the top three give A's rank sum 51, so
  // the exact two-sided p is 2 / 816 = 0.00245. The normal approximation says 5.9e-05, 40 times smaller.
  const auto a = test_folder("heavy-a", "cpnc-moop", {5, 5, 5}, 10);
  const auto b = test_folder("heavy-b", "ffnc-moop", std::vector<int>(15, 0), 10);
  const auto c = study::compare_folders(a, b);
  ASSERT_EQ(c.rows.size(), 1u);
  EXPECT_TRUE(c.rows[0].exact);
  EXPECT_NEAR(c.rows[0].p, 2.0 / 816.0, 1e-15);
  const auto md = study::comparison_markdown(c);
  EXPECT_NE(md.find("| 45 | 0.002451 (exact) |"), std::string::npos) << md;  // U = 3 x 15
  EXPECT_NE(md.find("p: exact where both sides have at most 49 values"), std::string::npos) << md;
}

TEST(Compare, FoldersOfOtherKindsOrWithoutSharedCasesAreNamed) {
  const auto e = experiment("e", {1, 2}), t = test_folder("t", "cpnc-moop", {1}, 2);
  const auto empty = fresh("empty");
  EXPECT_NE(evonav::testing::input_error([&] { study::compare_folders(e, t); }).find("compare two of the same kind"),
            std::string::npos);
  EXPECT_NE(evonav::testing::input_error([&] { study::compare_folders(empty, t); })
                .find("neither an experiment folder (experiment.json and runs.csv) nor a test folder (trials.csv)"),
            std::string::npos);
  const auto two = fresh("two");  // two cases, none of them in t3
  io::write_file_atomic(two + "/trials.csv",
                        "genome,kind,case,run,seed,maze,start,end,steps\n"
                        "a.json,cpnc,cpnc-moop,run,1,m.json,\"0\",reached,3\n"
                        "b.json,ffnc,ffnc-moop,run,1,m.json,\"0\",collision,3\n");
  const auto t3 = test_folder("t3", "ffnc-soop-f2", {1}, 2);
  EXPECT_NE(evonav::testing::input_error([&] { study::compare_folders(two, t3); }).find("share no case to compare"),
            std::string::npos);
}

TEST(Compare, TheGeneralisationGapIsTheMeanOfTheValidatedMembers) {
  const auto d = fresh("gap");
  io::write_file_atomic(d + "/validation.csv",
                        "generation,member,train_f1,train_f2,f1,f2,reached\n"
                        "10,3,0.5,2.0,0.25,0.5,0\n10,4,0.3,1.0,0.15,0.25,0.5\n20,9,0.6,3.0,0.5,1.0,1\n");
  // Generation 10: means train_f1 0.4, f1 0.2, train_f2 1.5, f2 0.375, reached 0.25; gaps 0.2 and 1.125.
  EXPECT_EQ(study::generalisation_gap_csv(d),
            "generation,train_f1,validation_f1,train_f2,validation_f2,gap_f1,gap_f2,validation_reached\n"
            "10,0.4,0.2,1.5,0.375,0.2,1.125,0.25\n"
            "20,0.6,0.5,3,1,0.09999999999999998,2,1\n");
  EXPECT_NE(evonav::testing::input_error([&] { study::generalisation_gap_csv(fresh("nogap")); })
                .find("the run has no validation_mazes"),
            std::string::npos);
}
