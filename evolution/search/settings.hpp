// A search algorithm's settings. Each algorithm declares its own in its file (name, default, allowed range or names,
// a line of doc), as pagmo2's algorithms take theirs in their constructors; the run config holds their values under
// the same flat keys (es_sigma, novelty_k, ...), and its reader, writer, `config defaults`, `config algorithms` and
// the no-effect warning all take the declarations from the algorithms.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace evonav::io {
class JsonFields;
}

namespace evonav::evolution {

struct SearchSetting {
  enum class Type { number, integer, boolean, choice };
  std::string name;
  Type type = Type::number;
  double value = 0.0;                // the default (number, integer; boolean 0 or 1)
  double lo = 0.0, hi = 0.0;         // the allowed range (number, integer)
  std::vector<std::string> choices;  // choice: the allowed names, the first the default
  std::string doc;
  // Written to a config only when it differs from its default: a setting declared after configs were first hashed,
  // so that the configs made before it keep their bytes and hashes.
  bool only_when_changed = false;

  static SearchSetting number(std::string name, double value, double lo, double hi, std::string doc);
  static SearchSetting integer(std::string name, int value, int lo, int hi, std::string doc);
  static SearchSetting boolean(std::string name, bool value, std::string doc);
  static SearchSetting choice(std::string name, std::vector<std::string> choices, std::string doc);
  // "0.05 (1e-06..10)", "15 (1..10000)", "false", "final_position (final_position, wall_and_heading)"
  std::string allowed() const;
  // This setting, written only when changed.
  SearchSetting written_when_changed() && {
    only_when_changed = true;
    return std::move(*this);
  }
};

// The values of settings by name. Reading a name that holds no value is a program error (std::logic_error); the
// functions below take a declared setting's default where the values hold none (a config made before an algorithm
// was registered).
class SearchSettings {
 public:
  bool has(const std::string& name) const { return numbers_.count(name) > 0 || choices_.count(name) > 0; }
  double number(const std::string& name) const;
  int integer(const std::string& name) const;
  bool flag(const std::string& name) const;
  const std::string& choice(const std::string& name) const;
  void set(const std::string& name, double value);
  void set(const std::string& name, const std::string& value);
  void set_flag(const std::string& name, bool value) { set(name, value ? 1.0 : 0.0); }
  // Each declaration's default (the first of a name, where several algorithms declare it).
  static SearchSettings defaults(const std::vector<SearchSetting>& declared);
  bool operator==(const SearchSettings&) const = default;

 private:
  std::map<std::string, double> numbers_;
  std::map<std::string, std::string> choices_;
};

// Every declared setting's value as a config field of its type (number, integer, boolean, string); a setting
// written only when changed is left out at its default unless `every` (`config defaults`).
void put_settings(nlohmann::json& j, const std::vector<SearchSetting>& declared, const SearchSettings& values,
                  bool every = false);
// Each declared setting the object holds, checked against its range or names (io::InputError naming the field).
void read_settings(const io::JsonFields& f, const std::vector<SearchSetting>& declared, SearchSettings& values);
// Whether the setting's value differs from its default.
bool changed(const SearchSetting& s, const SearchSettings& values);
// "name" or, for a choice, "name=value": how a warning names the setting.
std::string setting_label(const SearchSetting& s, const SearchSettings& values);

}  // namespace evonav::evolution
