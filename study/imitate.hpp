// `evonav imitate`: a student of any kind fitted to a teacher by DAgger (Ross, Gordon & Bagnell, AISTATS 2011), so
// that a lab can ask what a kind can hold before asking whether evolution finds it, and start evolution from it
// (initial_genome).
// Iteration 0 rolls out the teacher in every maze of the split, from each of its starts; each later iteration rolls
// out the last student and labels every step it visits with the wheel speeds the teacher gives there. The teacher
// runs beside the student on the student's own readings, so a teacher with state (bug, a recurrent kind) keeps it.
// The episodes run as `test` runs them: the teacher's robot and readings (its environment, else the defaults), the
// test's step budget, an episode ending at its first touch, noise from stream ("imitate", iteration, episode) of the
// seed. The data set grows over the iterations; every fifth maze of the split (index 4, 9, ...) is held out of the
// fit, for the held-out loss. After each fit the student's reach is that of its rollout in the next iteration (a
// last rollout measures the final student). Students and teachers are frozen: no lifetime learning.
#pragma once

#include "evolution/genome.hpp"
#include "mazes/maze.hpp"
#include "study/imitation.hpp"

#include <functional>
#include <string>
#include <vector>

namespace evonav::study {

struct ImitateOptions {
  evolution::Genome teacher;
  std::string teacher_from, teacher_sha256;  // as given (a file, FILE#K, baseline:NAME) and its file's SHA-256
  std::string kind;                          // the student's
  controllers::ControllerParams params;
  std::vector<mazes::Maze> mazes;  // the split's
  int iterations = 4;              // DAgger iterations after iteration 0
  int steps = 500;                 // SPEC 4: the test's step budget
  FitOptions fit;                  // its seed seeds the noise streams too
};

// imitate.csv's row of one iteration: the training steps after it, the student's loss on them and on the held-out
// steps (NaN with no held-out maze), and the student's reach (share of its episodes that touched a target).
struct ImitateRow {
  int iteration = 0;
  long long data = 0;
  double train_loss = 0.0, held_out_loss = 0.0, reach = 0.0;
};

struct ImitateResult {
  double teacher_reach = 0.0;
  std::vector<ImitateRow> rows;
  evolution::Genome student;  // the last iteration's, with its imitation record and the teacher's environment
};

// Reads the teacher `spec` (a genome file, FILE#K or baseline:NAME) into o.teacher, with where it came from and the
// SHA-256 of its file's bytes (of the baseline's genome text for a baseline).
void set_teacher(ImitateOptions& o, const std::string& spec);
// Throws io::InputError for an unknown kind, or numbers or fit options that do not suit it (check_options), or for
// an empty split (check).
void check_options(const ImitateOptions& o);
void check(const ImitateOptions& o);
// `on_row` is called after each iteration's row is complete (its reach measured).
ImitateResult imitate(const ImitateOptions& o, const std::function<void(const ImitateRow&)>& on_row = {});
// iteration,data,train_loss,held_out_loss,reach
std::string imitate_csv(const ImitateResult& r);

}  // namespace evonav::study
