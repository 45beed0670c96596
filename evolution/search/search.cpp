#include "evolution/search/search.hpp"

namespace evonav::evolution {

SearchRegistry::SearchRegistry() : Registry("algorithm") {
  add(make_openai_es());
  add(make_novelty());
}

SearchRegistry& SearchRegistry::instance() {
  static SearchRegistry registry;  // thread-safe initialisation
  return registry;
}

}  // namespace evonav::evolution
