// The kind of a hand-designed baseline C whose parameters are its genes: C::kGenes genes within C::bounds(), the
// built-in C::defaults() (`evonav test --baseline`), no learning and no other parameters.
#pragma once

#include "controllers/kind.hpp"

#include <stdexcept>
#include <string>

namespace evonav::controllers {

template <class C>
class BaselineKind final : public ControllerKind {
 public:
  explicit BaselineKind(std::string name) : name_(std::move(name)) {}
  std::string name() const override { return name_; }
  int gene_count(const ControllerParams&) const override { return C::kGenes; }
  std::vector<GeneBounds> bounds(const ControllerParams&) const override {
    const auto b = C::bounds();
    return {b.begin(), b.end()};
  }
  std::unique_ptr<Controller> build(std::span<const double> genes, const ControllerParams&) const override {
    if (genes.size() != C::kGenes)
      throw std::invalid_argument(name_ + ": expected " + std::to_string(C::kGenes) + " genes");
    return std::make_unique<C>(genes);
  }
  std::vector<double> default_genes(const ControllerParams&) const override {
    const auto d = C::defaults();
    return {d.begin(), d.end()};
  }
  void check(const ControllerParams&) const override {}  // no parameters besides its genes
  ControllerParams used_params(const ControllerParams&) const override { return {}; }

 private:
  std::string name_;
};

}  // namespace evonav::controllers
