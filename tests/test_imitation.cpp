// Imitation (evolution/imitation.hpp, study/imitate.hpp, `evonav imitate`): an FFNC teacher matched by an FFNC of its
// size on held-out states, the CPNC rule's prototypes and actions on a data set worked out by hand, the loss by hand,
// DAgger's data sizes, the same bytes at 1 and 2 threads, and bad input refused with nothing written.
#include "controllers/layout.hpp"
#include "engine/episode.hpp"
#include "evolution/evaluate.hpp"
#include "evolution/genome_file.hpp"
#include "study/imitate.hpp"
#include "study/imitation.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <filesystem>

namespace evonav {
namespace {

using study::Demonstration;
using study::ImitationData;
using study::Labelled;

const controllers::ControllerKind& kind(const std::string& name) {
  return controllers::KindRegistry::instance().get(name);
}

// Genes of `name` uniform in its initial bounds, from stream ("genes") of `seed`.
std::vector<double> drawn(const std::string& name, const controllers::ControllerParams& p, std::uint64_t seed) {
  io::Rng rng = io::stream(seed, "genes");
  std::vector<double> genes;
  for (const auto& b : kind(name).initial_bounds(p)) genes.push_back(rng.uniform(b.lo, b.hi));
  return genes;
}

// `count` inputs uniform in [0, 1]^16, labelled with the wheel speeds of `teacher`.
ImitationData labelled_by(controllers::Controller& teacher, int count, std::uint64_t seed) {
  io::Rng rng = io::stream(seed, "inputs");
  ImitationData d;
  d.episodes.emplace_back();
  for (int k = 0; k < count; ++k) {
    controllers::Inputs x;
    for (auto& v : x) v = rng.uniform();
    d.episodes.back().push_back({x, teacher.act(x)});
  }
  return d;
}

TEST(Imitation, TheLossIsHalfTheMeanSquaredErrorOfTheWheels) {
  // A teacher's labels of 0.1 and -0.2 against an FFNC whose zero weights give sigma(0) - 0.5 = 0 on both wheels.
  controllers::ControllerParams p;
  p.neurons = 2;
  std::vector<double> genes(static_cast<std::size_t>(kind("ffnc").gene_count(p)), 0.0);
  genes.back() = 1.0;  // the slope
  ImitationData d;
  d.episodes = {{Labelled{{}, {0.1, -0.2}}, Labelled{{}, {0.3, 0.0}}}};
  EXPECT_NEAR(study::imitation_loss(kind("ffnc"), p, genes, d), ((0.01 + 0.04) / 2 + (0.09 + 0.0) / 2) / 2, 1e-15);
}

TEST(Imitation, AdamMatchesAnFfncTeacherOfTheStudentsSizeOnHeldOutStates) {
  controllers::ControllerParams p;
  p.neurons = 4;
  const auto teacher_genes = drawn("ffnc", p, 7);
  auto teacher = kind("ffnc").build(teacher_genes, p);
  const auto train = labelled_by(*teacher, 2000, 1), held = labelled_by(*teacher, 500, 2);
  study::FitOptions o;
  o.fitter = "adam";
  o.epochs = 600;
  const auto before = study::imitation_loss(kind("ffnc"), p, std::vector<double>(teacher_genes.size(), 0.5), held);
  const auto student = study::fit_imitation(kind("ffnc"), p, {}, train, o);
  const double loss = study::imitation_loss(kind("ffnc"), p, student, held);
  // Measured: the held-out loss falls from 0.026 to 4e-14 (the teacher's function, found again); the tolerance,
  // 1e-6, is a wheel's error of about 0.001 rad/s on speeds up to 0.5.
  EXPECT_LT(loss, 1e-6) << "before " << before;
  for (std::size_t i = 0; i < student.size(); ++i) {
    EXPECT_GE(student[i], kind("ffnc").bounds(p)[i].lo);
    EXPECT_LE(student[i], kind("ffnc").bounds(p)[i].hi);
  }
}

// `count` steps of a random walk of the inputs (each reading moves by up to 0.1 a step), labelled by `teacher` in
// order, so that a recurrent teacher's state matters.
Demonstration walk_labelled_by(controllers::Controller& teacher, int count, std::uint64_t seed) {
  io::Rng rng = io::stream(seed, "walk");
  controllers::Inputs x;
  for (auto& v : x) v = rng.uniform();
  teacher.begin_episode(false);
  Demonstration d;
  for (int k = 0; k < count; ++k) {
    for (auto& v : x) v = std::clamp(v + rng.uniform(-0.1, 0.1), 0.0, 1.0);
    d.push_back({x, teacher.act(x)});
  }
  return d;
}

TEST(Imitation, TheGradientIsTheLossesByFiniteDifferences) {
  // The loss summed over 12 steps, against central differences of step 1e-6, for an FFNC, an Elman network and a
  // CTRNN; with a window of all 12 steps a recurrent kind's gradient is the whole one through time.
  controllers::ControllerParams p;
  p.neurons = 3;
  for (const char* name : {"ffnc", "elman", "ctrnn"}) {
    auto teacher = kind(name).build(drawn(name, p, 11), p);
    const auto steps = walk_labelled_by(*teacher, 12, 12);
    auto genes = drawn(name, p, 13);
    const auto grad = study::imitation_gradient(name, p, genes, steps, 12);
    ImitationData d;
    d.episodes = {steps};
    const auto total = [&](const std::vector<double>& g) {
      return study::imitation_loss(kind(name), p, g, d) * static_cast<double>(steps.size());
    };
    double largest = 0.0;
    for (const double v : grad) largest = std::max(largest, std::abs(v));
    EXPECT_GT(largest, 1e-2) << name;  // a gradient worth checking
    for (std::size_t i = 0; i < genes.size(); ++i) {
      auto up = genes, down = genes;
      up[i] += 1e-6;
      down[i] -= 1e-6;
      EXPECT_NEAR(grad[i], (total(up) - total(down)) / 2e-6, 1e-7) << name << " gene " << i;
    }
  }
}

TEST(Imitation, AdamThroughTimeMatchesAnElmanTeacherBetterThanAnFfncCan) {
  controllers::ControllerParams p;
  p.neurons = 3;
  auto teacher = kind("elman").build(drawn("elman", p, 21), p);
  ImitationData train, held;
  for (int e = 0; e < 20; ++e) train.episodes.push_back(walk_labelled_by(*teacher, 100, 100 + e));
  for (int e = 0; e < 5; ++e) held.episodes.push_back(walk_labelled_by(*teacher, 100, 200 + e));
  study::FitOptions o;
  o.fitter = "adam";
  o.epochs = 200;
  const auto elman = study::fit_imitation(kind("elman"), p, {}, train, o);
  const auto ffnc = study::fit_imitation(kind("ffnc"), p, {}, train, o);
  const double elman_loss = study::imitation_loss(kind("elman"), p, elman, held);
  const double ffnc_loss = study::imitation_loss(kind("ffnc"), p, ffnc, held);
  // Measured: 6.6e-5 for the Elman student against 3.7e-4 for the FFNC, which has no memory of the walk.
  EXPECT_LT(elman_loss, 0.5 * ffnc_loss);
  EXPECT_LT(elman_loss, 2e-4);
  // A CTRNN learns through time too: its loss falls well below its start's.
  o.epochs = 30;
  const auto start = drawn("ctrnn", p, 22);
  const auto ctrnn = study::fit_imitation(kind("ctrnn"), p, start, train, o);
  EXPECT_LT(study::imitation_loss(kind("ctrnn"), p, ctrnn, held),
            0.5 * study::imitation_loss(kind("ctrnn"), p, start, held));
}

TEST(Imitation, TheEvolutionStrategyLowersTheLossOfAnyKind) {
  controllers::ControllerParams p;
  p.neurons = 3;
  const auto teacher_genes = drawn("ffnc", p, 3);
  auto teacher = kind("ffnc").build(teacher_genes, p);
  const auto data = labelled_by(*teacher, 300, 4);
  study::FitOptions o;
  o.generations = 150;
  for (const char* student : {"ffnc", "elman", "ctrnn", "cpnc"}) {
    const auto start = drawn(student, p, 5);
    const double first = study::imitation_loss(kind(student), p, start, data);
    const double fitted =
        study::imitation_loss(kind(student), p, study::fit_by_es(kind(student), p, start, data, o), data);
    EXPECT_LT(fitted, 0.7 * first) << student;
  }
}

TEST(Imitation, TheCpncRuleGivesEachClusterItsMeanInputAndItsMeanAction) {
  // Two clusters of inputs, 0.1 everywhere but one reading: A has reading 0 at 0.9 and 0.8, B reading 1 at 0.9 and
  // 0.7. A is labelled (0.2, -0.1) and (0.1, -0.3); B (-0.2, 0.4) and (-0.4, 0.2).
  controllers::ControllerParams p;
  p.neurons = 2;
  const auto input = [](int i, double v) {
    controllers::Inputs x;
    x.fill(0.1);
    x[static_cast<std::size_t>(i)] = v;
    return x;
  };
  ImitationData d;
  d.episodes = {{{input(0, 0.9), {0.2, -0.1}}, {input(1, 0.9), {-0.2, 0.4}}},
                {{input(0, 0.8), {0.1, -0.3}}, {input(1, 0.7), {-0.4, 0.2}}}};
  study::FitOptions o;
  o.fitter = "rule";
  const auto genes = study::fit_imitation(kind("cpnc"), p, {}, d, o);
  const controllers::Layout l{2};
  const int a = genes[static_cast<std::size_t>(l.first(0, 0))] > 0.5 ? 0 : 1, b = 1 - a;
  const auto prototype = [&](int j, int i) { return genes[static_cast<std::size_t>(l.first(j, i))]; };
  EXPECT_NEAR(prototype(a, 0), 0.85, 1e-12);
  EXPECT_NEAR(prototype(a, 1), 0.1, 1e-12);
  EXPECT_NEAR(prototype(b, 0), 0.1, 1e-12);
  EXPECT_NEAR(prototype(b, 1), 0.8, 1e-12);
  for (int i = 2; i < controllers::kInputs; ++i) EXPECT_NEAR(prototype(a, i), 0.1, 1e-12) << i;
  // sigma(5 G) - 0.5 = the class's mean action: G = ln((m + 0.5) / (0.5 - m)) / 5.
  const auto g = [](double m) { return std::log((m + 0.5) / (0.5 - m)) / 5.0; };
  EXPECT_EQ(genes[static_cast<std::size_t>(l.slope())], controllers::kSlopeHi);
  EXPECT_NEAR(genes[static_cast<std::size_t>(l.second(a, 0))], g(0.15), 1e-12);
  EXPECT_NEAR(genes[static_cast<std::size_t>(l.second(a, 1))], g(-0.2), 1e-12);
  EXPECT_NEAR(genes[static_cast<std::size_t>(l.second(b, 0))], g(-0.3), 1e-12);
  EXPECT_NEAR(genes[static_cast<std::size_t>(l.second(b, 1))], g(0.3), 1e-12);
  // The fitted CPNC acts the class means.
  auto net = kind("cpnc").build(genes, p);
  const auto w = net->act(input(1, 0.75));
  EXPECT_NEAR(w.left, -0.3, 1e-12);
  EXPECT_NEAR(w.right, 0.3, 1e-12);
}

study::ImitateOptions wall_follow_in_the_training_maze() {
  study::ImitateOptions o;
  o.teacher = evolution::load_genome("baseline:wall_follow");
  o.teacher_from = "baseline:wall_follow";
  o.kind = "ffnc";
  o.params.neurons = 3;
  o.mazes = {mazes::load_maze(evonav::testing::source("mazes/training.json"))};
  o.iterations = 2;
  o.steps = 60;
  o.fit.fitter = "adam";
  o.fit.epochs = 2;
  return o;
}

TEST(Imitation, DaggerAddsTheTeachersEpisodesThenEachStudentsAndLabelsThemAll) {
  const auto o = wall_follow_in_the_training_maze();
  const auto r = study::imitate(o);
  ASSERT_EQ(r.rows.size(), 3u);
  // Iteration 0's data: one step per step of the teacher's own episodes, from each start of the maze.
  long long teacher_steps = 0;
  int touched = 0;
  for (int s = 0; s < static_cast<int>(o.mazes[0].starts.size()); ++s) {
    auto teacher = o.teacher.kind_ref().build(o.teacher.genes, o.teacher.params);
    engine::EpisodeOptions test{engine::EpisodeReadings{}};
    test.max_steps = o.steps;
    test.stop_on_touch = true;
    const auto e =
        engine::run_episode(o.mazes[0], engine::RobotSpec{}, evolution::start_pose(o.mazes[0], s), *teacher, test);
    teacher_steps += e.steps;
    touched += !e.touched.empty();
  }
  EXPECT_EQ(r.rows[0].data, teacher_steps);
  EXPECT_DOUBLE_EQ(r.teacher_reach, static_cast<double>(touched) / static_cast<double>(o.mazes[0].starts.size()));
  for (std::size_t i = 1; i < r.rows.size(); ++i) {
    EXPECT_GT(r.rows[i].data, r.rows[i - 1].data);  // each student's episodes join the data
    EXPECT_LE(r.rows[i].data - r.rows[i - 1].data, o.steps * static_cast<long long>(o.mazes[0].starts.size()));
  }
  EXPECT_TRUE(std::isnan(r.rows[0].held_out_loss));  // one maze: none held out
  ASSERT_TRUE(r.student.imitation.has_value());
  EXPECT_EQ(r.student.imitation->teacher, "baseline:wall_follow");
  EXPECT_EQ(r.student.imitation->data, r.rows.back().data);
  EXPECT_EQ(r.student.imitation->fitter, "adam");
  const auto again = evolution::genome_from_json(evolution::to_json(r.student), "student.json");
  EXPECT_EQ(again.imitation->loss, r.student.imitation->loss);
}

TEST(Imitation, TheSameBytesAtOneAndTwoThreads) {
  auto o = wall_follow_in_the_training_maze();
  o.fit.fitter = "es";
  o.fit.generations = 20;
  std::string csv[2], genes[2];
  for (int t = 1; t <= 2; ++t) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(t));
    const auto r = study::imitate(o);
    csv[t - 1] = study::imitate_csv(r);
    genes[t - 1] = evolution::genome_text(r.student);
  }
  EXPECT_EQ(csv[0], csv[1]);
  EXPECT_EQ(genes[0], genes[1]);
}

TEST(Imitation, BadOptionsAreRefusedNamingThem) {
  auto o = wall_follow_in_the_training_maze();
  o.kind = "nope";
  EXPECT_NE(evonav::testing::input_error([&] { study::check(o); }).find("--kind nope: unknown"), std::string::npos);
  o = wall_follow_in_the_training_maze();
  o.kind = "cpnc";
  EXPECT_NE(evonav::testing::input_error([&] { study::check(o); }).find("--fitter adam: fits an ffnc, elman or ctrnn"),
            std::string::npos);
  o = wall_follow_in_the_training_maze();
  o.fit.fitter = "rule";
  EXPECT_NE(evonav::testing::input_error([&] { study::check(o); }).find("--fitter rule: fits a cpnc only"),
            std::string::npos);
  for (const double rate : {std::nan(""), -0.1, 0.0}) {
    o = wall_follow_in_the_training_maze();
    o.fit.learning_rate = rate;
    EXPECT_NE(evonav::testing::input_error([&] { study::check(o); }).find("--learning-rate"), std::string::npos);
  }
  o = wall_follow_in_the_training_maze();
  o.mazes.clear();
  EXPECT_NE(evonav::testing::input_error([&] { study::check(o); }).find("no maze"), std::string::npos);
}

TEST(Imitation, TheCommandExitsTwoAndWritesNothingOnBadInput) {
  const auto out = ::testing::TempDir() + "evonav_imitate_bad";
  std::filesystem::remove_all(out);
  const std::string set = evonav::testing::source("mazes/sets/study-2.json") + ":dev";
  for (const std::string args : {"--teacher baseline:nope --kind ffnc", "--teacher baseline:wall_follow --kind nope",
                                 "--teacher baseline:wall_follow --kind ffnc --fitter adam --learning-rate -1",
                                 "--teacher baseline:wall_follow --kind ffnc --fitter rule"}) {
    const auto r = evonav::testing::run_evonav("imitate " + args + " --maze-set " + set + " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
  }
}

}  // namespace
}  // namespace evonav
