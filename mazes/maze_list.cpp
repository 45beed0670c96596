#include "mazes/maze_list.hpp"

#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/sha256.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <stdexcept>

namespace evonav::mazes {

using io::InputError;

ForEach parallel_each() {
  return [](std::size_t n, const std::function<void(std::size_t)>& each) {
    tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) { each(i); });
  };
}

namespace {

// The set a "SETFILE:SPLIT" names, and the split.
std::pair<MazeSet, std::string> open_set(const std::string& spec, const std::string& where) {
  const auto [file, split] = parse_set_spec(spec, where);
  try {
    return {load_maze_set(file), split};
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", where, e.what()));
  }
}

}  // namespace

std::vector<std::pair<SetEntry, std::string>> load_split_hashes(const std::string& spec, double radius,
                                                                const std::string& where) {
  const auto [set, split] = open_set(spec, where);
  const auto parallel = parallel_each();
  check_overlap(set, parallel, radius);
  return split_hashes(set, split, parallel, radius);
}

SetMazes load_set_split(const std::string& spec, double radius, const std::string& where) {
  const auto [set, split] = open_set(spec, where);
  const auto entries = set.entries(split);
  const auto parallel = parallel_each();
  check_overlap(set, parallel, radius);
  SetMazes out;
  out.mazes.resize(entries.size());
  std::vector<std::string> errors(entries.size());
  parallel(entries.size(), [&](std::size_t i) {
    try {
      out.mazes[i] = make_entry(entries[i], radius);
    } catch (const InputError& e) {
      errors[i] = e.what();
    }
  });
  for (const auto& e : errors) {
    if (!e.empty()) throw InputError(fmt::format("{} {}: {}", where, spec, e));
  }
  for (const auto& e : entries) out.labels.push_back(e.label());
  return out;
}

std::string resolve_path(const std::string& file, const std::string& near_file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (file.empty() || near_file.empty() || fs::path(file).is_absolute() || fs::exists(file, ec)) return file;
  for (auto dir = fs::absolute(near_file, ec).parent_path(); !dir.empty(); dir = dir.parent_path()) {
    if (fs::exists(dir / file, ec)) return (dir / file).lexically_normal().string();
    if (dir == dir.root_path()) break;
  }
  return file;
}

std::string resolve_maze_ref(const std::string& ref, const std::string& near_file) {
  const bool set_ref = ref.rfind('#') != std::string::npos && ref.find(':') != std::string::npos;
  if (!set_ref) return resolve_path(ref, near_file);
  return resolve_path(ref.substr(0, ref.find(':')), near_file) + ref.substr(ref.find(':'));
}

std::string resolve_set_spec(const std::string& spec, const std::string& near_file) {
  const auto colon = spec.rfind(':');
  if (colon == std::string::npos) return spec;
  return resolve_path(spec.substr(0, colon), near_file) + spec.substr(colon);
}

Maze load_maze_ref(const std::string& ref, double radius) {
  const auto hash = ref.rfind('#');
  if (hash == std::string::npos || ref.find(':') == std::string::npos) return load_maze(ref, radius);
  // Only the maze named is made (the split's other mazes, and the set's overlap check, cost seconds for nothing).
  const auto label = ref.substr(hash + 1);
  const auto [set, split] = open_set(ref.substr(0, hash), "maze " + ref);
  for (const auto& e : set.entries(split)) {
    if (e.label() != label) continue;
    try {
      return make_entry(e, radius);
    } catch (const InputError& err) {
      throw InputError(fmt::format("maze {}: {}", ref, err.what()));
    }
  }
  throw InputError(fmt::format("maze {}: '{}' is not a maze of {}", ref, label, ref.substr(0, hash)));
}

std::string maze_ref(const MazeList& list, std::size_t i) {
  return list.set.empty() ? list.sources.at(i) : list.set + "#" + list.sources.at(i);
}

namespace {

std::string maze_sha(const Maze& m) { return io::sha256_hex(maze_text(m)); }

void add(MazeList& list, std::string source, Maze maze) {
  list.sha256.push_back(maze_sha(maze));
  list.sources.push_back(std::move(source));
  list.mazes.push_back(std::move(maze));
}

}  // namespace

MazeList maze_list_of_files(const std::vector<std::string>& files, double radius) {
  MazeList list;
  for (const auto& file : files) add(list, file, load_maze(file, radius));
  return list;
}

namespace {

Maze load_listed_maze(const std::string& path, double radius, const std::string& near_file, const std::string& where) {
  try {
    return load_maze(resolve_path(path, near_file), radius);
  } catch (const InputError& e) {
    if (near_file.empty()) throw;
    throw InputError(fmt::format("{}: {}", where, e.what()));
  }
}

}  // namespace

MazeList maze_list_from(const io::JsonFields& f, const std::string& key, double radius, const std::string& near_file) {
  const auto& v = f.require(key);
  MazeList list;
  const std::string where = f.field(key);
  if (v.is_string()) {  // "SETFILE:SPLIT"
    list.set = v.get<std::string>();
    auto split = load_set_split(resolve_set_spec(list.set, near_file), radius, where);
    for (std::size_t i = 0; i < split.mazes.size(); ++i) add(list, split.labels[i], std::move(split.mazes[i]));
    return list;
  }
  if (v.is_object()) {  // as written: {"set"?, "mazes": [{"label"|"path", "sha256"}]}
    const io::JsonFields o = f.object(key);
    o.only({"set", "mazes"});
    const auto& items = o.require("mazes");
    if (!items.is_array() || items.empty())
      o.fail("mazes", "expected a non-empty array of {\"path\"|\"label\", \"sha256\"}");
    std::map<std::string, std::size_t> by_label;
    SetMazes split;
    if (o.has("set")) {
      list.set = o.string("set");
      split = load_set_split(resolve_set_spec(list.set, near_file), radius, o.field("set"));
      for (std::size_t i = 0; i < split.labels.size(); ++i) by_label[split.labels[i]] = i;
    }
    for (std::size_t i = 0; i < items.size(); ++i) {
      const io::JsonFields m(items[i], f.file(), fmt::format("{}.mazes[{}]", where, i));
      m.only({"path", "label", "sha256"});
      if (list.set.empty()) {
        const auto path = m.path("path");
        add(list, path, load_listed_maze(path, radius, near_file, m.field("path")));
      } else {
        const auto label = m.string("label");
        const auto it = by_label.find(label);
        if (it == by_label.end()) m.fail("label", fmt::format("'{}' is not a maze of {}", label, list.set));
        add(list, label, split.mazes[it->second]);
      }
      if (m.has("sha256") && m.string("sha256") != list.sha256.back()) {
        m.fail("sha256", fmt::format("{} has changed since the run recorded it (its SHA-256 is now {}){}",
                                     list.sources.back(), list.sha256.back(),
                                     list.set.empty() ? ""
                                                      : "; a generated maze's file records its measures, which "
                                                        "this evonav makes anew (min_clearance_cm, turns): use the "
                                                        "evonav that made the run for this folder"));
      }
    }
    return list;
  }
  if (!v.is_array() || v.empty()) f.fail(key, "expected \"SETFILE:SPLIT\" or a non-empty array of maze files");
  std::vector<std::string> files;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_string() || v[i].get<std::string>().empty()) {
      f.fail(key, fmt::format("item {} is not a maze file path", i));
    }
    files.push_back(v[i].get<std::string>());
  }
  if (near_file.empty()) return maze_list_of_files(files, radius);
  for (std::size_t i = 0; i < files.size(); ++i)
    add(list, files[i], load_listed_maze(files[i], radius, near_file, fmt::format("{}[{}]", where, i)));
  return list;
}

nlohmann::json to_json(const MazeList& list) {
  nlohmann::json j;
  if (!list.set.empty()) j["set"] = list.set;
  j["mazes"] = nlohmann::json::array();
  for (std::size_t i = 0; i < list.size(); ++i) {
    j["mazes"].push_back({{list.set.empty() ? "path" : "label", list.sources[i]}, {"sha256", list.sha256[i]}});
  }
  return j;
}

void check_disjoint(const std::vector<Maze>& training, const MazeList& validation, const std::string& where) {
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < training.size(); ++i) seen.emplace(geometry_hash(training[i]), i);
  for (std::size_t i = 0; i < validation.size(); ++i) {
    const auto it = seen.find(geometry_hash(validation.mazes[i]));
    if (it != seen.end()) {
      throw InputError(fmt::format(
          "{}: validation maze {} has the layout of training maze {} ('{}'); a validation set must not overlap the "
          "training set",
          where, validation.sources[i], it->second, training[it->second].name));
    }
  }
}

}  // namespace evonav::mazes
