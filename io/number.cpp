#include "io/number.hpp"

#include <charconv>

namespace evonav::io {

std::string number(double v) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

}  // namespace evonav::io
