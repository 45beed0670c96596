// Controller kinds (SPEC 5): what the engine and the evolution layer know of a controller type.
// A kind has a name, a gene count and per-gene bounds for given parameters, a builder (genes -> controller),
// optional lifetime learning, and optional hooks the evolution layer calls (which genes mutation may touch,
// a crossover of its own). Register a new kind with KindRegistry::add(); nothing else changes.
#pragma once

#include "controllers/controller.hpp"
#include "io/enum_names.hpp"
#include "io/registry.hpp"

#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace evonav::controllers {

// A10, A22: how the Kohonen winner is chosen. `conscience` is DeSieno's frequency-sensitive winner (during
// Interact #a only; frozen episodes take the Euclidean winner).
enum class WinnerRule { euclidean, dot, conscience };
inline constexpr io::EnumNames<WinnerRule, 3> kWinnerRuleNames{
    {{WinnerRule::euclidean, "euclidean"}, {WinnerRule::dot, "dot"}, {WinnerRule::conscience, "conscience"}}};
// A20: how the first random prototypes are drawn.
enum class KohonenInit { uniform, sampled, small };
inline constexpr io::EnumNames<KohonenInit, 3> kKohonenInitNames{
    {{KohonenInit::uniform, "uniform"}, {KohonenInit::sampled, "sampled"}, {KohonenInit::small, "small"}}};
// A21: whether inputs and prototypes are scaled to unit length (the classical counter-propagation network).
enum class Normalise { none, unit };
inline constexpr io::EnumNames<Normalise, 2> kNormaliseNames{{{Normalise::none, "none"}, {Normalise::unit, "unit"}}};
// A23: whether the learning rate's step counter restarts every Interact #a or runs over the individual's life.
enum class AlphaSchedule { episode, lifetime };
inline constexpr io::EnumNames<AlphaSchedule, 2> kAlphaScheduleNames{
    {{AlphaSchedule::episode, "episode"}, {AlphaSchedule::lifetime, "lifetime"}}};
// A25: which neurons learn besides the winner.
enum class Neighbourhood { none, ring, grid };
inline constexpr io::EnumNames<Neighbourhood, 3> kNeighbourhoodNames{
    {{Neighbourhood::none, "none"}, {Neighbourhood::ring, "ring"}, {Neighbourhood::grid, "grid"}}};
// A16: what the phase-2 class-matched crossover does to a matched pair's Kohonen vectors.
enum class KohonenCrossover { sbx, keep, swap };
inline constexpr io::EnumNames<KohonenCrossover, 3> kKohonenCrossoverNames{
    {{KohonenCrossover::sbx, "sbx"}, {KohonenCrossover::keep, "keep"}, {KohonenCrossover::swap, "swap"}}};

// Parameters of a kind. Each kind reads what it needs. Kinds added from outside keep theirs in `extra` (numbers)
// and `choices` (named switches, checked by the kind's check() against its io::EnumNames table); both are written
// in the JSON's "extra" object, and only when set, so they stay out of other kinds' files and hashes.
struct ControllerParams {
  int neurons = 9;                            // Kohonen / hidden neurons (paper: 9 are optimal)
  WinnerRule winner = WinnerRule::euclidean;  // A10 switch
  double alpha0 = 0.5;                        // A11: learning rate at step 0
  double tau = 50.0;                          // A11: decay constant in steps, alpha_j = alpha0 exp(-j / tau)
  bool lamarckian = true;                     // A12 switch: write the learnt first layer back into the genome
  KohonenCrossover kohonen_crossover = KohonenCrossover::sbx;  // A16 switch
  KohonenInit kohonen_init = KohonenInit::uniform;             // A20 switch
  double kohonen_init_eps = 0.1;                               // A20 `small`: prototypes uniform in [0, eps]
  Normalise normalise = Normalise::none;                       // A21 switch
  double conscience_c = 10.0;                                  // A22 `conscience`: bias factor C (DeSieno 1988)
  double conscience_beta = 0.01;                               // A22 `conscience`: rate of the running win frequency
  AlphaSchedule alpha_schedule = AlphaSchedule::episode;       // A23 switch
  bool kohonen_mutation = false;                               // A24 switch: polynomial mutation on the first layer too
  Neighbourhood neighbourhood = Neighbourhood::none;           // A25 switch
  double neighbourhood_sigma0 = 1.0;  // A25: Gaussian width at step 0 (in neurons), decays with tau
  std::map<std::string, double> extra;
  std::map<std::string, std::string> choices;
};

struct GeneBounds {
  double lo = 0.0;
  double hi = 0.0;
};

// Operators the evolution layer lends to a kind's crossover: its random stream and its bounded SBX.
class CrossoverOps {
 public:
  virtual ~CrossoverOps() = default;
  virtual double uniform() = 0;  // in [0, 1)
  // Bounded SBX on one pair of genes, in place (Deb's formula, the evolution layer's eta_c).
  virtual void sbx(double& a, double& b, double lo, double hi) = 0;
};

// One crossover of two parents. `phase` is the phase of the paper's two-phase procedure (1 or 2; kinds without
// phases ignore it); `probability` the configured crossover probability of that phase, which the kind applies
// as it sees fit (CPNC: per pair of parents in phase 1, per matched neuron pair in phase 2).
struct CrossoverCall {
  std::span<const double> parent1, parent2;
  std::span<double> child1, child2;  // enter as copies of parent1 and parent2
  int phase = 2;
  double probability = 1.0;
};

class ControllerKind {
 public:
  virtual ~ControllerKind() = default;
  virtual std::string name() const = 0;
  virtual int gene_count(const ControllerParams& p) const = 0;
  virtual std::vector<GeneBounds> bounds(const ControllerParams& p) const = 0;
  virtual std::unique_ptr<Controller> build(std::span<const double> genes, const ControllerParams& p) const = 0;
  // Whether the kind learns during an episode (then evaluations run Interact #a before #b).
  virtual bool learns() const { return false; }
  // A baseline's built-in genes (`evonav test --baseline NAME`); empty for a kind whose genes must be evolved.
  virtual std::vector<double> default_genes(const ControllerParams&) const { return {}; }
  // Bounds of the random initial genes (default: bounds()); e.g. A20 `small` starts prototypes near 0.
  virtual std::vector<GeneBounds> initial_bounds(const ControllerParams& p) const { return bounds(p); }
  // How many leading blocks of kInputs genes are input prototypes that the evolution layer should replace by
  // sensor vectors recorded in the maze (A20 `sampled`); 0 for none.
  virtual int sampled_prototypes(const ControllerParams&) const { return 0; }
  // Which genes mutation may change in `phase` (default: all).
  virtual std::vector<bool> mutable_genes(const ControllerParams& p, int /*phase*/) const {
    return std::vector<bool>(gene_count(p), true);
  }
  // A crossover of the kind's own; return false to let the evolution layer use plain gene-wise SBX.
  virtual bool crossover(const ControllerParams&, CrossoverCall&, CrossoverOps&) const { return false; }
  // Checks the parameters; throws std::invalid_argument naming the offending one.
  virtual void check(const ControllerParams& p) const;
  // The parameters with every one this kind ignores at its default, so that two runs of the kind that differ only
  // in ignored parameters (an FFNC run of a CPNC-only switch) have equal configs, and a study shares their runs.
  // Every kind lists what it uses.
  virtual ControllerParams used_params(const ControllerParams& p) const = 0;
};

// Kinds by name. The built-in `cpnc` and `ffnc` are always present.
class KindRegistry : public io::Registry<ControllerKind> {
 public:
  static KindRegistry& instance();

 private:
  KindRegistry();
};

inline std::string to_string(WinnerRule v) { return io::name_of(kWinnerRuleNames, v); }
inline std::string to_string(KohonenCrossover v) { return io::name_of(kKohonenCrossoverNames, v); }
inline std::string to_string(KohonenInit v) { return io::name_of(kKohonenInitNames, v); }
inline std::string to_string(Normalise v) { return io::name_of(kNormaliseNames, v); }
inline std::string to_string(AlphaSchedule v) { return io::name_of(kAlphaScheduleNames, v); }
inline std::string to_string(Neighbourhood v) { return io::name_of(kNeighbourhoodNames, v); }

}  // namespace evonav::controllers
