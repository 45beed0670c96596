// The names an enum's values have in files and on the command line. Each enum has one table, beside the enum, and
// every reader looks names up here, so a name is written once and an unknown name always gets the same message.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace evonav::io {

template <class E, std::size_t N>
using EnumNames = std::array<std::pair<E, std::string_view>, N>;

// Switches written "on" / "off" in files.
inline constexpr EnumNames<bool, 2> kOnOffNames{{{false, "off"}, {true, "on"}}};

template <class E, std::size_t N>
std::string name_of(const EnumNames<E, N>& names, E v) {
  for (const auto& [value, name] : names) {
    if (value == v) return std::string(name);
  }
  return "?";
}

template <class E, std::size_t N>
std::optional<E> find_value(const EnumNames<E, N>& names, std::string_view s) {
  for (const auto& [value, name] : names) {
    if (name == s) return value;
  }
  return std::nullopt;
}

// "a, b, c": the allowed names in table order.
template <class E, std::size_t N>
std::string allowed_names(const EnumNames<E, N>& names) {
  std::string out;
  for (const auto& [value, name] : names) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

// "'x' is unknown (allowed: a, b)".
template <class E, std::size_t N>
std::string unknown_name(const EnumNames<E, N>& names, std::string_view s) {
  return "'" + std::string(s) + "' is unknown (allowed: " + allowed_names(names) + ")";
}

// The value named s; throws std::invalid_argument "WHAT 'x' is unknown (allowed: a, b)" otherwise.
template <class E, std::size_t N>
E value_of(const EnumNames<E, N>& names, std::string_view s, std::string_view what) {
  if (const auto v = find_value(names, s)) return *v;
  throw std::invalid_argument(std::string(what) + " " + unknown_name(names, s));
}

}  // namespace evonav::io
