// Training beyond one maze (evolution/training.hpp): maze samples and start poses computed by hand from the seed
// streams, mean and min over mazes, noise and several mazes at 1 and 2 threads, validation and champions, and the
// config's bad input.
#include "evolution/checkpoint.hpp"
#include "evolution/config_file.hpp"
#include "evolution/epochs.hpp"
#include "evolution/evaluate.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/procedure.hpp"
#include "evolution/run.hpp"
#include "evolution/training.hpp"
#include "io/csv.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/number.hpp"
#include "io/random.hpp"
#include "mazes/cspace.hpp"
#include "mazes/generate.hpp"
#include "mazes/maze_cache.hpp"
#include "mazes/maze_set.hpp"

#include "test_util.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <numbers>

using namespace evonav;
using namespace evonav::evolution;
using namespace evonav::mazes;
namespace fs = std::filesystem;
using evonav::testing::input_error;
using evonav::testing::slurp;
using nlohmann::json;

namespace {

std::string fresh_dir(const std::string& name) {
  const auto d = ::testing::TempDir() + "evonav_training_" + name;
  fs::remove_all(d);
  return d;
}

// Generated grid mazes written as files (seeds first..first+n-1), their paths in order.
std::vector<std::string> grid_files(const std::string& dir, int first, int n) {
  fs::create_directories(dir);
  std::vector<std::string> out;
  for (int s = first; s < first + n; ++s) {
    const auto path = (fs::path(dir) / fmt::format("grid-{}.json", s)).string();
    if (!fs::exists(path)) io::write_file_atomic(path, mazes::maze_text(mazes::generate_maze("grid", s).maze));
    out.push_back(path);
  }
  return out;
}

std::string maze_dir() { return ::testing::TempDir() + "evonav_training_mazes"; }

EvolutionConfig small(const std::string& controller = "ffnc") {
  EvolutionConfig c;
  c.controller = controller;
  c.population = 8;
  c.groups = 2;
  c.generations_phase1 = 2;
  c.generations_phase2 = 4;
  c.episode.max_steps = 60;
  c.maze_file = evonav::testing::source("mazes/training.json");
  c.maze = mazes::load_maze(c.maze_file);
  return c;
}

EvolutionConfig several(const std::string& controller = "ffnc") {
  auto c = small(controller);
  c.training_mazes = maze_list_of_files(grid_files(maze_dir(), 0, 5), c.robot.radius);
  c.maze = c.training_mazes.mazes.front();
  c.maze_file = c.training_mazes.sources.front();
  c.mazes_per_evaluation = 2;
  c.maze_schedule = MazeSchedule::rotate;
  c.maze_rotate_every = 2;
  c.start_poses = StartPoses::random;
  return c;
}

const std::vector<std::string> kRunFiles = {"config.json",     "generations.csv", "summary.csv",
                                            "population.json", "front.json",      "best_f1.json",
                                            "best_f2.json",    "checkpoint.json", "manifest.json"};

void expect_same_files(const std::string& a, const std::string& b, std::vector<std::string> files = kRunFiles) {
  for (const auto& f : files) {
    ASSERT_TRUE(fs::exists(fs::path(a) / f)) << f;
    EXPECT_EQ(slurp(fs::path(a) / f), slurp(fs::path(b) / f)) << f << " differs";
  }
}

void run_at(int threads, const std::string& dir, const EvolutionConfig& c) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  ASSERT_TRUE(start_run(dir, c));
}

}  // namespace

TEST(Training, SampleEpochsFollowTheSchedule) {
  EXPECT_EQ(sample_epoch(MazeSchedule::fixed, 10, 1), 0);
  EXPECT_EQ(sample_epoch(MazeSchedule::fixed, 10, 300), 0);
  EXPECT_EQ(sample_epoch(MazeSchedule::rotate, 10, 1), 0);
  EXPECT_EQ(sample_epoch(MazeSchedule::rotate, 10, 10), 0);
  EXPECT_EQ(sample_epoch(MazeSchedule::rotate, 10, 11), 1);
  EXPECT_EQ(sample_epoch(MazeSchedule::rotate, 10, 300), 29);
  EXPECT_EQ(sample_epoch(MazeSchedule::per_generation, 10, 1), 0);
  EXPECT_EQ(sample_epoch(MazeSchedule::per_generation, 10, 7), 6);
}

TEST(Training, TheScheduleIsTheConfigsMazesEpochsAndStarts) {
  // The paper's run is plain: one maze, its fixed starts, every generation in epoch 0.
  EvolutionConfig paper;
  paper.maze = mazes::load_maze(evonav::testing::source("mazes/training.json"));
  ASSERT_GT(paper.maze.starts.size(), 1u);
  const auto p = training_schedule(paper);
  EXPECT_TRUE(p.plain());
  EXPECT_EQ(p.maze, &paper.maze);  // a view of the config's mazes, not a copy
  EXPECT_EQ(p.slots, static_cast<int>(paper.maze.starts.size()));
  EXPECT_EQ(p.mazes_per_evaluation_or_all(), 1);
  EXPECT_EQ(p.training_set().size(), 1u);
  EXPECT_EQ(p.epoch_of(300), 0);
  // Five listed mazes, 2 an evaluation, rotated every 3 generations, random starts for 4 groups: not plain.
  EvolutionConfig c;
  c.training_mazes = maze_list_of_files(grid_files(maze_dir(), 0, 5), c.robot.radius);
  c.mazes_per_evaluation = 2;
  c.maze_schedule = MazeSchedule::rotate;
  c.maze_rotate_every = 3;
  c.start_poses = StartPoses::random;
  c.groups = 4;
  c.seed = 9;
  const auto t = training_schedule(c);
  EXPECT_FALSE(t.plain());
  EXPECT_EQ(t.training, &c.training_mazes.mazes);
  EXPECT_EQ(t.training_set().size(), 5u);
  EXPECT_EQ(t.mazes_per_evaluation_or_all(), 2);
  EXPECT_EQ(t.slots, 4);
  EXPECT_EQ(t.seed, 9u);
  EXPECT_EQ(t.epoch_of(3), 0);
  EXPECT_EQ(t.epoch_of(4), 1);
  EXPECT_EQ(t.radius, c.robot.radius);
  // Its epoch's sample is the partial shuffle of the run seed's stream, with a pose per slot of each maze.
  const auto e = epoch_sample(t, 1);
  EXPECT_EQ(e.mazes, maze_sample(MazeSchedule::rotate, 5, 2, 9, 1));
  ASSERT_EQ(e.poses.size(), 2u);
  EXPECT_EQ(e.poses[0].size(), 4u);
}

TEST(Training, MazeSamplesAreThePartialShuffleOfTheEpochsStream) {
  EXPECT_EQ(maze_sample(MazeSchedule::fixed, 20, 4, 1, 5), (std::vector<int>{0, 1, 2, 3}));
  for (const auto schedule : {MazeSchedule::rotate, MazeSchedule::per_generation}) {
    for (const int epoch : {0, 1, 7}) {
      // By hand: place i takes the index at i + below(20 - i) of the current order.
      io::Rng rng = io::stream(42, "mazes", static_cast<std::uint64_t>(epoch));
      std::vector<int> order(20);
      for (int i = 0; i < 20; ++i) order[i] = i;
      std::vector<int> expect;
      for (int i = 0; i < 4; ++i) {
        const int j = i + static_cast<int>(rng.below(20 - i));
        std::swap(order[i], order[j]);
        expect.push_back(order[i]);
      }
      const auto got = maze_sample(schedule, 20, 4, 42, epoch);
      EXPECT_EQ(got, expect);
      EXPECT_EQ(std::set<int>(got.begin(), got.end()).size(), 4u);  // distinct
    }
  }
  EXPECT_NE(maze_sample(MazeSchedule::rotate, 20, 4, 42, 0), maze_sample(MazeSchedule::rotate, 20, 4, 42, 1));
}

TEST(Training, RandomStartsAreFreeReachingAndDrawnInStreamOrder) {
  const auto maze = mazes::generate_maze("rooms", 3).maze;
  StartSampling how;
  how.poses = StartPoses::random;
  how.heading_min_deg = -90;
  how.heading_max_deg = 90;
  const auto poses = slot_poses(maze, 2, 4, how, 9, 3);
  ASSERT_EQ(poses.size(), 4u);
  // The first free, reaching candidates of stream ("starts", 3, 2), drawn (x, y, heading) in that order.
  io::Rng rng = io::stream(9, "starts", 3, 2);
  std::vector<mazes::Vec2> points;
  std::vector<double> headings;
  for (int d = 0; d < 16; ++d) {
    points.push_back(
        {rng.uniform(how.radius, maze.width - how.radius), rng.uniform(how.radius, maze.height - how.radius)});
    headings.push_back(rng.uniform(-90, 90) * std::numbers::pi / 180);
  }
  const auto ok = mazes::reachable_points(maze, points, {how.radius + 0.1, how.touch_radius});
  std::size_t k = 0;
  for (int d = 0; d < 16 && k < poses.size(); ++d) {
    if (!ok[d] || mazes::distance(points[d], maze.targets[0]) <= how.touch_radius) continue;
    EXPECT_EQ(poses[k].x, points[d].x);
    EXPECT_EQ(poses[k].y, points[d].y);
    EXPECT_EQ(poses[k].heading, headings[d]);
    ++k;
  }
  ASSERT_EQ(k, poses.size()) << "the first 16 draws hold the 4 poses";
  for (const auto& p : poses) {
    EXPECT_GE(p.heading, -std::numbers::pi / 2);
    EXPECT_LT(p.heading, std::numbers::pi / 2);
    mazes::Maze one = maze;
    one.starts = {{{p.x, p.y}, p.heading}};
    EXPECT_TRUE(mazes::check_maze(one).reachable());  // the exact check agrees
  }
  // A maze whose target sits in a closed 4 cm square (narrower than the robot) has no reachable start.
  mazes::Maze sealed = evonav::testing::arena(
      100, 100, {{{88, 48}, {92, 48}}, {{92, 48}, {92, 52}}, {{92, 52}, {88, 52}}, {{88, 52}, {88, 48}}}, {{90, 50}});
  EXPECT_THROW(slot_poses(sealed, 0, 1, how, 1, 0), std::runtime_error);
}

TEST(Training, JitteredStartsStayNearTheFixedOnes) {
  const auto maze = mazes::load_maze(evonav::testing::source("mazes/training.json"));
  StartSampling how;
  how.jitter_cm = 2.0;
  how.jitter_deg = 10.0;
  const auto poses = slot_poses(maze, 0, 4, how, 1, 0);
  ASSERT_EQ(poses.size(), 4u);
  for (int s = 0; s < 4; ++s) {
    const auto& base = maze.starts[s];
    EXPECT_LE(mazes::distance({poses[s].x, poses[s].y}, base.position), 2.0 + 1e-12);
    EXPECT_LE(std::abs(poses[s].heading - base.heading), 10.0 * std::numbers::pi / 180 + 1e-12);
    EXPECT_NE(poses[s].x, base.position.x);
  }
  StartSampling none;
  const auto same = slot_poses(maze, 0, 4, none, 1, 0);
  for (int s = 0; s < 4; ++s) EXPECT_EQ(same[s].x, maze.starts[s].position.x);
}

TEST(Training, MeanAndMinOverMazesByHand) {
  const auto files = grid_files(maze_dir(), 0, 2);
  std::vector<mazes::Maze> ms = {mazes::load_maze(files[0]), mazes::load_maze(files[1])};
  const auto& kind = controllers::KindRegistry::instance().get("cpnc");
  controllers::ControllerParams params;
  io::Rng rng(3);
  std::vector<double> genes;
  for (const auto& b : kind.initial_bounds(params)) genes.push_back(rng.uniform(b.lo, b.hi));
  engine::EpisodeOptions o;
  o.max_steps = 80;
  const auto pose = [&](int m) { return start_pose(ms[m], 0); };
  // Each maze alone: its own value.
  double f1[2], f2[2];
  for (int m = 0; m < 2; ++m) {
    Evaluator one(ms[m], {}, o);
    EvalRequest r{genes, {0}, 0};
    const auto e = one.evaluate(kind, params, r);
    f1[m] = e.f1;
    f2[m] = e.f2;
  }
  ASSERT_NE(f2[0], f2[1]);
  for (const auto how : {Aggregate::mean, Aggregate::min}) {
    Evaluator both(ms, {}, o, how);
    EvalRequest r;
    r.genes = genes;
    r.episodes = {{0, 0, pose(0)}, {1, 0, pose(1)}};
    const auto e = both.evaluate(kind, params, r);
    if (how == Aggregate::mean) {
      EXPECT_EQ(e.f1, (f1[0] + f1[1]) / 2);
      EXPECT_EQ(e.f2, (f2[0] + f2[1]) / 2);
    } else {
      EXPECT_EQ(e.f1, std::min(f1[0], f1[1]));
      EXPECT_EQ(e.f2, std::min(f2[0], f2[1]));
    }
  }
  // One maze given as episodes is the one-maze evaluation, bit for bit.
  Evaluator both(ms, {}, o, Aggregate::mean);
  EvalRequest r;
  r.genes = genes;
  r.episodes = {{1, 0, pose(1)}};
  EXPECT_EQ(both.evaluate(kind, params, r).f2, f2[1]);
}

TEST(Training, SeveralMazesRandomStartsAndNoiseGiveTheSameBytesAtOneAndTwoThreads) {
  for (const auto& controller : {"ffnc", "cpnc"}) {
    auto c = several(controller);
    c.robot.ir_noise_sd = c.robot.target_noise_sd = 0.02;
    c.robot.wheel_noise_sd = 0.05;
    c.robot.ir_dropout = 0.01;
    const auto one = fresh_dir(std::string("t1") + controller), two = fresh_dir(std::string("t2") + controller);
    run_at(1, one, c);
    run_at(2, two, c);
    expect_same_files(one, two);
  }
}

TEST(Training, ANewEpochEvaluatesTheMembersAgain) {
  // Rotating every 2 generations: generations 3 and 5 start epochs, so their members are scored again (A19-like rows).
  const auto c = several();
  const auto d = fresh_dir("epochs");
  ASSERT_TRUE(start_run(d, c));
  const auto rows = io::read_csv((fs::path(d) / "generations.csv").string());
  std::map<int, int> per_generation;
  for (std::size_t i = 0; i < rows.rows(); ++i) ++per_generation[std::stoi(rows.cell(i, 0))];
  EXPECT_EQ(per_generation[1], 8 + 8);  // the random population and its offspring
  EXPECT_EQ(per_generation[2], 8);
  EXPECT_EQ(per_generation[3], 8 + 8);
  EXPECT_EQ(per_generation[4], 8);
  EXPECT_EQ(per_generation[5], 8 + 8);
}

TEST(Training, StopAndResumeWithSeveralMazesEndsByteIdentical) {
  auto c = several();
  c.robot.wheel_noise_sd = 0.05;
  c.validation_mazes = maze_list_of_files(grid_files(maze_dir(), 100, 3), c.robot.radius);
  c.validation_every = 2;
  c.champion = Champion::validation;
  const auto whole = fresh_dir("whole"), parts = fresh_dir("parts");
  ASSERT_TRUE(start_run(whole, c));
  int seen = 0;
  RunHooks stop;
  stop.checkpoint_seconds = 0;
  stop.on_generation = [&](const Evolution&, const Summary&) { ++seen; };
  stop.should_stop = [&] { return seen == 3; };
  EXPECT_FALSE(start_run(parts, c, stop));
  EXPECT_TRUE(resume_run(parts));
  auto files = kRunFiles;
  files.push_back("validation.csv");
  expect_same_files(whole, parts, files);
}

TEST(Training, ValidationCsvAndTheValidationChampion) {
  for (const auto mode : {Mode::moop, Mode::soop_f2}) {
    auto c = several();
    c.mode = mode;
    c.validation_mazes = maze_list_of_files(grid_files(maze_dir(), 100, 3), c.robot.radius);
    c.validation_every = 2;
    c.champion = Champion::validation;
    const auto d = fresh_dir(std::string("validation_") + to_string(mode));
    ASSERT_TRUE(start_run(d, c));
    const auto csv = io::read_csv((fs::path(d) / "validation.csv").string());
    EXPECT_EQ(csv.header(),
              (std::vector<std::string>{"generation", "member", "train_f1", "train_f2", "f1", "f2", "reached"}));
    std::set<int> generations;
    double best = -1;
    std::string best_member;
    for (std::size_t i = 0; i < csv.rows(); ++i) {
      generations.insert(std::stoi(csv.cell(i, 0)));
      if (csv.number(i, 5) > best) {
        best = csv.number(i, 5);
        best_member = csv.cell(i, 1);
      }
    }
    EXPECT_EQ(generations, (std::set<int>{2, 4, 6}));      // every 2 generations, and the last
    if (mode == Mode::soop_f2) EXPECT_EQ(csv.rows(), 3u);  // the best member at each
    // best_f2.json is the member with the best validation F2; its validation F2 replays from the genome.
    const auto g = load_genome((fs::path(d) / "best_f2.json").string());
    const auto state = state_from_json(io::read_json_file((fs::path(d) / "checkpoint.json").string()), "checkpoint");
    const auto& champion = *std::max_element(state.champions.begin(), state.champions.end(),
                                             [](const Validated& a, const Validated& b) { return a.f2 < b.f2; });
    EXPECT_EQ(std::to_string(champion.member.id), best_member);
    EXPECT_EQ(g.genes, champion.member.genes);
    EXPECT_EQ(g.origin->generation, champion.generation);
    Evaluator v(c.validation_mazes.mazes, c.robot, c.episode_options(), Aggregate::mean);
    EvalRequest r;
    r.genes = g.genes;
    for (int m = 0; m < 3; ++m) r.episodes.push_back({m, 0, start_pose(c.validation_mazes.mazes[m], 0)});
    EXPECT_EQ(io::number(v.evaluate(g.kind_ref(), g.params, r).f2), io::number(best));
  }
}

TEST(Training, ASoopRunOnProgressRecordsTheObjectiveItsChampionIsChosenBy) {
  auto c = several();
  c.mode = Mode::soop;
  c.episode.objectives = {"progress"};
  c.validation_mazes = maze_list_of_files(grid_files(maze_dir(), 100, 3), c.robot.radius);
  c.validation_every = 2;
  c.champion = Champion::validation;
  const auto d = fresh_dir("validation_progress");
  ASSERT_TRUE(start_run(d, c));
  const auto csv = io::read_csv((fs::path(d) / "validation.csv").string());
  EXPECT_EQ(csv.header(), (std::vector<std::string>{"generation", "member", "train_f1", "train_f2", "f1", "f2",
                                                    "reached", "train_progress", "progress"}));
  // The champion is the row of the best validation progress, and its file says which of its values are which.
  double best = -1e300;
  std::string best_member;
  for (std::size_t i = 0; i < csv.rows(); ++i) {
    if (csv.number(i, csv.column("progress")) > best) {
      best = csv.number(i, csv.column("progress"));
      best_member = csv.cell(i, 1);
    }
  }
  const auto j = io::read_json_file((fs::path(d) / "best_progress.json").string());
  EXPECT_EQ(j["objectives_scored_on"], "training");
  EXPECT_EQ(io::number(j["validation_objectives"]["progress"].get<double>()), io::number(best));
  const auto g = load_genome((fs::path(d) / "best_progress.json").string());
  ASSERT_TRUE(g.validation.has_value());
  EXPECT_EQ(g.validation->extra.at("progress"), j["validation_objectives"]["progress"].get<double>());
  const auto state = state_from_json(io::read_json_file((fs::path(d) / "checkpoint.json").string()), "checkpoint");
  ASSERT_EQ(state.champions.size(), 1u);
  EXPECT_EQ(std::to_string(state.champions.front().member.id), best_member);
  // A resumed run gives the same validation rows (they travel in the checkpoint with their objectives).
  const auto d2 = fresh_dir("validation_progress_resumed");
  RunHooks stop_at_3;
  stop_at_3.checkpoint_seconds = 0;
  stop_at_3.should_stop = [n = 0]() mutable { return ++n >= 3; };
  ASSERT_FALSE(start_run(d2, c, stop_at_3));
  ASSERT_TRUE(resume_run(d2));
  expect_same_files(d, d2, {"validation.csv", "best_progress.json", "checkpoint.json"});
}

TEST(Training, EarlyStopEndsTheRunAfterPatienceValidationsWithoutABetterChampion) {
  auto c = several();
  c.mode = Mode::soop_f2;
  c.generations_phase2 = 40;
  c.validation_mazes = maze_list_of_files(grid_files(maze_dir(), 100, 3), c.robot.radius);
  c.validation_every = 1;
  c.early_stop_patience = 2;
  const auto d = fresh_dir("early");
  ASSERT_TRUE(start_run(d, c));
  const auto csv = io::read_csv((fs::path(d) / "validation.csv").string());
  // By hand from the rows: the run ends at the first validation that makes two in a row without a new best.
  double best = -1;
  int since = 0, end = 0;
  for (std::size_t i = 0; i < csv.rows(); ++i) {
    const double f2 = csv.number(i, 5);
    since = f2 > best ? 0 : since + 1;
    best = std::max(best, f2);
    end = std::stoi(csv.cell(i, 0));
    if (since >= 2) break;
  }
  ASSERT_LT(end, c.generations()) << "the run should stop early";
  const auto summary = io::read_csv((fs::path(d) / "summary.csv").string());
  EXPECT_EQ(static_cast<int>(summary.rows()), end);
  EXPECT_EQ(std::stoi(csv.cell(csv.rows() - 1, 0)), end);
  EXPECT_TRUE(run_complete(d));
}

TEST(Training, ConfigRecordsEveryMazeWithItsHashAndOneMazeKeepsItsBytes) {
  const auto files = grid_files(maze_dir(), 0, 3);
  const json j = {
      {"training_mazes", files}, {"mazes_per_evaluation", 2}, {"maze_schedule", "rotate"}, {"start_poses", "random"}};
  const auto c = config_from_json(j, "c.json");
  ASSERT_EQ(c.training_mazes.size(), 3u);
  EXPECT_EQ(c.maze_file, files[0]);
  const auto out = to_json(c);
  ASSERT_EQ(out["training_mazes"]["mazes"].size(), 3u);
  EXPECT_EQ(out["training_mazes"]["mazes"][1]["path"], files[1]);
  EXPECT_EQ(out["training_mazes"]["mazes"][1]["sha256"].get<std::string>().size(), 64u);
  EXPECT_EQ(out["maze_rotate_every"], 10);
  EXPECT_EQ(config_hash(config_from_json(out, "config.json")), config_hash(c));  // reads back as itself
  // One maze: none of the new fields, so the paper's config keeps its hash.
  const auto plain = to_json(EvolutionConfig{});
  for (const char* k : {"training_mazes", "mazes_per_evaluation", "maze_schedule", "aggregate", "start_poses",
                        "validation_mazes", "champion"}) {
    EXPECT_FALSE(plain.contains(k)) << k;
  }
  // A maze whose bytes changed since the run recorded it is named.
  auto edited = out;
  edited["training_mazes"]["mazes"][1]["sha256"] = std::string(64, '0');
  EXPECT_NE(input_error([&] { config_from_json(edited, "config.json"); }).find("has changed since the run recorded it"),
            std::string::npos);
}

TEST(Training, BadTrainingInputIsNamed) {
  const auto files = grid_files(maze_dir(), 0, 3);
  const auto message = [](const json& j) { return input_error([&] { config_from_json(j, "c.json"); }); };
  // An empty list stands for none (as `config defaults` prints it); an empty object or a wrong type is refused.
  EXPECT_TRUE(config_from_json({{"training_mazes", json::array()}, {"maze_file", files.front()}}, "c.json")
                  .training_mazes.empty());
  EXPECT_NE(message({{"training_mazes", 3}}).find("c.json: training_mazes: expected"), std::string::npos);
  EXPECT_NE(message({{"training_mazes", files}, {"mazes_per_evaluation", 4}})
                .find("mazes_per_evaluation: 4 is out of range (allowed: 0 for all, or 1 to the 3 training mazes)"),
            std::string::npos);
  EXPECT_NE(
      message({{"training_mazes", files}, {"maze_schedule", "weekly"}}).find("maze_schedule: 'weekly' is unknown"),
      std::string::npos);
  EXPECT_NE(message({{"training_mazes", {"no/such.json"}}}).find("no/such.json"), std::string::npos);
  EXPECT_NE(message({{"robot", {{"ir_noise_sd", -0.1}}}}).find("ir_noise_sd: -0.1 is out of range"), std::string::npos);
  // A validation maze with the layout of a training maze is refused, naming both.
  const auto overlap = message({{"training_mazes", files}, {"validation_mazes", {files[2]}}});
  EXPECT_NE(overlap.find("validation maze " + files[2] + " has the layout of training maze 2"), std::string::npos)
      << overlap;
  const auto champion = message({{"training_mazes", files}, {"champion", "validation"}});
  EXPECT_NE(champion.find("champion: 'validation' needs validation_mazes"), std::string::npos) << champion;
  const auto learning = message({{"training_mazes", files}, {"maze_learning", "forget"}});
  EXPECT_NE(learning.find("maze_learning: 'forget' is unknown (allowed: reset, reset_mean, carry, learn_first)"),
            std::string::npos)
      << learning;
  const auto groups = message({{"training_mazes", files}, {"groups_by", "maze"}, {"mazes_per_evaluation", 3}});
  EXPECT_NE(groups.find("groups_by: 'maze' needs algorithm nsga2, starts 'inherit' and as many start slots as mazes "
                        "per evaluation, at least 2 (this run: algorithm nsga2, starts inherit, 1 slot, 3 mazes)"),
            std::string::npos)
      << groups;
}

TEST(Training, ConfigDefaultsListEveryFieldAndReadBackToTheSameHash) {
  EvolutionConfig defaults;
  defaults.maze = mazes::load_maze(evonav::testing::source("mazes/training.json"));  // embedded, as in config.json
  const auto every = to_json_with_every_field(defaults);
  for (const char* k :
       {"training_mazes", "mazes_per_evaluation", "maze_schedule", "maze_rotate_every", "aggregate", "start_poses",
        "start_heading_min_deg", "start_heading_max_deg", "start_jitter_cm", "start_jitter_deg", "validation_mazes",
        "validation_every", "champion", "early_stop_patience", "objectives", "f1_speed", "initial"}) {
    EXPECT_TRUE(every.contains(k)) << k;
  }
  EXPECT_EQ(config_hash(config_from_json(every, "defaults.json")), config_hash(defaults));
}

TEST(Training, SettingsThatCannotApplyAreNamed) {
  EvolutionConfig c;
  EXPECT_TRUE(inapplicable_settings(c).empty());
  c.maze_schedule = MazeSchedule::rotate;
  c.champion = Champion::validation;
  const auto w = inapplicable_settings(c);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0], "maze_schedule=rotate has no effect: the run trains on one maze (give training_mazes)");
  EXPECT_EQ(w[1], "champion=validation has no effect: the run has no validation_mazes");
  // A search setting names the algorithms that read it; under one of them it is no warning.
  EvolutionConfig s;
  s.search.set("map_elites_cells", 8);
  s.search.set("es_initial_sigma", 0.5);
  const auto ws = inapplicable_settings(s);
  ASSERT_EQ(ws.size(), 2u);
  EXPECT_EQ(ws[0], "es_initial_sigma has no effect: it counts only with algorithm cmaes or xnes (this run: nsga2)");
  EXPECT_EQ(ws[1], "map_elites_cells has no effect: it counts only with algorithm map_elites (this run: nsga2)");
  s.algorithm = "cmaes";
  EXPECT_EQ(inapplicable_settings(s).size(), 1u);
  // A maze-learning rule means nothing to a kind without lifetime learning.
  EvolutionConfig f;
  f.controller = "ffnc";
  f.maze_learning = MazeLearning::carry;
  const auto wf = inapplicable_settings(f);
  ASSERT_EQ(wf.size(), 1u);
  EXPECT_EQ(wf[0], "maze_learning=carry has no effect: the controller kind ffnc has no lifetime learning");
  f.controller = "cpnc";
  EXPECT_TRUE(inapplicable_settings(f).empty());
  // A setting of a group is named alone, not with the group's others.
  EvolutionConfig e;
  e.search.set("es_learning_rate", 0.05);
  e.start_jitter_deg = 3.0;
  e.start_poses = StartPoses::random;
  const auto we = inapplicable_settings(e);
  ASSERT_EQ(we.size(), 2u);
  EXPECT_EQ(we[0], "start_jitter_deg has no effect: start_poses=random draws every pose anew");
  EXPECT_EQ(we[1], "es_learning_rate has no effect: it counts only with algorithm openai_es (this run: nsga2)");
  e.search.set("novelty_k", 5);
  e.search.set_flag("novelty_fitness", true);
  EXPECT_EQ(inapplicable_settings(e).back(),
            "novelty_k, novelty_fitness have no effect: each counts only with algorithm novelty (this run: nsga2)");
}

TEST(Training, ScoredEpisodesAreTheSampleEpochsMazesAndDrawnPoses) {
  EvolutionConfig c;
  c.training_mazes = maze_list_of_files(grid_files(maze_dir(), 0, 3), c.robot.radius);
  c.mazes_per_evaluation = 2;
  c.maze_schedule = MazeSchedule::per_generation;
  c.start_poses = StartPoses::random;
  c.groups = 3;
  for (const int generation : {1, 7}) {
    const auto mazes = maze_sample(c.maze_schedule, 3, 2, c.seed, generation - 1);
    const auto all = scored_episodes(training_schedule(c), generation, -1);
    ASSERT_EQ(all.size(), 2u * 3u);
    const auto own = scored_episodes(training_schedule(c), generation, 4);  // slot 4 mod 3 slots
    ASSERT_EQ(own.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
      const int m = mazes[k];
      const auto poses = slot_poses(c.training_mazes.mazes[static_cast<std::size_t>(m)], m, 3, c.start_sampling(),
                                    c.seed, generation - 1);
      EXPECT_EQ(own[k].maze, m);
      EXPECT_EQ(own[k].slot, 1);
      EXPECT_EQ(own[k].pose.x, poses[1].x);
      EXPECT_EQ(own[k].pose.heading, poses[1].heading);
      for (int s = 0; s < 3; ++s) EXPECT_EQ(all[k * 3 + static_cast<std::size_t>(s)].pose.y, poses[s].y);
    }
  }
  // A one-maze run from fixed starts: its maze's starts.
  EvolutionConfig paper;
  paper.maze = mazes::load_maze(evonav::testing::source("mazes/training.json"));
  const auto plain = scored_episodes(training_schedule(paper), 300, -1);
  ASSERT_EQ(plain.size(), paper.maze.starts.size());
  EXPECT_EQ(plain[2].pose.x, start_pose(paper.maze, 2).x);
}

namespace {

// A fresh run's config from JSON: grid mazes of seeds 500..899, K of them a generation.
EvolutionConfig fresh_config(int k, const json& extra = json::object()) {
  json j = {{"controller", "ffnc"},
            {"population", 8},
            {"groups", 2},
            {"generations_phase1", 2},
            {"generations_phase2", 3},
            {"max_steps", 60},
            {"maze_schedule", "fresh"},
            {"mazes_per_evaluation", k},
            {"fresh_mazes", {{"family", "grid"}, {"seeds", {500, 899}}}}};
  j.update(extra);
  return config_from_json(j, "fresh.json");
}

}  // namespace

TEST(Training, TheFreshSampleMadeInBatchesIsTheDrawByDrawOne) {
  // The sampler makes its candidates a batch at a time, in parallel; the reference here draws one at a time, as the
  // stream's order says, and stops at the k-th taken. Over two sources, with exclusions and a `keep` that refuses some,
  // at 1 and at 2 threads.
  auto c = fresh_config(5);
  c.fresh_mazes.push_back(c.fresh_mazes.front());
  c.fresh_mazes.back().family = "rooms";
  c.fresh_mazes.back().params = mazes::resolve_params(mazes::maze_family("rooms"), {});
  c.fresh_mazes.back().lo = 7000;
  c.fresh_mazes.back().hi = 7030;
  const auto reference = [&](int k, int epoch, const std::set<std::string>& excluded, const auto& keep) {
    std::uint64_t total = 0;
    for (const auto& s : c.fresh_mazes) total += s.hi - s.lo + 1;
    io::Rng rng = io::stream(c.seed, "fresh", static_cast<std::uint64_t>(epoch));
    std::set<std::pair<std::size_t, std::uint64_t>> taken;
    std::vector<std::string> out;
    while (static_cast<int>(out.size()) < k) {
      std::uint64_t i = rng.below(total);
      std::size_t src = 0;
      while (i > c.fresh_mazes[src].hi - c.fresh_mazes[src].lo) {
        i -= c.fresh_mazes[src].hi - c.fresh_mazes[src].lo + 1;
        ++src;
      }
      const auto& f = c.fresh_mazes[src];
      if (!taken.insert({src, f.lo + i}).second) continue;
      const auto m = mazes::generate_maze(f.family, f.lo + i, f.params, c.robot.radius).maze;
      if (excluded.count(mazes::geometry_hash(m)) || !keep(m)) continue;
      out.push_back(mazes::maze_text(m));
    }
    return out;
  };
  const auto odd_walls = [](const mazes::Maze& m) { return m.segments.size() % 2 == 1; };
  for (const int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    for (const int epoch : {0, 3}) {
      SCOPED_TRACE(fmt::format("{} threads, epoch {}", threads, epoch));
      const auto first = fresh_sample(c.fresh_mazes, 5, c.seed, epoch, {}, c.robot.radius);
      const std::set<std::string> excluded = {mazes::geometry_hash(first[1]), mazes::geometry_hash(first[3])};
      const auto got = fresh_sample(c.fresh_mazes, 5, c.seed, epoch, excluded, c.robot.radius, odd_walls);
      const auto want = reference(5, epoch, excluded, odd_walls);
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(mazes::maze_text(got[i]), want[i]) << i;
    }
  }
}

TEST(Training, FreshMazesAreANewSampleEachGenerationFromTheRunSeed) {
  const auto c = fresh_config(3);
  EXPECT_EQ(c.maze.name, "grid-500");  // the first seed's maze stands for the run's maze
  const auto a = fresh_sample(c.fresh_mazes, 3, c.seed, 0, {}, c.robot.radius);
  const auto again = fresh_sample(c.fresh_mazes, 3, c.seed, 0, {}, c.robot.radius);
  const auto next = fresh_sample(c.fresh_mazes, 3, c.seed, 1, {}, c.robot.radius);
  ASSERT_EQ(a.size(), 3u);
  std::set<std::string> names;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(a[i].name, again[i].name);
    EXPECT_EQ(mazes::maze_text(a[i]), mazes::maze_text(again[i]));
    names.insert(a[i].name);
    const auto seed = a[i].generator->seed;
    EXPECT_GE(seed, 500u);
    EXPECT_LE(seed, 899u);
  }
  EXPECT_EQ(names.size(), 3u);  // distinct within an epoch
  EXPECT_NE(a[0].name + a[1].name + a[2].name, next[0].name + next[1].name + next[2].name);
  // A drawn maze whose walls are excluded is never trained on: the next draw takes its place.
  const std::set<std::string> excluded = {mazes::geometry_hash(a[0])};
  const auto kept = fresh_sample(c.fresh_mazes, 3, c.seed, 0, excluded, c.robot.radius);
  for (const auto& m : kept) EXPECT_NE(m.name, a[0].name);
  EXPECT_EQ(kept[0].name, a[1].name);
  // An epoch of the schedule is that sample, once the schedule is prepared (its exclusions made); not before.
  EXPECT_THROW(epoch_sample(training_schedule(c), 0), std::logic_error);
  const auto schedule = prepare_fresh(training_schedule(c));
  ASSERT_TRUE(schedule.excluded);
  const auto epoch = epoch_sample(schedule, 0);
  ASSERT_EQ(epoch.made.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {  // without a curriculum, the episodes take the mazes without their measures
    EXPECT_FALSE(epoch.made[i].measures) << i;
    auto walls = a[i];
    walls.measures.reset();
    EXPECT_EQ(mazes::maze_text(epoch.made[i]), mazes::maze_text(walls)) << i;
  }
  // The run evaluates each generation in its epoch's mazes: the same bytes at 1 and 2 threads, and a round trip of
  // its config keeps the hash.
  EXPECT_EQ(config_hash(config_from_json(to_json(c), "again.json")), config_hash(c));
  const auto one = fresh_dir("fresh-1"), two = fresh_dir("fresh-2");
  {
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 1);
    ASSERT_TRUE(start_run(one, c));
  }
  ASSERT_TRUE(start_run(two, c));
  for (const char* f : {"generations.csv", "summary.csv", "population.json", "best_f2.json"})
    EXPECT_EQ(slurp(one + "/" + f), slurp(two + "/" + f)) << f;
  // Every member is evaluated again each generation (a new epoch): 8 + 8 at generation 1, then 16 a generation.
  const auto summary = io::read_csv(one + "/summary.csv");
  EXPECT_EQ(summary.cell(4, summary.column("evaluations")), std::to_string(16 * 5));
}

TEST(Training, AFreshRunIsTheSameWithAColdAWarmAndADamagedMazeCache) {
  // The mazes come from the cache of made mazes, else are made: a run with an empty cache, one with every maze kept
  // (memory and disk), one with the memory emptied and every file damaged, and one with no cache at all.
  const auto c = fresh_config(3);
  const auto cache = fresh_dir("fresh-cache");
  const auto run = [&](const std::string& name, const std::string& cache_dir, bool keep_memory) {
    if (!keep_memory) mazes::set_maze_cache(cache_dir, {});
    const auto d = fresh_dir(name);
    EXPECT_TRUE(start_run(d, c));
    std::string all;
    for (const char* f : {"generations.csv", "summary.csv", "population.json", "best_f2.json"})
      all += slurp(d + "/" + f);
    return all;
  };
  const auto cold = run("fresh-cold", cache, false);
  const auto made = mazes::maze_cache_counts().made;
  EXPECT_GT(made, 0);
  EXPECT_EQ(run("fresh-warm-memory", cache, true), cold);
  EXPECT_EQ(mazes::maze_cache_counts().made, made);  // nothing made again
  EXPECT_EQ(run("fresh-warm-disk", cache, false), cold);
  EXPECT_EQ(mazes::maze_cache_counts().made, 0);
  EXPECT_GT(mazes::maze_cache_counts().disk_hits, 0);
  int damaged = 0;
  for (const auto& e : fs::recursive_directory_iterator(cache)) {
    if (e.path().extension() != ".maze") continue;
    auto text = slurp(e.path().string());
    text[text.size() / 2] ^= 1;
    io::write_file_atomic(e.path().string(), text, io::Durability::no_fsync);
    ++damaged;
  }
  EXPECT_GT(damaged, 0);
  EXPECT_EQ(run("fresh-damaged", cache, false), cold);
  EXPECT_EQ(mazes::maze_cache_counts().damaged, damaged);
  EXPECT_EQ(run("fresh-no-cache", "", false), cold);
  mazes::set_maze_cache(mazes::cache_dir().empty() ? "" : mazes::cache_dir() + "/mazes", {});
}

TEST(Training, AFreshRangeThatGivesAnExcludedMazeIsRefused) {
  const auto dir = fresh_dir("fresh-exclude");
  fs::create_directories(dir);
  io::write_file_atomic(dir + "/s.json", R"({"name": "s", "parts": [{"family": "grid",
    "splits": {"train": [0, 1], "validation": [700, 701], "test": [880, 882]}}]})");
  const auto e1 = input_error([&] {
    Evolution evo(fresh_config(
        2, {{"fresh_mazes", {{"family", "grid"}, {"seeds", {500, 899}}, {"exclude", {dir + "/s.json:test"}}}}}));
  });
  EXPECT_NE(e1.find("fresh_mazes[0]: seeds 500..899 of grid give " + dir + "/s.json:test's maze 'grid-880' (seed 880)"),
            std::string::npos)
      << e1;
  const auto e2 = input_error([&] {
    Evolution evo(fresh_config(2, {{"validation_mazes", dir + "/s.json:validation"}}));
  });
  EXPECT_NE(e2.find("give validation_mazes's maze 'grid-700'"), std::string::npos) << e2;
  // Seeds clear of both are allowed; other params give other mazes, so the same seeds are allowed there too.
  Evolution fine(fresh_config(
      2, {{"fresh_mazes", {{"family", "grid"}, {"seeds", {1000, 1999}}, {"exclude", {dir + "/s.json:test"}}}},
          {"validation_mazes", dir + "/s.json:validation"}}));
  Evolution other(fresh_config(2, {{"fresh_mazes",
                                    {{"family", "grid"},
                                     {"params", {{"cell", 15}}},
                                     {"seeds", {500, 899}},
                                     {"exclude", {dir + "/s.json:test"}}}}}));
  // Hostile settings.
  const auto message = [](const json& j) { return input_error([&] { fresh_config(2, j); }); };
  EXPECT_NE(message({{"mazes_per_evaluation", 0}}).find("mazes_per_evaluation: 0 is out of range (fresh mazes"),
            std::string::npos);
  EXPECT_NE(message({{"maze_schedule", "fixed"}}).find("'fresh' goes with fresh_mazes"), std::string::npos);
  EXPECT_NE(message({{"fresh_mazes", {{"family", "grid"}, {"seeds", {9, 3}}}}}).find("fresh_mazes.seeds: expected"),
            std::string::npos);
  EXPECT_NE(message({{"fresh_mazes", {{"family", "gird"}, {"seeds", {0, 3}}}}}).find("fresh_mazes.family"),
            std::string::npos);
  EXPECT_NE(message({{"fresh_mazes", {{"seeds", {0, 3}}}}}).find("a fresh source needs a generator family"),
            std::string::npos);
}

TEST(Training, RandomStartsKeepTheirLeastPathFromEveryTarget) {
  // The paper's training maze, 13 targets: without a minimum some drawn poses lie a few cm of path from a target.
  auto how = small().start_sampling();
  how.poses = StartPoses::random;
  const auto maze = small().maze;
  const auto shortest = [&](const std::vector<engine::Pose>& poses) {
    auto m = maze;
    m.starts.clear();
    for (const auto& p : poses) m.starts.push_back({{p.x, p.y}, p.heading});
    mazes::CheckOptions o;
    o.radius = how.radius;
    o.clearances = mazes::CheckOptions::Clearances::none;
    double least = 1e300;
    for (const auto& pair : mazes::check_maze(m, o).pairs) least = std::min(least, pair.shortest_path_cm);
    return least;
  };
  const auto plain = slot_poses(maze, 0, 40, how, 3, 0);
  EXPECT_LT(shortest(plain), 15.0);
  how.min_path_cm = 15.0;
  const auto kept = slot_poses(maze, 0, 40, how, 3, 0);
  ASSERT_EQ(kept.size(), 40u);
  EXPECT_GE(shortest(kept), 15.0);  // by the exact tangent graph, not only by the field
}

TEST(Training, GroupsByMazeGivesEachPhaseOneGroupOneMazeFromEverySlot) {
  auto c = several();  // K = 2 mazes, random starts: 2 slots (the groups)
  c.groups_by = GroupsBy::maze;
  c.maze_rotate_every = 10;  // one epoch: only the phase changes the episodes
  const auto samples = maze_sample(c.maze_schedule, 5, 2, c.seed, 0);
  for (int slot = 0; slot < 2; ++slot) {
    const auto p1 = scored_episodes(training_schedule(c), 2, slot);
    ASSERT_EQ(p1.size(), 2u);  // as many episodes as phase 2's, all in maze `slot` of the sample
    for (int s = 0; s < 2; ++s) {
      EXPECT_EQ(p1[static_cast<std::size_t>(s)].maze, samples[static_cast<std::size_t>(slot)]);
      EXPECT_EQ(p1[static_cast<std::size_t>(s)].slot, s);
    }
    const auto p2 = scored_episodes(training_schedule(c), 3, slot);
    ASSERT_EQ(p2.size(), 2u);
    EXPECT_NE(p2[0].maze, p2[1].maze);
    EXPECT_EQ(p2[0].slot, slot);
  }
  // The run scores every member in those episodes, and again when phase 2 begins.
  Evolution e(c);
  const Evaluator ev(c.training_set(), c.robot, c.episode_options(), c.aggregate);
  const auto& kind = controllers::KindRegistry::instance().get(c.controller);
  for (int g = 1; g <= 3; ++g) {
    e.step();
    for (const auto& ind : e.population()) {
      EvalRequest r{ind.genes, {}, ind.start};
      r.episodes = scored_episodes(training_schedule(c), g, ind.start);
      EXPECT_EQ(ev.evaluate(kind, c.params, r).f2, ind.f2) << "generation " << g << ", id " << ind.id;
    }
  }
  const auto d = fresh_dir("groups_by_maze");
  ASSERT_TRUE(start_run(d, c));
  const auto rows = io::read_csv((fs::path(d) / "generations.csv").string());
  std::map<int, int> per_generation;
  for (std::size_t i = 0; i < rows.rows(); ++i) ++per_generation[std::stoi(rows.cell(i, 0))];
  EXPECT_EQ(per_generation[2], 8);
  EXPECT_EQ(per_generation[3], 8 + 8);  // phase 2's members scored again
  EXPECT_EQ(per_generation[4], 8);
  // Where the slots are not as many as the mazes, the phases would count different episodes: refused.
  auto bad = c;
  bad.groups = 3;
  EXPECT_THROW(validate(bad, "c.json"), io::InputError);
  bad = c;
  bad.algorithm = "cmaes";
  bad.mode = Mode::soop_f2;
  EXPECT_THROW(validate(bad, "c.json"), io::InputError);
}
