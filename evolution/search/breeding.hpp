// The breeding operator of the genetic searches (NSGA-II, novelty search, MAP-Elites and the paper's two-phase
// procedure): Deb's simulated binary crossover of a pair of parents, gene by gene, then polynomial mutation of each
// child's genes (Deb & Agrawal 1995; Deb & Goyal 1996; the reference NSGA-II code, as pagmo2's sbx_crossover and
// polynomial_mutation). Every draw comes from the streams given, in a fixed order, so a seed fixes the children.
#pragma once

#include "controllers/kind.hpp"
#include "evolution/random.hpp"

#include <vector>

namespace evonav::evolution {

// Deb's bounded SBX on one pair of genes (the reference NSGA-II code): with probability 0.5 the pair is
// recombined with distribution index eta (children clamped to [lo, hi], then swapped with probability 0.5);
// otherwise both are left as they are.
void sbx_pair(double& a, double& b, double lo, double hi, double eta, Rng& rng);

// Deb's bounded polynomial mutation of one gene with distribution index eta (always mutates; the caller
// decides with the mutation probability).
double polynomial_mutation(double x, double lo, double hi, double eta, Rng& rng);

struct Breeding {
  double crossover = 0.9;  // probability that a pair of parents is crossed
  double eta_c = 20.0;     // SBX distribution index
  double eta_m = 20.0;     // polynomial mutation distribution index
  double mutation = 0.0;   // probability that a gene of a child is mutated
};

// With probability `probability` (one draw of `cx`), sbx_pair on every gene of x and y (draws of `cx`).
void crossover_pair(std::vector<double>& x, std::vector<double>& y, const std::vector<controllers::GeneBounds>& bounds,
                    double probability, double eta_c, Rng& cx);
// Each gene (each one `mask` marks, when given) mutated with probability `probability`: one draw of `mut` per gene
// considered, then the mutation's own.
void mutate(std::vector<double>& x, const std::vector<controllers::GeneBounds>& bounds, double probability,
            double eta_m, Rng& mut, const std::vector<bool>* mask = nullptr);
// The first population of a warm-started genetic search: `start`, then count - 1 copies of it, each mutated as a
// child is (mutate, draws of `rng`).
std::vector<std::vector<double>> warm_population(const std::vector<double>& start, std::size_t count,
                                                 const std::vector<controllers::GeneBounds>& bounds, double probability,
                                                 double eta_m, Rng& rng, const std::vector<bool>* mask = nullptr);
// Parents x and y become two children: crossover_pair, then x mutated, then y.
void breed_pair(std::vector<double>& x, std::vector<double>& y, const std::vector<controllers::GeneBounds>& bounds,
                const Breeding& b, Rng& cx, Rng& mut);

}  // namespace evonav::evolution
