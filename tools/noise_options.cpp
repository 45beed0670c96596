#include "tools/noise_options.hpp"

#include "io/json_fields.hpp"
#include "tools/cli_common.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace evonav::tools {

using io::InputError;

namespace {

double parse_number(const std::string& text, const std::string& what) { return parse_numbers(text, what, 1).front(); }

}  // namespace

// The setting of noise channel `name` (ir, target, wheel, dropout), or nullptr for another name.
double* noise_channel(engine::RobotNoise& n, const std::string& name) {
  return name == "ir"        ? &n.ir
         : name == "target"  ? &n.target
         : name == "wheel"   ? &n.wheel
         : name == "dropout" ? &n.dropout
                             : nullptr;
}

// --noise: "none", or channel=sigma pairs (ir, target, wheel, dropout) joined by commas; channels not named are 0.
engine::RobotNoise parse_noise(const std::string& text) {
  engine::RobotNoise n;
  if (text == "none") return n;
  std::size_t at = 0;
  while (at <= text.size()) {
    const auto end = std::min(text.find(',', at), text.size());
    const auto item = text.substr(at, end - at);
    const auto eq = item.find('=');
    const auto name = item.substr(0, eq);
    double* slot = noise_channel(n, name);
    if (eq == std::string::npos) {
      throw InputError(fmt::format(
          "--noise {}: '{}' is not CHANNEL=SIGMA (channels: ir, target, wheel, dropout; or 'none')", text, item));
    }
    if (slot == nullptr) {
      throw InputError(fmt::format("--noise {}: unknown channel '{}'{} (channels: ir, target, wheel, dropout)", text,
                                   name, io::did_you_mean(name, {"ir", "target", "wheel", "dropout"})));
    }
    *slot = parse_number(item.substr(eq + 1), fmt::format("--noise {}", name));
    if (!(*slot >= 0.0 && *slot <= 1.0)) {
      throw InputError(fmt::format("--noise {}: {} is out of range (allowed 0..1)", name, *slot));
    }
    at = end + 1;
  }
  return n;
}

Sweep parse_sweep(const std::string& text) {
  const auto eq = text.find('=');
  Sweep s;
  s.channel = text.substr(0, eq);
  const auto range = eq == std::string::npos ? "" : text.substr(eq + 1);
  const auto c1 = range.find(':'), c2 = range.find(':', c1 == std::string::npos ? c1 : c1 + 1);
  engine::RobotNoise probe;
  if (eq == std::string::npos || c1 == std::string::npos || c2 == std::string::npos ||
      noise_channel(probe, s.channel) == nullptr) {
    throw InputError(fmt::format(
        "--noise-sweep {}: expected CHANNEL=LO:HI:N with CHANNEL one of ir, target, wheel, dropout (e.g. ir=0:0.1:5)",
        text));
  }
  const double lo = parse_number(range.substr(0, c1), "--noise-sweep LO");
  const double hi = parse_number(range.substr(c1 + 1, c2 - c1 - 1), "--noise-sweep HI");
  const double n = parse_number(range.substr(c2 + 1), "--noise-sweep N");
  if (!(lo >= 0.0 && hi <= 1.0 && lo <= hi) || n < 2 || n > 100 || n != std::floor(n)) {
    throw InputError(fmt::format("--noise-sweep {}: allowed 0 <= LO <= HI <= 1 and N a whole number in 2..100", text));
  }
  for (int i = 0; i < static_cast<int>(n); ++i) s.levels.push_back(lo + (hi - lo) * i / (n - 1));
  return s;
}

}  // namespace evonav::tools
