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

// Class matching of the phase-2 crossover (paper 3.5, Figure 5): the neurons of parent 1, taken in `order`, are
// each matched to the nearest (Euclidean on Kohonen vectors, ties to the lowest index) not yet matched neuron of
// parent 2. Returns match[i] = the neuron of parent 2 matched to neuron i of parent 1.
std::vector<int> match_classes(std::span<const double> parent1, std::span<const double> parent2, const Layout& layout,
                               const std::vector<int>& order);

// The CPNC crossover (the kind's hook).
//   phase 1 (EA#1): with the given probability, SBX on every Grossberg weight paired by neuron index and on the
//     slope (A14); the Kohonen layers are copied (child 1 from parent 1, child 2 from parent 2).
//   phase 2 (EA#2): neurons are class-matched in a random order; each matched pair is crossed with the given
//     probability: SBX on its Grossberg weights and, per params.kohonen_crossover (A16), SBX on / swap of / no
//     change to its Kohonen vectors. The slope is SBX-crossed in every call. Child 1 keeps parent 1's neuron
//     order, child 2 parent 2's.
void cpnc_crossover(const ControllerParams& params, CrossoverCall& call, CrossoverOps& ops);

std::unique_ptr<ControllerKind> make_cpnc_kind();

}  // namespace evonav::controllers
