// NSGA-II building blocks (Deb et al. 2002) and a generic optimiser for box-bounded real problems.
// Objectives are MINIMISED here (Deb's convention); the robot procedure negates F1 and F2.
#pragma once

#include "evolution/random.hpp"
#include "evolution/search/breeding.hpp"

#include <functional>
#include <iterator>
#include <vector>

namespace evonav::evolution {

using Objs = std::vector<double>;

// a dominates b: no worse in every objective and better in one (minimisation).
bool dominates(const Objs& a, const Objs& b);

// Fast non-dominated sorting: fronts of indices into `objs`, best first. rank[i] = front of i (0-based).
std::vector<std::vector<int>> non_dominated_sort(const std::vector<Objs>& objs, std::vector<int>* rank = nullptr);

// Crowding distance of the members of one front (same order as `front`); boundary points get +infinity.
// An objective with zero range contributes nothing.
std::vector<double> crowding_distance(const std::vector<Objs>& objs, const std::vector<int>& front);

// Binary tournament: two distinct random members; lower rank wins, then larger crowding, then a fair coin.
int tournament(const std::vector<int>& rank, const std::vector<double>& crowding, Rng& rng);

// Elitist survival: the indices of the best `n` of `objs` by rank, the last front cut by crowding distance
// (larger first, ties by index), with each survivor's rank and crowding in the merged set, and every candidate's
// rank (candidate_rank[i] for objs[i]). The next tournament
// uses rank and crowding recomputed over the survivors (rank_and_crowding), so that a population alone,
// as stored in a checkpoint, determines the next generation.
struct Survivors {
  std::vector<int> index;
  std::vector<int> rank;
  std::vector<double> crowding;
  std::vector<int> candidate_rank;
};
Survivors survive(const std::vector<Objs>& objs, int n);

// Rank and crowding of a whole population (for the next tournament).
void rank_and_crowding(const std::vector<Objs>& objs, std::vector<int>& rank, std::vector<double>& crowding);

// Area dominated by `points` (any order, dominated points allowed) with respect to `ref`, MAXIMISING both
// objectives: points not better than ref in both objectives contribute nothing. The S-measure of the paper
// is hypervolume_max2d(front, {0, 0}).
double hypervolume_max2d(std::vector<std::pair<double, double>> points, std::pair<double, double> ref = {0.0, 0.0});
// The same for minimisation (ZDT convention), e.g. reference (1.1, 1.1).
double hypervolume_min2d(std::vector<std::pair<double, double>> points, std::pair<double, double> ref);

// One NSGA-II generation, the loop that both nsga2() below and the paper's procedure (procedure.hpp) run. For each
// group [begin, end) of `population`: binary tournaments on the members (rank and crowding over the group, stream
// `tournament_rngs[g]`), each pair of parents varied into two children that enter as copies of their parents (an odd
// count drops the last child); then the caller evaluates every group's offspring in one batch; then each group
// keeps the best of members + offspring (survive()). The population becomes the survivors, group after group.
template <class T>
struct GenerationHooks {
  std::function<Objs(const T&)> objectives;  // minimised
  std::function<void(const T& p1, const T& p2, T& c1, T& c2, int group)> vary;
  // Optional: each child as it joins the offspring, in order (e.g. to start its evaluation early).
  std::function<void(T& child, int group)> offspring;
  std::function<void(std::vector<std::vector<T>>& offspring)> evaluate;  // every group's offspring at once
  // Optional: what happened in each group, before the survivors move into the population: every one of its members
  // and then its offspring (index counts both), with its rank among them and whether it survived.
  std::function<void(const T& m, int group, int index, int rank, bool survived)> outcome;
};

template <class T>
void next_generation(std::vector<T>& population, const std::vector<std::pair<int, int>>& groups,
                     std::vector<Rng>& tournament_rngs, const GenerationHooks<T>& hooks) {
  std::vector<std::vector<T>> kids(groups.size());
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto [begin, end] = groups[g];
    std::vector<Objs> objs;
    for (int i = begin; i < end; ++i) objs.push_back(hooks.objectives(population[i]));
    std::vector<int> rank;
    std::vector<double> crowd;
    rank_and_crowding(objs, rank, crowd);
    const int n = end - begin;
    while (static_cast<int>(kids[g].size()) < n) {
      const T& p1 = population[begin + tournament(rank, crowd, tournament_rngs[g])];
      const T& p2 = population[begin + tournament(rank, crowd, tournament_rngs[g])];
      T c1 = p1, c2 = p2;
      hooks.vary(p1, p2, c1, c2, static_cast<int>(g));
      for (T* c : {&c1, &c2}) {
        if (static_cast<int>(kids[g].size()) == n) break;  // an odd count drops the second child
        kids[g].push_back(std::move(*c));
        if (hooks.offspring) hooks.offspring(kids[g].back(), static_cast<int>(g));
      }
    }
  }
  hooks.evaluate(kids);
  std::vector<T> next;
  next.reserve(population.size());
  for (std::size_t g = 0; g < groups.size(); ++g) {
    // Members then offspring, moved (the population is rebuilt from the survivors below).
    std::vector<T> merged(std::make_move_iterator(population.begin() + groups[g].first),
                          std::make_move_iterator(population.begin() + groups[g].second));
    const int members = static_cast<int>(merged.size());
    std::move(kids[g].begin(), kids[g].end(), std::back_inserter(merged));
    std::vector<Objs> objs;
    for (const auto& m : merged) objs.push_back(hooks.objectives(m));
    const auto s = survive(objs, members);
    std::vector<char> survived(merged.size(), 0);
    for (int i : s.index) survived[static_cast<std::size_t>(i)] = 1;
    if (hooks.outcome) {
      for (std::size_t i = 0; i < merged.size(); ++i) {
        hooks.outcome(merged[i], static_cast<int>(g), static_cast<int>(i), s.candidate_rank[i], survived[i] != 0);
      }
    }
    for (int i : s.index) next.push_back(std::move(merged[static_cast<std::size_t>(i)]));
  }
  population = std::move(next);
}

// A generic NSGA-II for box-bounded real problems with any number of objectives (minimised).
struct Problem {
  std::vector<double> lo, hi;  // bounds per variable
  int objectives = 2;
  std::function<void(const std::vector<double>& x, Objs& f)> evaluate;
};

struct Nsga2Options {
  int population = 100;
  int generations = 250;               // offspring generations after the initial population
  double crossover_probability = 0.9;  // per pair of parents
  double eta_c = 20.0;
  double eta_m = 20.0;
  double mutation_probability = -1.0;  // per gene; < 0 means 1 / number of variables
  std::uint64_t seed = 1;
};

struct Nsga2Result {
  std::vector<std::vector<double>> x;
  std::vector<Objs> f;
  std::vector<int> rank;
};

Nsga2Result nsga2(const Problem& problem, const Nsga2Options& options);

}  // namespace evonav::evolution
