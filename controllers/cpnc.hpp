// Counter-Propagation Neuro-Controller (SPEC 5, paper 2.2): a Kohonen layer of n prototypes W_j of the
// 16 inputs and a Grossberg layer G_j (one weight per wheel) per neuron.
//   winner j* = argmin_j ||x - W_j|| (A10: ties to the lowest index; dot-product rule argmax_j x.W_j as a switch)
//   wheels    = sigma(s G[j*]) - 0.5, per wheel
// Lifetime learning (Interact #a): at step j the winner moves toward x, W_j* += alpha_j (x - W_j*),
// alpha_j = alpha0 exp(-j / tau) (A11), clamped to [0, 1]; winner-take-all, no neighbours.
// Switches of SPEC 10 (defaults keep the above):
//   A21 normalise = unit: x and every W_j are scaled to unit length before the competition; a zero input goes
//     to the neuron whose stored prototype has the smallest norm, and teaches nothing. Learning renormalises.
//   A22 winner = conscience (DeSieno 1988), during learning episodes only: running win frequencies p_j
//     (p_j = 1/n at the episode start, p_j += beta (y_j - p_j) with y_j = 1 for the plain Euclidean winner),
//     bias b_j = C (1/n - p_j), and the neuron with the smallest ||x - W_j||^2 - b_j wins and learns.
//   A25 neighbourhood = ring | grid: every neuron j learns with the factor h = exp(-d(j, j*)^2 / (2 sigma^2)),
//     sigma = sigma0 exp(-step / tau); d is the ring distance, or the Euclidean distance on a ceil(sqrt(n))-wide
//     grid (3 x 3 for n = 9).
#pragma once

#include "controllers/kind.hpp"
#include "controllers/layout.hpp"
#include "io/lanes.hpp"

#include <vector>

namespace evonav::controllers {

class Cpnc final : public Controller {
 public:
  Cpnc(std::span<const double> genes, const ControllerParams& params);
  void begin_episode(bool learning) override;
  Wheels act(const Inputs& x) override;
  void learn(const Inputs& x, int step) override;
  int last_class() const override { return winner_; }
  int classes() const override { return layout_.neurons; }
  double last_distance() const override { return distance_; }
  void learnt_genes(std::span<double> genes) const override;

  // The winning neuron for x under the current first layer, without conscience (frozen episodes).
  int winner(const Inputs& x) const;
  // Learning rate at step j.
  double rate(int step) const;
  // The neighbourhood factor of neuron j when `winner` wins at step j (1 for the winner; 0 for others without
  // a neighbourhood).
  double neighbourhood_factor(int j, int winner, int step) const;
  // The current first layer and the rest of the genes (prototypes are unit vectors with normalise = unit).
  const std::vector<double>& genes() const { return genes_; }
  // The conscience's running win frequencies p_j (empty unless winner = conscience).
  const std::vector<double>& frequencies() const { return frequency_; }

  // prototypes_ is padded to a multiple of kBlock neurons: whole blocks of the winner search at either width.
  static constexpr int kBlock = 12;

 private:
  // The input as the first layer sees it (unit length with normalise = unit); `zero` tells a zero input there.
  Inputs seen(const Inputs& x, bool& zero) const;
  double distance2(const Inputs& v, int j) const;
  // The winner without conscience; with `distance2_out`, also its squared distance from v.
  int plain_winner(const Inputs& v, double* distance2_out = nullptr) const;
  Wheels wheels_of(int neuron) const;
  // Copies W_j into prototypes_ (after it changed).
  void copy_prototype(int j);

  Layout layout_;
  ControllerParams params_;
  std::vector<double> genes_;
  // The first layer again, input-major and padded to whole lanes: prototypes_[i * padded_ + j] = W_j[i] (a
  // subnormal W_j[i] as 0 for the Euclidean rule; see copy_prototype()).
  std::vector<double> prototypes_;
  int padded_ = 0;
  std::vector<Wheels> wheels_;  // each neuron's wheel speeds (the second layer does not learn)
  std::vector<double> frequency_;
  bool learning_ = false;
  int zero_winner_ = 0;
  int winner_ = -1;
  double distance_ = 0.0;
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
