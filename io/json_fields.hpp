// Reading hand-edited JSON with messages that name the file, the field and what is allowed
// ("FILE: FIELD: reason"). Every layer that reads a file uses it; InputError is the project's bad-input error.
#pragma once

#include "io/enum_names.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace evonav::io {

// " (did you mean 'X'?)" for the allowed name nearest to `name` in edits (insertions, deletions, substitutions and
// swaps of neighbours), when it is near enough to be a typo of it (at most a third of its letters, at least one);
// else "".
std::string did_you_mean(const std::string& name, const std::vector<std::string>& allowed);

// Bad user input (file, field or value). The CLI reports what() and exits with code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A view of one JSON object inside a file, with typed, range-checked accessors.
class JsonFields {
 public:
  // `where` is the path of this object inside the file ("" for the root, "starts[2]" ...).
  JsonFields(const nlohmann::json& object, std::string file, std::string where = "");

  bool has(const std::string& key) const;
  const nlohmann::json& require(const std::string& key) const;
  // A finite number in [lo, hi].
  double number(const std::string& key, double lo, double hi) const;
  double number_or(const std::string& key, double fallback, double lo, double hi) const;
  // An integer in [lo, hi].
  long long integer(const std::string& key, long long lo, long long hi) const;
  long long integer_or(const std::string& key, long long fallback, long long lo, long long hi) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  // A non-negative integer of the full 64-bit range (seeds).
  std::uint64_t unsigned_or(const std::string& key, std::uint64_t fallback) const;
  std::string string(const std::string& key) const;
  std::string string_or(const std::string& key, const std::string& fallback) const;
  // A file path: a string that is not empty.
  std::string path(const std::string& key) const;
  std::string path_or(const std::string& key, const std::string& fallback) const;
  // The sub-object `key`, as a JsonFields.
  JsonFields object(const std::string& key) const;
  // Rejects keys not in `known` (catches typos in hand-edited files).
  void only(std::initializer_list<const char*> known) const;
  void only(const std::vector<std::string>& known) const;

  // "FILE: FIELD" for the field `key` of this object.
  std::string field(const std::string& key) const;
  // The value of a string field named in `names` (fallback if absent); fails naming the field and the allowed names.
  template <class E, std::size_t N>
  E choice(const std::string& key, const EnumNames<E, N>& names, E fallback) const {
    if (!has(key)) return fallback;
    const std::string s = string(key);
    if (const auto v = find_value(names, s)) return *v;
    fail(key, unknown_name(names, s));
  }
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;

  const nlohmann::json& json() const { return object_; }
  const std::string& file() const { return file_; }

 private:
  const nlohmann::json& object_;
  std::string file_;
  std::string where_;
};

// The fields where `given` and `stored` differ, by dotted path with both values ("runs: 3 given, 5 in the folder"),
// at most `most` of them and then "; and N more": what a refusal to continue a folder of other settings names.
std::string differing_fields(const nlohmann::json& given, const nlohmann::json& stored, std::size_t most = 4);

// Checks that `value` is a finite number; `what` names it ("FILE: FIELD").
double finite_number(const nlohmann::json& value, const std::string& what);
// The JSON type name for messages ("string", "array", ...).
std::string type_name(const nlohmann::json& value);
// A value for messages: a scalar as written, an array or object as its type and its first 80 characters.
std::string preview(const nlohmann::json& value);

}  // namespace evonav::io
