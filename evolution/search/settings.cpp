#include "evolution/search/settings.hpp"

#include "io/json_fields.hpp"
#include "io/number.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <stdexcept>

namespace evonav::evolution {

SearchSetting SearchSetting::number(std::string name, double value, double lo, double hi, std::string doc) {
  return {std::move(name), Type::number, value, lo, hi, {}, std::move(doc)};
}

SearchSetting SearchSetting::integer(std::string name, int value, int lo, int hi, std::string doc) {
  SearchSetting s{std::move(name), Type::integer, static_cast<double>(value), 0.0, 0.0, {}, std::move(doc)};
  s.lo = lo;
  s.hi = hi;
  return s;
}

SearchSetting SearchSetting::boolean(std::string name, bool value, std::string doc) {
  return {std::move(name), Type::boolean, value ? 1.0 : 0.0, 0.0, 1.0, {}, std::move(doc)};
}

SearchSetting SearchSetting::choice(std::string name, std::vector<std::string> choices, std::string doc) {
  return {std::move(name), Type::choice, 0.0, 0.0, 0.0, std::move(choices), std::move(doc)};
}

std::string SearchSetting::allowed() const {
  switch (type) {
    case Type::number: return fmt::format("{} ({}..{})", io::number(value), io::number(lo), io::number(hi));
    case Type::integer:
      return fmt::format("{} ({}..{})", static_cast<long long>(value), static_cast<long long>(lo),
                         static_cast<long long>(hi));
    case Type::boolean: return value != 0.0 ? "true" : "false";
    case Type::choice: return fmt::format("{} ({})", choices.front(), fmt::join(choices, ", "));
  }
  return "";
}

double SearchSettings::number(const std::string& name) const {
  const auto it = numbers_.find(name);
  if (it == numbers_.end()) throw std::logic_error("search setting '" + name + "' is not declared");
  return it->second;
}

int SearchSettings::integer(const std::string& name) const { return static_cast<int>(number(name)); }

bool SearchSettings::flag(const std::string& name) const { return number(name) != 0.0; }

const std::string& SearchSettings::choice(const std::string& name) const {
  const auto it = choices_.find(name);
  if (it == choices_.end()) throw std::logic_error("search setting '" + name + "' is not declared");
  return it->second;
}

void SearchSettings::set(const std::string& name, double value) { numbers_[name] = value; }

void SearchSettings::set(const std::string& name, const std::string& value) { choices_[name] = value; }

namespace {

// `d`'s default into `values` where they hold no value of it.
void fill_default(const SearchSetting& d, SearchSettings& values) {
  if (values.has(d.name)) return;
  if (d.type == SearchSetting::Type::choice) {
    values.set(d.name, d.choices.front());
  } else {
    values.set(d.name, d.value);
  }
}

}  // namespace

SearchSettings SearchSettings::defaults(const std::vector<SearchSetting>& declared) {
  SearchSettings s;
  for (const auto& d : declared) fill_default(d, s);
  return s;
}

void put_settings(nlohmann::json& j, const std::vector<SearchSetting>& declared, const SearchSettings& given,
                  bool every) {
  SearchSettings values = given;
  for (const auto& d : declared) {
    fill_default(d, values);
    if (d.only_when_changed && !every && !changed(d, values)) continue;
    switch (d.type) {
      case SearchSetting::Type::number: j[d.name] = values.number(d.name); break;
      case SearchSetting::Type::integer: j[d.name] = values.integer(d.name); break;
      case SearchSetting::Type::boolean: j[d.name] = values.flag(d.name); break;
      case SearchSetting::Type::choice: j[d.name] = values.choice(d.name); break;
    }
  }
}

void read_settings(const io::JsonFields& f, const std::vector<SearchSetting>& declared, SearchSettings& values) {
  for (const auto& d : declared) {
    fill_default(d, values);
    switch (d.type) {
      case SearchSetting::Type::number:
        values.set(d.name, f.number_or(d.name, values.number(d.name), d.lo, d.hi));
        break;
      case SearchSetting::Type::integer:
        values.set(d.name,
                   static_cast<double>(f.integer_or(d.name, values.integer(d.name), static_cast<long long>(d.lo),
                                                    static_cast<long long>(d.hi))));
        break;
      case SearchSetting::Type::boolean: values.set_flag(d.name, f.boolean_or(d.name, values.flag(d.name))); break;
      case SearchSetting::Type::choice: {
        const auto v = f.string_or(d.name, values.choice(d.name));
        if (std::find(d.choices.begin(), d.choices.end(), v) == d.choices.end()) {
          f.fail(d.name, fmt::format("'{}' is unknown (allowed: {})", v, fmt::join(d.choices, ", ")));
        }
        values.set(d.name, v);
        break;
      }
    }
  }
}

bool changed(const SearchSetting& s, const SearchSettings& values) {
  if (!values.has(s.name)) return false;  // at its default
  return s.type == SearchSetting::Type::choice ? values.choice(s.name) != s.choices.front()
                                               : values.number(s.name) != s.value;
}

std::string setting_label(const SearchSetting& s, const SearchSettings& values) {
  return s.type == SearchSetting::Type::choice ? fmt::format("{}={}", s.name, values.choice(s.name)) : s.name;
}

}  // namespace evonav::evolution
