#include "controllers/kind.hpp"

#include "controllers/cpnc.hpp"
#include "controllers/ffnc.hpp"

#include <array>
#include <stdexcept>

namespace evonav::controllers {

void ControllerKind::check(const ControllerParams& p) const {
  if (p.neurons < 1 || p.neurons > 1000) {
    throw std::invalid_argument("neurons = " + std::to_string(p.neurons) + " is out of range, allowed 1..1000");
  }
}

KindRegistry::KindRegistry() {
  add(make_cpnc_kind());
  add(make_ffnc_kind());
}

KindRegistry& KindRegistry::instance() {
  static KindRegistry registry;  // thread-safe initialisation
  return registry;
}

void KindRegistry::add(std::unique_ptr<ControllerKind> kind) {
  const std::string n = kind->name();
  if (!kinds_.emplace(n, std::move(kind)).second) throw std::invalid_argument("controller kind '" + n + "' exists");
}

const ControllerKind* KindRegistry::find(const std::string& name) const {
  const auto it = kinds_.find(name);
  return it == kinds_.end() ? nullptr : it->second.get();
}

const ControllerKind& KindRegistry::get(const std::string& name) const {
  if (const auto* k = find(name)) return *k;
  throw std::invalid_argument("unknown controller kind '" + name + "' (known: " + known() + ")");
}

std::string KindRegistry::known() const {
  std::string out;
  for (const auto& n : names()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::vector<std::string> KindRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& [n, k] : kinds_) out.push_back(n);
  return out;
}

namespace {

// The names of an enum's values, in order; from_string finds a name or throws naming the allowed ones.
template <typename E, std::size_t N>
E from_name(const std::array<const char*, N>& names, const std::string& s, const char* what) {
  std::string allowed;
  for (std::size_t i = 0; i < N; ++i) {
    if (s == names[i]) return static_cast<E>(i);
    allowed += (i ? ", " : "") + std::string(names[i]);
  }
  throw std::invalid_argument(std::string(what) + " '" + s + "' is unknown (allowed: " + allowed + ")");
}

constexpr std::array<const char*, 3> kWinner = {"euclidean", "dot", "conscience"};
constexpr std::array<const char*, 3> kInit = {"uniform", "sampled", "small"};
constexpr std::array<const char*, 2> kNormalise = {"none", "unit"};
constexpr std::array<const char*, 2> kAlpha = {"episode", "lifetime"};
constexpr std::array<const char*, 3> kNeighbourhood = {"none", "ring", "grid"};

}  // namespace

std::string to_string(WinnerRule v) { return kWinner[static_cast<std::size_t>(v)]; }
std::string to_string(KohonenInit v) { return kInit[static_cast<std::size_t>(v)]; }
std::string to_string(Normalise v) { return kNormalise[static_cast<std::size_t>(v)]; }
std::string to_string(AlphaSchedule v) { return kAlpha[static_cast<std::size_t>(v)]; }
std::string to_string(Neighbourhood v) { return kNeighbourhood[static_cast<std::size_t>(v)]; }

WinnerRule winner_rule_from_string(const std::string& s) { return from_name<WinnerRule>(kWinner, s, "winner rule"); }
KohonenInit kohonen_init_from_string(const std::string& s) { return from_name<KohonenInit>(kInit, s, "kohonen_init"); }
Normalise normalise_from_string(const std::string& s) { return from_name<Normalise>(kNormalise, s, "normalise"); }
AlphaSchedule alpha_schedule_from_string(const std::string& s) {
  return from_name<AlphaSchedule>(kAlpha, s, "alpha_schedule");
}
Neighbourhood neighbourhood_from_string(const std::string& s) {
  return from_name<Neighbourhood>(kNeighbourhood, s, "neighbourhood");
}

std::string to_string(KohonenCrossover mode) {
  switch (mode) {
    case KohonenCrossover::sbx: return "sbx";
    case KohonenCrossover::keep: return "keep";
    case KohonenCrossover::swap: return "swap";
  }
  return "?";
}

KohonenCrossover kohonen_crossover_from_string(const std::string& s) {
  if (s == "sbx") return KohonenCrossover::sbx;
  if (s == "keep") return KohonenCrossover::keep;
  if (s == "swap") return KohonenCrossover::swap;
  throw std::invalid_argument("kohonen_crossover '" + s + "' is unknown (allowed: sbx, keep, swap)");
}

}  // namespace evonav::controllers
