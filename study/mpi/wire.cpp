#include "study/mpi/wire.hpp"

#include "evolution/config_file.hpp"
#include "evolution/genome_file.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <charconv>
#include <filesystem>

namespace evonav::study {

using io::InputError;

namespace {

nlohmann::json pose_json(const engine::Pose& p) { return {p.x, p.y, p.heading}; }
engine::Pose pose_of(const nlohmann::json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

nlohmann::json episode_json(const engine::EpisodeResult& e) {
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& s : e.trajectory) {
    steps.push_back({s.step, pose_json(s.pose), s.wheel_left, s.wheel_right, s.f1_term, s.f2_term, s.controller_class,
                     s.inputs, s.touched, s.reappeared, s.collided});
  }
  return {{"f1", e.f1},
          {"f2", e.f2},
          {"steps", e.steps},
          {"end", static_cast<int>(e.end)},
          {"touched", e.touched},
          {"first_touch_step", e.first_touch_step},
          {"path_length", e.path_length},
          {"start", pose_json(e.start)},
          {"final_pose", pose_json(e.final_pose)},
          {"contacts", e.contacts},
          {"class_steps", e.class_steps},
          {"quantisation_error", e.quantisation_error},
          {"trajectory", steps},
          {"extra", e.extra}};
}

}  // namespace

engine::EpisodeResult episode_of(const nlohmann::json& j) {
  engine::EpisodeResult e;
  e.f1 = j.at("f1").get<double>();
  e.f2 = j.at("f2").get<double>();
  e.steps = j.at("steps").get<int>();
  e.end = static_cast<engine::EndReason>(j.at("end").get<int>());
  e.touched = j.at("touched").get<std::vector<int>>();
  e.first_touch_step = j.at("first_touch_step").get<int>();
  e.extra = j.at("extra").get<std::vector<std::pair<std::string, double>>>();
  e.path_length = j.at("path_length").get<double>();
  e.start = pose_of(j.at("start"));
  e.final_pose = pose_of(j.at("final_pose"));
  e.contacts = j.at("contacts").get<int>();
  e.class_steps = j.at("class_steps").get<std::vector<int>>();
  e.quantisation_error = j.at("quantisation_error").get<double>();
  for (const auto& s : j.at("trajectory")) {
    engine::StepRecord r;
    r.step = s.at(0).get<int>();
    r.pose = pose_of(s.at(1));
    r.wheel_left = s.at(2).get<double>();
    r.wheel_right = s.at(3).get<double>();
    r.f1_term = s.at(4).get<double>();
    r.f2_term = s.at(5).get<double>();
    r.controller_class = s.at(6).get<int>();
    r.inputs = s.at(7).get<controllers::Inputs>();
    r.touched = s.at(8).get<std::vector<int>>();
    r.reappeared = s.at(9).get<bool>();
    r.collided = s.at(10).get<bool>();
    e.trajectory.push_back(std::move(r));
  }
  return e;
}

std::string trial_job_message(const std::vector<trials::TrialGenome>& genomes,
                              const std::vector<trials::TrialMaze>& mazes, const trials::TrialOptions& o, int threads) {
  nlohmann::json j;
  for (const auto& g : genomes) {
    nlohmann::json gj = {{"file", g.file}, {"genome", evolution::to_json(g.genome)}};
    if (o.ood && g.run) gj["run_config"] = g.run_file;  // the OOD reference replays its run's episodes
    j["genomes"].push_back(gj);
  }
  for (const auto& m : mazes) {
    nlohmann::json mj = {{"file", m.file}, {"maze", mazes::to_json(m.maze)}, {"starts", m.starts}};
    if (m.pose) mj["pose"] = pose_json(*m.pose);
    j["mazes"].push_back(mj);
  }
  j["steps"] = o.steps;
  j["learn"] = evolution::to_string(o.learn);
  if (o.robot) j["robot"] = engine::to_json(*o.robot);
  if (o.environment) j["environment"] = evolution::to_json(*o.environment);
  if (o.training_maze) j["training_maze"] = mazes::to_json(*o.training_maze);
  j["record"] = o.record;
  if (o.ood) j["ood"] = true;
  if (o.noise) j["noise"] = {o.noise->ir, o.noise->target, o.noise->dropout, o.noise->wheel};
  if (o.seed != 1) j["seed"] = o.seed;
  j["threads"] = threads;
  return j.dump();
}

TrialJob trial_job_of(const std::string& message) {
  const auto j = io::parse_json(message, "trial job");
  TrialJob job;
  for (const auto& g : j.at("genomes")) {
    trials::TrialGenome tg{g.at("file").get<std::string>(), evolution::genome_from_json(g.at("genome"), "trial job")};
    if (g.contains("run_config")) {
      tg.run_file = g.at("run_config").get<std::string>();
      tg.run = std::make_shared<const evolution::EvolutionConfig>(evolution::config_from_file(tg.run_file));
    }
    job.genomes.push_back(std::move(tg));
  }
  for (const auto& m : j.at("mazes")) {
    trials::TrialMaze tm{m.at("file").get<std::string>(), mazes::parse_maze(m.at("maze"), "trial job", 0.0),
                         m.at("starts").get<std::vector<int>>(), std::nullopt};
    if (m.contains("pose")) tm.pose = pose_of(m.at("pose"));
    job.mazes.push_back(std::move(tm));
  }
  job.options.steps = j.at("steps").get<int>();
  job.options.learn = evolution::test_learn_from_string(j.at("learn").get<std::string>());
  if (j.contains("robot")) job.options.robot = engine::parse_robot_spec(j.at("robot"), "trial job");
  if (j.contains("environment")) {
    job.options.environment =
        evolution::environment_from_json(io::JsonFields(j.at("environment"), "trial job"), "trial job");
  }
  if (j.contains("training_maze"))
    job.options.training_maze = mazes::parse_maze(j.at("training_maze"), "trial job", 0.0);
  job.options.record = j.at("record").get<bool>();
  job.options.ood = j.value("ood", false);
  if (j.contains("noise")) {
    const auto n = j.at("noise").get<std::vector<double>>();
    job.options.noise = engine::RobotNoise{n.at(0), n.at(1), n.at(2), n.at(3)};
  }
  job.options.seed = j.value("seed", std::uint64_t{1});
  job.threads = j.at("threads").get<int>();
  return job;
}

std::string trials_message(std::size_t first, const std::vector<trials::Trial>& trials) {
  nlohmann::json j = {{"first", first}, {"trials", nlohmann::json::array()}};
  for (const auto& t : trials) {
    nlohmann::json tj = {
        {"genome", t.genome}, {"maze", t.maze}, {"start", t.start}, {"episode", episode_json(t.episode)}};
    if (t.ood) tj["ood"] = {t.ood->median, t.ood->p90, t.ood->qe_ratio};
    j["trials"].push_back(tj);
  }
  return j.dump();
}

std::vector<trials::Trial> trials_of(const nlohmann::json& j) {
  std::vector<trials::Trial> got;
  for (const auto& tj : j.at("trials")) {
    got.push_back({tj.at("genome").get<std::size_t>(), tj.at("maze").get<std::size_t>(),
                   tj.at("start").get<std::string>(), episode_of(tj.at("episode")), std::nullopt});
    if (tj.contains("ood")) {
      const auto& o = tj.at("ood");
      got.back().ood = trials::OodMeasure{o.at(0).get<double>(), o.at(1).get<double>(), o.at(2).get<double>()};
    }
  }
  return got;
}

std::string pack_files(const std::map<std::string, std::string>& files) {
  std::string out;
  for (const auto& [name, bytes] : files) out += fmt::format("{}\n{}\n", name, bytes.size()) + bytes;
  return out;
}

std::map<std::string, std::string> unpack_files(const std::string& bytes) {
  std::map<std::string, std::string> files;
  std::size_t at = 0;
  while (at < bytes.size()) {
    const auto name_end = bytes.find('\n', at);
    const auto size_end = name_end == std::string::npos ? name_end : bytes.find('\n', name_end + 1);
    std::size_t size = 0;
    const char* first = size_end == std::string::npos ? nullptr : bytes.data() + name_end + 1;
    if (!first || std::from_chars(first, bytes.data() + size_end, size).ptr != bytes.data() + size_end ||
        size > bytes.size() - size_end - 1) {
      throw InputError(fmt::format("a message between the job's processes is malformed at byte {}", at));
    }
    files[bytes.substr(at, name_end - at)] = bytes.substr(size_end + 1, size);
    at = size_end + 1 + size;
  }
  return files;
}

namespace fs = std::filesystem;

std::map<std::string, std::string> folder_files(const std::string& dir) {
  std::map<std::string, std::string> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const auto name = e.path().filename().string();
    if (e.is_regular_file() && name != ".lock") files[name] = io::read_text_file(e.path().string(), io::kAnySize);
  }
  return files;
}

void write_files(const std::string& dir, const std::map<std::string, std::string>& files) {
  for (const auto& [name, bytes] : files) {
    if (name != "checkpoint.json") io::write_file_atomic((fs::path(dir) / name).string(), bytes);
  }
  if (const auto cp = files.find("checkpoint.json"); cp != files.end()) {
    io::write_file_atomic((fs::path(dir) / cp->first).string(), cp->second);
  }
}

std::string unit_message(const RunRef& r, bool log_evaluations, int threads) {
  nlohmann::json head = {{"label", fmt::format("{} #{}", r.case_name, r.index)},
                         {"config", evolution::to_json(r.config)},
                         {"log_evaluations", log_evaluations},
                         {"threads", threads}};
  auto files = folder_files(r.dir);
  files["@unit"] = head.dump();
  return pack_files(files);
}

UnitResult read_result(const std::string& message) {
  UnitResult out;
  out.files = unpack_files(message);
  const auto found = out.files.find("@result");
  if (found == out.files.end()) throw InputError("a unit result between the job's processes has no @result part");
  const auto head = io::parse_json(found->second, "unit result");
  out.files.erase(found);
  const io::JsonFields f(head, "unit result");
  out.complete = f.boolean_or("complete", false);
  out.error = f.string_or("error", "");
  return out;
}

}  // namespace evonav::study
