#include "io/json_fields.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

namespace evonav::io {

std::string type_name(const nlohmann::json& value) { return value.type_name(); }

std::string preview(const nlohmann::json& value) {
  // Scalars as written; arrays and objects by type, with at most 80 characters of their text.
  if (!value.is_structured()) return value.dump();
  std::string text = value.dump();
  if (text.size() > 80) text = text.substr(0, 80) + "...";
  return fmt::format("{} {}", value.type_name(), text);
}

double finite_number(const nlohmann::json& value, const std::string& what) {
  if (!value.is_number()) throw InputError(fmt::format("{}: expected a number, got {}", what, type_name(value)));
  const double v = value.get<double>();
  if (!std::isfinite(v)) throw InputError(fmt::format("{}: expected a finite number, got {}", what, v));
  return v;
}

JsonFields::JsonFields(const nlohmann::json& object, std::string file, std::string where)
    : object_(object), file_(std::move(file)), where_(std::move(where)) {
  if (!object_.is_object()) {
    throw InputError(fmt::format("{}: {}: expected an object, got {}", file_, where_.empty() ? "(top level)" : where_,
                                 type_name(object_)));
  }
}

std::string JsonFields::field(const std::string& key) const {
  return fmt::format("{}: {}", file_, where_.empty() ? key : where_ + "." + key);
}

void JsonFields::fail(const std::string& key, const std::string& reason) const {
  throw InputError(fmt::format("{}: {}", field(key), reason));
}

bool JsonFields::has(const std::string& key) const { return object_.contains(key); }

const nlohmann::json& JsonFields::require(const std::string& key) const {
  const auto it = object_.find(key);
  if (it == object_.end()) fail(key, "missing field");
  return *it;
}

double JsonFields::number(const std::string& key, double lo, double hi) const {
  const double v = finite_number(require(key), field(key));
  if (v < lo || v > hi) fail(key, fmt::format("{} is out of range, allowed [{}, {}]", v, lo, hi));
  return v;
}

double JsonFields::number_or(const std::string& key, double fallback, double lo, double hi) const {
  return has(key) ? number(key, lo, hi) : fallback;
}

long long JsonFields::integer(const std::string& key, long long lo, long long hi) const {
  const auto& v = require(key);
  if (!v.is_number_integer()) fail(key, fmt::format("expected an integer, got {}", preview(v)));
  // Unsigned values above the signed range come back negative from get<long long>(); treat as huge.
  if (v.is_number_unsigned() && v.get<unsigned long long>() > static_cast<unsigned long long>(hi)) {
    fail(key, fmt::format("{} is out of range, allowed [{}, {}]", preview(v), lo, hi));
  }
  const long long i = v.get<long long>();
  if (i < lo || i > hi) fail(key, fmt::format("{} is out of range, allowed [{}, {}]", i, lo, hi));
  return i;
}

long long JsonFields::integer_or(const std::string& key, long long fallback, long long lo, long long hi) const {
  return has(key) ? integer(key, lo, hi) : fallback;
}

std::uint64_t JsonFields::unsigned_or(const std::string& key, std::uint64_t fallback) const {
  if (!has(key)) return fallback;
  const auto& v = object_.at(key);
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<long long>() >= 0)) {
    fail(key, fmt::format("expected a non-negative integer, got {}", preview(v)));
  }
  return v.get<std::uint64_t>();
}

bool JsonFields::boolean_or(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const auto& v = object_.at(key);
  if (!v.is_boolean()) fail(key, fmt::format("expected true or false, got {}", preview(v)));
  return v.get<bool>();
}

std::string JsonFields::string(const std::string& key) const {
  const auto& v = require(key);
  if (!v.is_string()) fail(key, fmt::format("expected a string, got {}", type_name(v)));
  return v.get<std::string>();
}

std::string JsonFields::path(const std::string& key) const {
  std::string p = string(key);
  if (p.empty()) fail(key, "an empty path (expected a file path)");
  return p;
}

std::string JsonFields::path_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? path(key) : fallback;
}

std::string JsonFields::string_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

JsonFields JsonFields::object(const std::string& key) const {
  return JsonFields(require(key), file_, where_.empty() ? key : where_ + "." + key);
}

void JsonFields::only(std::initializer_list<const char*> known) const {
  only(std::vector<std::string>(known.begin(), known.end()));
}

void JsonFields::only(const std::vector<std::string>& known) const {
  for (const auto& [key, value] : object_.items()) {
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      fail(key, fmt::format("unknown field{} (allowed: {})", did_you_mean(key, known), fmt::join(known, ", ")));
    }
  }
}

std::string did_you_mean(const std::string& name, const std::vector<std::string>& allowed) {
  // Optimal string alignment distance, row by row.
  const auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
        d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
        if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
          d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
    return d[a.size()][b.size()];
  };
  std::string best;
  std::size_t best_d = static_cast<std::size_t>(-1);
  for (const auto& k : allowed) {
    const auto dk = distance(name, k);
    if (dk < best_d) best_d = dk, best = k;
  }
  const std::size_t limit = std::max<std::size_t>(1, name.size() / 3);
  return !best.empty() && best_d <= limit && best_d < name.size() ? fmt::format(" (did you mean '{}'?)", best) : "";
}

namespace {

void collect_differences(const nlohmann::json& a, const nlohmann::json& b, const std::string& path,
                         std::vector<std::string>& out) {
  if (a == b) return;
  const auto name = [&](const std::string& key) { return path.empty() ? key : path + "." + key; };
  if (a.is_object() && b.is_object()) {
    for (const auto& [key, value] : a.items()) {
      if (b.contains(key)) {
        collect_differences(value, b.at(key), name(key), out);
      } else {
        out.push_back(fmt::format("{}: {} given, absent in the folder", name(key), preview(value)));
      }
    }
    for (const auto& [key, value] : b.items()) {
      if (!a.contains(key)) out.push_back(fmt::format("{}: absent here, {} in the folder", name(key), preview(value)));
    }
    return;
  }
  out.push_back(fmt::format("{}: {} given, {} in the folder", path.empty() ? "(the whole file)" : path, preview(a),
                            preview(b)));
}

}  // namespace

std::string differing_fields(const nlohmann::json& given, const nlohmann::json& stored, std::size_t most) {
  std::vector<std::string> all;
  collect_differences(given, stored, "", all);
  std::string out;
  for (std::size_t i = 0; i < all.size() && i < most; ++i) out += (i ? "; " : "") + all[i];
  if (all.size() > most) out += fmt::format("; and {} more", all.size() - most);
  return out;
}

}  // namespace evonav::io
