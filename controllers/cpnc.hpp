// Counter-Propagation Neuro-Controller (SPEC 5, paper 2.2): a Kohonen layer of n prototypes W_j of the
// 16 inputs and a Grossberg layer G_j (one weight per wheel) per neuron.
//   winner j* = argmin_j ||x - W_j|| (A10: ties to the lowest index; dot-product rule argmax_j x.W_j as a switch)
//   wheels    = sigma(s G[j*]) - 0.5, per wheel
// Lifetime learning (Interact #a): at step j the winner moves toward x, W_j* += alpha_j (x - W_j*),
// alpha_j = alpha0 exp(-j / tau) (A11), clamped to [0, 1]; winner-take-all, no neighbours.
#pragma once

#include "controllers/kind.hpp"
#include "controllers/layout.hpp"

#include <vector>

namespace evonav::controllers {

class Cpnc final : public Controller {
 public:
  Cpnc(std::span<const double> genes, const ControllerParams& params);
  Wheels act(const Inputs& x) override;
  void learn(const Inputs& x, int step) override;
  int last_class() const override { return winner_; }
  void learnt_genes(std::span<double> genes) const override;

  // The winning neuron for x under the current first layer.
  int winner(const Inputs& x) const;
  // Learning rate at step j.
  double rate(int step) const;
  const std::vector<double>& genes() const { return genes_; }

 private:
  Layout layout_;
  ControllerParams params_;
  std::vector<double> genes_;
  int winner_ = -1;
};

std::unique_ptr<ControllerKind> make_cpnc_kind();

}  // namespace evonav::controllers
