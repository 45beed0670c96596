#include "study/imitate.hpp"

#include "engine/episode.hpp"
#include "evolution/evaluate.hpp"
#include "evolution/genome_file.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/number.hpp"
#include "io/random.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace evonav::study {

namespace {

// Drives by the student (the teacher without one) and records each step's readings with the teacher's speeds there.
class Labeller final : public controllers::Controller {
 public:
  Labeller(controllers::Controller& teacher, controllers::Controller* student, double max_wheel, Demonstration& out)
      : teacher_(teacher), student_(student), max_(max_wheel), out_(out) {}
  void begin_episode(bool) override {
    teacher_.begin_episode(false);
    if (student_) student_->begin_episode(false);
  }
  controllers::Wheels act(const controllers::Inputs& x) override {
    const auto t = teacher_.act(x);
    out_.push_back({x, {std::clamp(t.left, -max_, max_), std::clamp(t.right, -max_, max_)}});
    return student_ ? student_->act(x) : t;
  }

 private:
  controllers::Controller& teacher_;
  controllers::Controller* student_;
  double max_;
  Demonstration& out_;
};

struct Rollout {
  ImitationData train, held_out;
  double reach = 0.0;
};

// Every maze from each of its starts, driven by `student` (the teacher when null), in parallel; the episodes in maze
// and start order.
Rollout roll_out(const ImitateOptions& o, const evolution::Environment& env, const evolution::Genome* student,
                 int iteration) {
  struct Job {
    std::size_t maze;
    int start;
  };
  std::vector<Job> jobs;
  for (std::size_t m = 0; m < o.mazes.size(); ++m) {
    for (int s = 0; s < static_cast<int>(o.mazes[m].starts.size()); ++s) jobs.push_back({m, s});
  }
  std::vector<Demonstration> episodes(jobs.size());
  std::vector<char> reached(jobs.size(), 0);
  tbb::parallel_for(std::size_t{0}, jobs.size(), std::size_t{1}, [&](std::size_t i) {
    const auto teacher = o.teacher.kind_ref().build(o.teacher.genes, o.teacher.params);
    const auto pupil = student ? student->kind_ref().build(student->genes, student->params) : nullptr;
    Labeller labeller(*teacher, pupil.get(), env.robot.max_wheel, episodes[i]);
    engine::EpisodeOptions test(env.episode);
    test.max_steps = o.steps;
    test.stop_on_touch = true;
    if (env.robot.noisy())
      test.noise_seed = io::stream_seed(o.fit.seed, "imitate", static_cast<std::uint64_t>(iteration), i);
    const auto& maze = o.mazes[jobs[i].maze];
    const auto result =
        engine::run_episode(maze, env.robot, evolution::start_pose(maze, jobs[i].start), labeller, test);
    reached[i] = !result.touched.empty();
  });
  Rollout r;
  r.train.max_wheel = r.held_out.max_wheel = env.robot.max_wheel;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    auto& to = jobs[i].maze % 5 == 4 ? r.held_out : r.train;
    to.episodes.push_back(std::move(episodes[i]));
  }
  const auto touched = std::count(reached.begin(), reached.end(), 1);
  r.reach = jobs.empty() ? 0.0 : static_cast<double>(touched) / static_cast<double>(jobs.size());
  return r;
}

void append(ImitationData& to, ImitationData&& from) {
  for (auto& e : from.episodes) to.episodes.push_back(std::move(e));
}

}  // namespace

void set_teacher(ImitateOptions& o, const std::string& spec) {
  o.teacher = evolution::load_genome(spec);
  o.teacher_from = spec;
  o.teacher_sha256 = evolution::genome_source_sha256(spec, o.teacher);
}

void check(const ImitateOptions& o) {
  check_options(o);
  if (o.mazes.empty()) throw io::InputError("--maze-set: the split holds no maze to imitate in");
}

void check_options(const ImitateOptions& o) {
  const auto* kind = controllers::KindRegistry::instance().find(o.kind);
  if (kind == nullptr) {
    throw io::InputError(
        fmt::format("--kind {}: unknown (allowed: {})", o.kind, controllers::KindRegistry::instance().known()));
  }
  if (o.iterations < 0 || o.iterations > 1000)
    throw io::InputError(fmt::format("--iterations {}: allowed 0..1000", o.iterations));
  if (o.steps < 1 || o.steps > 1'000'000) throw io::InputError(fmt::format("--steps {}: allowed 1..1000000", o.steps));
  check_fit(o.fit, o.kind);
}

ImitateResult imitate(const ImitateOptions& o, const std::function<void(const ImitateRow&)>& on_row) {
  check(o);
  const auto& kind = controllers::KindRegistry::instance().get(o.kind);
  const evolution::Environment env = o.teacher.environment ? *o.teacher.environment : evolution::Environment{};
  ImitateResult result;
  ImitationData train, held_out;
  evolution::Genome student;
  student.kind = o.kind;
  student.params = o.params;
  for (int it = 0; it <= o.iterations; ++it) {
    auto rollout = roll_out(o, env, it == 0 ? nullptr : &student, it);
    if (it == 0) {
      result.teacher_reach = rollout.reach;
    } else {
      result.rows.back().reach = rollout.reach;
      if (on_row) on_row(result.rows.back());
    }
    append(train, std::move(rollout.train));
    append(held_out, std::move(rollout.held_out));
    auto fit = o.fit;
    fit.seed = io::stream_seed(o.fit.seed, "imitate-fit", static_cast<std::uint64_t>(it));
    student.genes = fit_imitation(kind, o.params, student.genes, train, fit);
    ImitateRow row;
    row.iteration = it;
    row.data = static_cast<long long>(train.steps());
    row.train_loss = imitation_loss(kind, o.params, student.genes, train);
    row.held_out_loss = held_out.steps() == 0 ? std::numeric_limits<double>::quiet_NaN()
                                              : imitation_loss(kind, o.params, student.genes, held_out);
    result.rows.push_back(row);
  }
  result.rows.back().reach = roll_out(o, env, &student, o.iterations + 1).reach;
  if (on_row) on_row(result.rows.back());
  student.environment = env;
  student.imitation = evolution::Genome::Imitation{o.teacher_from, o.teacher_sha256, o.fit.fitter,
                                                   result.rows.back().data, result.rows.back().train_loss};
  result.student = std::move(student);
  return result;
}

std::string imitate_csv(const ImitateResult& r) {
  std::string out = "iteration,data,train_loss,held_out_loss,reach\n";
  for (const auto& row : r.rows) {
    out += fmt::format("{},{},{},{},{}\n", row.iteration, row.data, io::number(row.train_loss),
                       std::isnan(row.held_out_loss) ? "" : io::number(row.held_out_loss), io::number(row.reach));
  }
  return out;
}

}  // namespace evonav::study
