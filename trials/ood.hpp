// How far a test trial's sensor inputs lie from what the controller saw in training (an out-of-distribution measure).
//
// The reference of a genome is a sample of the 16-value input vectors of its own training episodes, replayed from
// its genome file and recorded environment (each scored episode after the Interact #a it was scored after, A12),
// the same every time. For a genome of a run folder, those are the episodes of the sample epoch of the generation it
// was recorded at (its origin's, else the run's last): every training maze that epoch drew, from every start slot,
// at the poses drawn for them (evolution/epochs.hpp). For a genome file on its own, they are one episode from every
// start of the training maze its environment names. Of those inputs, `size` are kept at evenly spaced
// places (all of them when fewer). A trial is measured at up to 64 of its inputs, at evenly spaced steps: the
// Euclidean distance from each to its nearest reference vector, of which the median and the 90th percentile (linear
// between order statistics) are reported. For a CPNC, the trial's quantisation error (mean distance from an input
// to its winning prototype) is also given relative to the training episodes' one.
#pragma once

#include "controllers/controller.hpp"
#include "engine/episode.hpp"
#include "evolution/genome.hpp"
#include "mazes/maze.hpp"

#include <vector>

namespace evonav::trials {

struct OodReference {
  std::vector<controllers::Inputs> sample;  // in the order of ascending norm when `norms` is set
  double training_qe = 0.0;   // mean quantisation error of the training episodes (0 for a kind without classes)
  std::vector<double> norms;  // each sample vector's Euclidean norm (index() sets it; optional)
  // Sorts the sample by norm and records the norms, for the faster search.
  void index();
};

struct OodMeasure {
  double median = 0.0, p90 = 0.0;
  double qe_ratio = -1.0;  // the trial's quantisation error over the training one; -1 for a kind without classes
};

inline constexpr std::size_t kOodSample = 1024;
inline constexpr std::size_t kOodPoints = 64;

// A training episode of the reference: a maze and the pose it starts from.
struct ReferenceEpisode {
  const mazes::Maze* maze = nullptr;
  engine::Pose pose;
};
OodReference ood_reference(const evolution::Genome& g, const evolution::Environment& env,
                           const std::vector<ReferenceEpisode>& episodes, std::size_t size = kOodSample);
// The episodes from every start of `training`.
OodReference ood_reference(const evolution::Genome& g, const evolution::Environment& env, const mazes::Maze& training,
                           std::size_t size = kOodSample);
// The distance from x to its nearest vector of the sample (infinity for an empty sample).
double nearest_distance(const controllers::Inputs& x, const std::vector<controllers::Inputs>& sample);
// The same against a reference, faster with its norms and the inputs' zeros (most sensors read 0): the search runs
// outwards from x's norm, since |x - y| >= | |x| - |y| |, and stops where the norms alone are farther apart than
// the nearest found. Each candidate's |x - y|^2 is first taken as |x|^2 + |y|^2 - 2 x.y over x's non-zero values;
// those within 1e-9 of the least are then computed term by term, so the result is the plain scan's to the bit.
double nearest_distance(const controllers::Inputs& x, const OodReference& ref);
// The measure of a trial from the inputs it read (EpisodeOptions::inputs) and its quantisation error.
OodMeasure ood_of(const std::vector<controllers::Inputs>& inputs, double quantisation_error, const OodReference& ref,
                  std::size_t points = kOodPoints);

}  // namespace evonav::trials
