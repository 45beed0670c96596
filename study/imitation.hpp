// Imitation of a teacher, to ask what a controller kind can hold apart from whether evolution finds it: data sets of
// readings labelled with the teacher's wheel speeds, the imitation loss, and the fitters that bring a student's genes
// down it.
// - `es`, any kind: CMA-ES (search/cmaes.cpp) over the kind's genes on the loss of a minibatch of demonstrations
//   (whole episodes, so that a recurrent student runs through them in order), the same minibatch for every sample of
//   a generation (stream ("imitate-batch", g)), keeping the best genes of any generation on the whole data set. No
//   episode is run.
// - `adam`, ffnc, elman and ctrnn: gradient descent with Adam (Kingma & Ba 2015) on the loss, the gradient written
//   out by hand (imitation_adam.cpp), through time for the recurrent kinds (truncated every `bptt` steps), each gene
//   kept within its bounds.
// - `rule`, cpnc: counter-propagation's own supervised rule (Hecht-Nielsen 1987) in batch form: the Kohonen layer by
//   competitive learning on the teacher's inputs (Lloyd iterations, the winner as the kind's switches choose it:
//   normalise, dot), from prototypes drawn among the inputs (stream "imitate-rule"); then the Grossberg layer as the
//   mean action of each class, through the sigmoid at the largest slope (kSlopeHi). The rule places prototypes by
//   input density, not by decisions.
// The student is frozen while the loss is taken (no lifetime learning), and every fitter is a pure function of its
// data and seed: the same bytes at any thread count.
#pragma once

#include "controllers/kind.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace evonav::study {

struct Labelled {
  controllers::Inputs x;
  controllers::Wheels y;  // the teacher's wheel speeds at x, clamped to the robot's range
};
// One episode's steps in order.
using Demonstration = std::vector<Labelled>;

struct ImitationData {
  std::vector<Demonstration> episodes;
  double max_wheel = 0.5;  // the robot's wheel range: the student's speeds are clamped to it, as the engine does
  std::size_t steps() const;
};

// The mean over every step of the squared error of the two wheel speeds, halved: (dl^2 + dr^2) / 2. The student
// starts each demonstration afresh (begin_episode) and acts on its readings in order. 0 for no steps.
double imitation_loss(const controllers::ControllerKind& kind, const controllers::ControllerParams& params,
                      std::span<const double> genes, const ImitationData& data);

inline constexpr const char* kFitters[] = {"es", "adam", "rule"};

struct FitOptions {
  std::string fitter = "es";
  std::uint64_t seed = 1;
  // es
  int generations = 200;
  int population = 0;        // 0: 4 + floor(3 ln genes), CMA-ES's default
  double sigma = 0.2;        // the first step size, in half-widths of each gene's bounds
  std::size_t batch = 4000;  // steps of a generation's minibatch (whole demonstrations, at least one)
  // adam
  int epochs = 100;
  double learning_rate = 0.01;
  std::size_t adam_batch = 64;  // ffnc: steps a gradient step averages
  std::size_t bptt = 20;        // elman: steps of a window of truncated backpropagation through time
  // rule
  int rule_iterations = 25;
};

// Throws io::InputError when `fitter` does not suit `kind` (adam: ffnc, elman, ctrnn; rule: cpnc only) or a number is
// out of range (naming it).
void check_fit(const FitOptions& o, const std::string& kind);

// The student's genes after fitting, from `start`: the previous fit's genes, or when empty genes uniform in the
// kind's initial bounds from stream "imitate-init" (the rule ignores it). es and adam never return genes worse on
// the whole data set than `start`.
std::vector<double> fit_imitation(const controllers::ControllerKind& kind, const controllers::ControllerParams& params,
                                  std::vector<double> start, const ImitationData& data, const FitOptions& options);

// The fitters behind fit_imitation.
std::vector<double> fit_by_es(const controllers::ControllerKind& kind, const controllers::ControllerParams& params,
                              std::vector<double> start, const ImitationData& data, const FitOptions& options);
std::vector<double> fit_by_adam(const controllers::ControllerKind& kind, const controllers::ControllerParams& params,
                                std::vector<double> start, const ImitationData& data, const FitOptions& options);
// The gradient of the loss summed over the steps of `steps` (not their mean) for the genes of an ffnc, elman or
// ctrnn `kind`, from a zero state, truncated every `bptt` steps.
std::vector<double> imitation_gradient(const std::string& kind, const controllers::ControllerParams& params,
                                       std::span<const double> genes, const Demonstration& steps, std::size_t bptt);
std::vector<double> fit_cpnc_by_rule(const controllers::ControllerParams& params, const ImitationData& data,
                                     const FitOptions& options);

}  // namespace evonav::study
