// Plug-ins by name: the controller kinds (controllers/kind.hpp) and the objectives (engine/objectives.hpp) are each a
// Registry of their interface, so adding one and finding one by name behave, and fail, the same way.
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace evonav::io {

template <class T>
class Registry {
 public:
  // Adds an item under its name(); throws std::invalid_argument "WHAT 'n' exists" if the name is taken.
  void add(std::unique_ptr<T> item) {
    const std::string n = item->name();
    if (!items_.emplace(n, std::move(item)).second) throw std::invalid_argument(what_ + " '" + n + "' exists");
    added_.push_back(n);
  }
  const T* find(const std::string& name) const {
    const auto it = items_.find(name);
    return it == items_.end() ? nullptr : it->second.get();
  }
  // The item called `name`; throws std::invalid_argument "unknown WHAT 'n' (known: ...)".
  const T& get(const std::string& name) const {
    if (const T* item = find(name)) return *item;
    throw std::invalid_argument("unknown " + what_ + " '" + name + "' (known: " + known() + ")");
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& [n, item] : items_) out.push_back(n);
    return out;
  }
  // The names in the order they were added.
  const std::vector<std::string>& added() const { return added_; }
  // The names, comma-separated, for messages.
  std::string known() const {
    std::string out;
    for (const auto& [n, item] : items_) out += (out.empty() ? "" : ", ") + n;
    return out;
  }

 protected:
  explicit Registry(std::string what) : what_(std::move(what)) {}

 private:
  std::string what_;
  std::map<std::string, std::unique_ptr<T>> items_;
  std::vector<std::string> added_;
};

}  // namespace evonav::io
