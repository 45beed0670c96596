#include "evolution/genome_file.hpp"

#include "engine/objectives.hpp"
#include "engine/readings_file.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/sha256.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace evonav::evolution {

using io::InputError;
using io::JsonFields;

nlohmann::json to_json(const Genome& g) {
  nlohmann::json j;
  j["kind"] = g.kind;
  j["params"] = params_to_json(g.params);
  if (!g.genes.empty()) j["slope"] = g.genes.back();
  j["genes"] = g.genes;
  if (g.objectives) {
    j["objectives"] = {{"f1", g.objectives->f1}, {"f2", g.objectives->f2}};
    for (const auto& [name, v] : g.objectives->extra) j["objectives"][name] = v;
  }
  if (g.validation) {
    j["validation_objectives"] = {
        {"f1", g.validation->f1}, {"f2", g.validation->f2}, {"reached", g.validation->reached}};
    for (const auto& [name, v] : g.validation->extra) j["validation_objectives"][name] = v;
    // Beside a champion's validation values, its `objectives` could be read as either: the file says which they are.
    if (g.objectives) j["objectives_scored_on"] = "training";
  }
  if (g.learning_steps > 0) j["learning_steps"] = g.learning_steps;
  if (g.origin) {
    j["origin"] = {{"run", g.origin->run},
                   {"case", g.origin->case_name},
                   {"generation", g.origin->generation},
                   {"seed", g.origin->seed},
                   {"start", g.origin->start}};
  }
  if (g.environment) j["environment"] = to_json(*g.environment);
  if (g.imitation) {
    j["imitation"] = {{"teacher", g.imitation->teacher},
                      {"teacher_sha256", g.imitation->teacher_sha256},
                      {"fitter", g.imitation->fitter},
                      {"data", g.imitation->data},
                      {"loss", g.imitation->loss}};
  }
  return j;
}

nlohmann::json to_json(const Environment& e) {
  nlohmann::json j = {
      {"robot", engine::to_json(e.robot)}, {"training_maze", e.training_maze}, {"config_hash", e.config_hash}};
  engine::put_readings(j, e.episode, true);
  return j;
}

Environment environment_from_json(const io::JsonFields& o, const std::string& file) {
  o.only(
      {"robot", "on_contact", "f1_speed", "max_steps", "target_score", "objectives", "training_maze", "config_hash"});
  Environment e;
  if (o.has("robot")) e.robot = engine::parse_robot_spec(o.require("robot"), file + ": environment.robot");
  e.episode = engine::readings_from(o, e.episode);
  e.training_maze = o.string_or("training_maze", "");
  e.config_hash = o.string_or("config_hash", "");
  return e;
}

Genome genome_from_json(const nlohmann::json& j, const std::string& file) {
  const JsonFields f(j, file);
  if (j.is_object() && j.contains("individuals") && j.at("individuals").is_array()) {
    const auto n = j.at("individuals").size();
    throw InputError(fmt::format(
        "{}: a population file ({} genomes), not a genome file: name one member as {}#K (K = 0..{}), or give the "
        "whole file to `evonav test --genomes`",
        file, n, file, n == 0 ? 0 : n - 1));
  }
  f.only({"kind", "params", "slope", "genes", "objectives", "objectives_scored_on", "validation_objectives", "origin",
          "learning_steps", "environment", "imitation"});
  if (f.has("objectives_scored_on") && f.string("objectives_scored_on") != "training")
    f.fail("objectives_scored_on", "expected 'training' (the objectives of a genome file are its training values)");
  Genome g;
  g.kind = f.string("kind");
  if (f.has("params")) g.params = params_from_json(f.require("params"), file, "params");
  const auto& genes = f.require("genes");
  if (!genes.is_array()) f.fail("genes", fmt::format("expected an array of numbers, got {}", io::type_name(genes)));
  for (std::size_t i = 0; i < genes.size(); ++i) {
    g.genes.push_back(io::finite_number(genes[i], fmt::format("{}: genes[{}]", file, i)));
  }
  validate(g, file);
  if (f.has("slope")) {
    const double s = f.number("slope", -std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
    if (s != g.genes.back()) {
      f.fail("slope",
             fmt::format("{} differs from the last gene genes[{}] = {} (the slope is that gene; edit it there)", s,
                         g.genes.size() - 1, g.genes.back()));
    }
  }
  g.learning_steps = f.integer_or("learning_steps", 0, 0, std::numeric_limits<int>::max());
  if (f.has("objectives")) {
    const JsonFields o = f.object("objectives");
    const double big = std::numeric_limits<double>::max();
    g.objectives = Objectives{o.number("f1", -big, big), o.number("f2", -big, big), {}};
    for (const auto& [name, v] : o.json().items()) {  // other objectives: registered names only
      if (name == "f1" || name == "f2") continue;
      if (engine::ObjectiveRegistry::instance().find(name) == nullptr) {
        o.fail(name, fmt::format("unknown objective (known: {})", engine::ObjectiveRegistry::instance().known()));
      }
      g.objectives->extra[name] = o.number(name, -big, big);
    }
  }
  if (f.has("validation_objectives")) {
    const JsonFields v = f.object("validation_objectives");
    const double big = std::numeric_limits<double>::max();
    g.validation =
        Genome::Validation{v.number("f1", -big, big), v.number("f2", -big, big), v.number("reached", 0.0, 1.0)};
    for (const auto& [name, value] : v.json().items()) {  // the run's other objectives: registered names only
      if (name == "f1" || name == "f2" || name == "reached") continue;
      if (engine::ObjectiveRegistry::instance().find(name) == nullptr) {
        v.fail(name, fmt::format("unknown field (allowed: f1, f2, reached and the objectives {})",
                                 engine::ObjectiveRegistry::instance().known()));
      }
      g.validation->extra[name] = v.number(name, -big, big);
    }
  }
  if (f.has("imitation")) {
    const JsonFields m = f.object("imitation");
    m.only({"teacher", "teacher_sha256", "fitter", "data", "loss"});
    g.imitation = Genome::Imitation{m.string("teacher"), m.string_or("teacher_sha256", ""), m.string_or("fitter", ""),
                                    m.integer_or("data", 0, 0, std::numeric_limits<long long>::max()),
                                    m.number_or("loss", 0.0, 0.0, std::numeric_limits<double>::max())};
  }
  if (f.has("origin")) {
    const JsonFields o = f.object("origin");
    o.only({"run", "case", "generation", "seed", "start"});
    Origin origin;
    origin.run = o.string_or("run", "");
    origin.case_name = o.string_or("case", "");
    origin.generation = static_cast<int>(o.integer_or("generation", -1, -1, 1'000'000'000));
    origin.seed = o.unsigned_or("seed", 0);
    origin.start = static_cast<int>(o.integer_or("start", -1, -1, 1'000'000));
    g.origin = origin;
  }
  if (f.has("environment")) g.environment = environment_from_json(f.object("environment"), file);
  return g;
}

Genome baseline_genome(const std::string& name, const std::string& where) {
  const auto& kinds = controllers::KindRegistry::instance();
  const auto* kind = kinds.find(name);
  if (!kind || kind->default_genes({}).empty()) {
    std::vector<std::string> baselines;
    for (const auto& k : kinds.names()) {
      if (!kinds.get(k).default_genes({}).empty()) baselines.push_back(k);
    }
    throw InputError(fmt::format("{}: not a baseline (baselines: {})", where, fmt::join(baselines, ", ")));
  }
  Genome g;
  g.kind = name;
  g.genes = kind->default_genes({});
  return g;
}

GenomeSpec parse_genome_spec(const std::string& spec) {
  constexpr std::string_view kBaseline = "baseline:";
  GenomeSpec out;
  if (spec.starts_with(kBaseline) && !std::filesystem::exists(spec)) {
    out.baseline = spec.substr(kBaseline.size());
    return out;
  }
  out.file = spec;
  const auto hash = spec.rfind('#');
  const bool member = hash != std::string::npos && hash + 1 < spec.size() &&
                      spec.find_first_not_of("0123456789", hash + 1) == std::string::npos &&
                      !std::filesystem::exists(spec);
  if (member) {
    out.file = spec.substr(0, hash);
    const auto digits = spec.substr(hash + 1);  // more digits than any file's members: one that does not exist
    out.member = digits.size() > 18 ? std::string::npos - 1 : std::stoull(digits);
  }
  return out;
}

Genome load_genome(const std::string& path) {
  const auto spec = parse_genome_spec(path);
  if (!spec.baseline.empty()) return baseline_genome(spec.baseline, path);
  if (spec.member == std::string::npos) return genome_from_json(io::read_json_file(path), path);
  const auto& file = spec.file;
  const auto j = io::read_json_file(file);
  if (!j.is_object() || !j.contains("individuals") || !j.at("individuals").is_array())
    throw InputError(
        fmt::format("{}: not a population file (no \"individuals\" array), so {} names no member", file, path));
  const auto& all = j.at("individuals");
  const auto k = spec.member;
  if (k >= all.size()) {
    throw InputError(fmt::format("{}: member {} does not exist (the file has {} genomes, 0..{})", path, k, all.size(),
                                 all.empty() ? 0 : all.size() - 1));
  }
  return genome_from_json(all[k], fmt::format("{}: individuals[{}]", file, k));
}

std::string genome_source_sha256(const std::string& spec, const Genome& g) {
  const auto parsed = parse_genome_spec(spec);
  if (!parsed.baseline.empty()) return io::sha256_hex(genome_text(g));
  return io::sha256_hex(io::read_text_file(parsed.file, io::kAnySize));
}

std::string genome_text(const Genome& g) {
  // One field per line in a fixed, readable order; each value compact.
  const nlohmann::json j = to_json(g);
  std::string out = "{\n";
  bool first = true;
  for (const char* key : {"kind", "params", "slope", "objectives", "objectives_scored_on", "validation_objectives",
                          "origin", "learning_steps", "environment", "imitation", "genes"}) {
    if (!j.contains(key)) continue;
    out += fmt::format("{} \"{}\": {}", first ? "" : ",\n", key, j[key].dump());
    first = false;
  }
  return out + "\n}\n";
}

void save_genome(const std::string& path, const Genome& g) { io::write_file_atomic(path, genome_text(g)); }

}  // namespace evonav::evolution
