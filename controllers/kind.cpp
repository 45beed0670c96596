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

}  // namespace evonav::controllers
