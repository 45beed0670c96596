// Hostile input end to end through the CLI: every case gets one clear message naming the file, field or option,
// exit code 2, and no output left behind.
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>

using evonav::testing::run_evonav;
using evonav::testing::source;
namespace fs = std::filesystem;

namespace {

const std::string kDir = ::testing::TempDir() + "evonav_bad_" + std::to_string(::getpid()) + "/";

std::string file(const std::string& name, const std::string& content) {
  fs::create_directories(kDir);
  std::ofstream(kDir + name) << content;
  return kDir + name;
}

const std::string kMazeOk =
    R"({"name": "m", "size": [100, 60], "segments": [[50, 0, 50, 30]], "boxes": [[70, 10, 80, 20]],
        "targets": [[90, 50]], "starts": [{"x": 10, "y": 10, "heading_deg": 0}]})";

std::string maze_with(const std::string& from, const std::string& to) {
  std::string m = kMazeOk;
  m.replace(m.find(from), from.size(), to);
  return m;
}

std::string genome_cpnc2(const std::string& genes) {
  return R"({"kind": "cpnc", "params": {"neurons": 1}, "genes": )" + genes + "}";
}

struct Bad {
  std::string name;
  std::string args;    // {OUT} is replaced by an output path that must not exist afterwards
  std::string expect;  // substring of stderr
};
void PrintTo(const Bad& b, std::ostream* os) { *os << b.name; }

std::vector<Bad> cases() {
  const std::string T = source("mazes/training.json");
  const std::string drive = "drive --start 0 --wheels 0.5,0.5 --out {OUT} --maze ";
  std::vector<Bad> v = {
      {"maze_malformed", drive + file("m1.json", "{\"name\": \"m\",, }"), "m1.json: malformed JSON"},
      {"maze_wrong_type", drive + file("m2.json", maze_with("[100, 60]", "\"big\"")),
       "m2.json: size: expected an array"},
      {"maze_missing_field", drive + file("m3.json", maze_with(R"("targets": [[90, 50]],)", "")),
       "m3.json: targets: missing field"},
      {"maze_overflow", drive + file("m4.json", maze_with("[100, 60]", "[1e999, 60]")), "m4.json: malformed JSON"},
      {"maze_negative_size", drive + file("m5.json", maze_with("[100, 60]", "[-100, 60]")), "m5.json: size"},
      {"maze_zero_size", drive + file("m6.json", maze_with("[100, 60]", "[100, 0]")), "m6.json: size"},
      {"maze_no_targets", drive + file("m7.json", maze_with("[[90, 50]]", "[]")),
       "m7.json: targets: a maze needs at least one target"},
      {"maze_no_start", drive + file("m8.json", maze_with(R"([{"x": 10, "y": 10, "heading_deg": 0}])", "[]")),
       "m8.json: starts: a maze needs at least one start"},
      {"maze_target_in_box", drive + file("m9.json", maze_with("[[90, 50]]", "[[75, 15]]")),
       "m9.json: targets[0]: (75, 15) is inside"},
      {"maze_start_in_wall", drive + file("m10.json", maze_with(R"("x": 10, "y": 10)", R"("x": 50, "y": 10)")),
       "m10.json: starts[0]: (50, 10) is too close"},
      {"maze_is_folder", drive + kDir, "is a folder, expected a JSON file"},
      {"maze_unknown_field", drive + file("m11.json", maze_with(R"("name": "m")", R"("name": "m", "walls": [])")),
       "m11.json: walls: unknown field"},
      {"genome_unknown_kind",
       "drive --maze " + T + " --start 0 --out {OUT} --genome " + file("g1.json", R"({"kind": "som", "genes": [1]})"),
       "g1.json: kind: unknown controller kind 'som'"},
      {"genome_gene_count",
       "drive --maze " + T + " --start 0 --out {OUT} --genome " + file("g2.json", genome_cpnc2("[0.5, 0.5]")),
       "g2.json: genes: 2 genes, but kind 'cpnc' with 1 neurons needs 19"},
      {"genome_null_gene",
       "drive --maze " + T + " --start 0 --out {OUT} --genome " + file("g3.json", genome_cpnc2("[null]")),
       "g3.json: genes[0]: expected a number, got null"},
      {"genome_out_of_bounds",
       "drive --maze " + T + " --start 0 --out {OUT} --genome " +
           file("g4.json", genome_cpnc2("[2,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,1]")),
       "g4.json: genes[0]: 2 is outside the bounds [0, 1]"},
      {"config_population_huge", "evolve --out {OUT} --config " + file("c1.json", R"({"population": 1000000000})"),
       "c1.json: population: 1000000000 is out of range"},
      {"config_steps_huge", "evolve --out {OUT} --config " + file("c2.json", R"({"max_steps": 1000000000000})"),
       "c2.json: max_steps: 1000000000000 is out of range"},
      {"config_seed_100000_deep",
       "evolve --out {OUT} --config " +
           file("c_deep.json", "{\"seed\": " + std::string(100000, '[') + std::string(100000, ']') + "}"),
       "c_deep.json: JSON nested deeper than 512 levels"},
      {"config_seed_array", "evolve --out {OUT} --config " + file("c_arr.json", R"({"seed": [1, 2, 3]})"),
       "c_arr.json: seed: expected a non-negative integer, got array [1,2,3]"},
      {"genome_lamarckian_deep",
       "drive --maze " + T + " --start 0 --out {OUT} --genome " +
           file("g_deep.json", "{\"kind\": \"cpnc\", \"params\": {\"lamarckian\": " + std::string(100000, '[') +
                                   std::string(100000, ']') + "}, \"genes\": [1]}"),
       "g_deep.json: JSON nested deeper than 512 levels"},
      {"maze_neurons_deep_but_allowed",
       "drive --start 0 --wheels 0.5,0.5 --out {OUT} --maze " +
           file("m_deep.json", maze_with("[100, 60]", std::string(400, '[') + std::string(400, ']'))),
       "m_deep.json: size: expected an array of 2 numbers"},
      {"config_work_absurd",
       "evolve --out {OUT} --config " +
           file("c3.json", R"({"population": 100000, "groups": 1, "generations_phase2": 1000000})"),
       "estimated work"},
      {"config_unknown_field", "evolve --out {OUT} --config " + file("c4.json", R"({"populaton": 56})"),
       "c4.json: populaton: unknown field"},
      {"config_wrong_type", "evolve --out {OUT} --config " + file("c5.json", R"({"eta_c": "twenty"})"),
       "c5.json: eta_c: expected a number"},
      {"config_negative_groups", "evolve --out {OUT} --config " + file("c6.json", R"({"groups": -2})"),
       "c6.json: groups: -2 is out of range"},
      {"drive_steps_huge", "drive --maze " + T + " --start 0 --wheels 0.5,0.5 --steps 1000000000000 --out {OUT}",
       "--steps"},
      {"evolve_out_is_file", "evolve --generations 1+1 --out " + file("afile", "x"), "exists and is not a folder"},
      {"evolve_out_unwritable", "evolve --generations 1+1 --out /proc/evonav/run",
       "/proc/evonav/run: cannot create the folder (No such file or directory)"},
      {"evolve_threads", "evolve --threads 5000 --out {OUT}", "--threads 5000"},
      {"render_out_unwritable",
       "render --maze " + T + " --genome " + file("g5.json", genome_cpnc2("[0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,1]")) +
           " --out /nonexistent/x.png",
       "cannot write"},
      {"render_missing_genome", "render --maze " + T + " --genome " + kDir + "none.json --out {OUT}",
       "none.json: cannot open"},
      {"sense_pose_nan", "sense --maze " + T + " --pose 50,nan,0", "not a finite number"},
      {"sense_pose_in_obstacle", "sense --maze " + source("mazes/testing.json") + " --pose 45,22,0", "lies inside"},
      {"robot_negative_radius", "sense --maze " + T + " --pose 60,30,0 --robot " + file("r1.json", R"({"radius": -1})"),
       "r1.json: radius: -1 is out of range"},
      {"robot_missing", "sense --maze " + T + " --pose 60,30,0 --robot " + kDir + "nothere.json",
       "nothere.json: cannot open"},
      {"eval_input_inf",
       "genome eval --genome " + file("g6.json", genome_cpnc2("[0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,1]")) +
           " --input 0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,inf",
       "not a finite number"},
      {"unknown_option", "evolve --populaton 5 --out {OUT}", "--populaton"},
      {"experiment_preset", "experiment --preset huge --out {OUT}", "--preset huge"},
      {"experiment_bad_config", "experiment --preset tiny --out {OUT} --config " + file("e1.json", R"({"runs": 0})"),
       "e1.json: runs: 0 is out of range"},
      {"experiment_out_is_file", "experiment --preset tiny --out " + file("bfile", "x"), "exists and is not a folder"},
      {"config_bad_switch", "evolve --out {OUT} --config " + file("c7.json", R"({"params": {"neighbourhood": "hex"}})"),
       "c7.json: params.neighbourhood: 'hex' is unknown (allowed: none, ring, grid)"},
      {"config_params_not_object", "evolve --out {OUT} --config " + file("c10.json", R"({"params": 2})"),
       "c10.json: params: expected an object, got number"},
      {"config_bad_eps", "evolve --out {OUT} --config " + file("c8.json", R"({"params": {"kohonen_init_eps": 2}})"),
       "c8.json: params.kohonen_init_eps: 2 is out of range"},
      {"config_bad_on_contact", "evolve --out {OUT} --config " + file("c9.json", R"({"on_contact": "bounce"})"),
       "c9.json: on_contact: 'bounce' is unknown (allowed: end, stop)"},
      {"experiment_bad_test_learn",
       "experiment --preset tiny --out {OUT} --config " + file("e2.json", R"({"test_learn": "always"})"),
       "e2.json: test_learn: 'always' is unknown (allowed: none, training, testing)"},
      {"drive_bad_on_contact", "drive --maze " + T + " --start 0 --wheels 0.5,0.5 --on-contact slide --out {OUT}",
       "--on-contact: 'slide' is unknown (allowed: end, stop)"},
      {"render_bad_test_learn",
       "render --maze " + T + " --genome " + file("g7.json", genome_cpnc2("[0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,1]")) +
           " --test-learn often --out {OUT}",
       "--test-learn: 'often' is unknown (allowed: none, training, testing)"},
      {"inspect_ffnc",
       "genome inspect --maze " + T + " --genome " +
           file("g8.json",
                R"({"kind": "ffnc", "params": {"neurons": 1}, "genes": [0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,1]})"),
       "kind 'ffnc' has no Kohonen classes"},
      {"generate_negative_seed", "maze generate --family grid --seed -1 --out {OUT}",
       "--seed -1: allowed whole numbers 0 to 18446744073709551615"},
      {"generate_seed_wraps", "maze generate --family grid --seed 18446744073709551614 --count 3 --out {OUT}",
       "--seed 18446744073709551614 with --count 3: the last seed would pass 18446744073709551615"},
      {"set_labels_collide", "maze set --split train --out {OUT} " + file("set1.json", R"({"name": "s", "parts": [
             {"family": "grid", "splits": {"train": [0, 2]}},
             {"family": "grid", "params": {"cell": 15}, "splits": {"train": [1, 3]}}]})"),
       "set1.json: parts[0] and parts[1] both give a maze labelled 'grid-1'"},
      {"evolve_maze_is_a_set",
       "evolve --generations 1+1 --out {OUT} --maze " +
           file("set2.json", R"({"name": "s", "parts": [{"family": "grid", "splits": {"train": [0, 2]}}]})"),
       "set2.json: a maze set file, not a maze: name a split of it as"},
      {"render_genome_is_a_population",
       "render --maze " + T + " --out {OUT} --genome " +
           file("pop.json", R"({"generation": 1, "case": "ffnc-moop", "individuals": [
             {"kind": "ffnc", "genes": [0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,1]}]})"),
       "pop.json: a population file (1 genomes), not a genome file: name one member as"},
      {"render_population_member_out_of_range", "render --maze " + T + " --out {OUT} --genome " + kDir + "pop.json#3",
       "pop.json#3: member 3 does not exist (the file has 1 genomes, 0..0)"},
      {"test_noise_unknown_channel", "test --genomes " + kDir + "g8.json --maze " + T + " --noise irr=0.1 --out {OUT}",
       "--noise irr=0.1: unknown channel 'irr' (did you mean 'ir'?)"},
      {"test_maze_given_twice", "test --genomes " + kDir + "g8.json --maze " + T + " --maze " + T + " --out {OUT}",
       "is given twice; a test counts each maze once"},
      {"test_baseline_given_twice", "test --baseline bug --baseline bug --maze " + T + " --out {OUT}",
       "--baseline bug is given twice; a test counts each genome once"},
      {"test_genome_given_twice",
       "test --genomes " + kDir + "g8.json --genomes " + kDir + "./g8.json --maze " + T + " --out {OUT}",
       "g8.json' is given twice (also as '"},
      {"evolve_no_start_that_far",
       "evolve --generations 0+1 --set start_poses=random --set start_min_path_cm=500 --out {OUT}",
       "from 500 cm of path or more in 4096 random draws; start_min_path_cm: give a shorter path (or 0)"},
      {"evolve_fresh_range_too_small",
       "evolve --generations 0+2 --set maze_schedule=fresh --set mazes_per_evaluation=5 --set "
       "'fresh_mazes={\"family\": \"grid\", \"seeds\": [0, 2]}' --out {OUT}",
       "fresh_mazes: its seed ranges hold 3 mazes, fewer than the 5 an evaluation takes (mazes_per_evaluation)"},
      {"evolve_maze_and_maze_set", "evolve --maze " + T + " --maze-set " + kDir + "set2.json:train --out {OUT}",
       "give --maze or --maze-set, not both"},
      {"test_baseline_not_one", "test --baseline cpnc --maze " + T + " --out {OUT}",
       "--baseline cpnc: not a baseline (baselines: bug, wall_follow)"},
      {"test_no_genomes", "test --maze " + T + " --out {OUT}", "give --genomes or --baseline NAME (or both)"},
      {"evolve_unknown_algorithm", "evolve --set algorithm=cmaes-x --out {OUT}",
       "algorithm: 'cmaes-x' is unknown (allowed: nsga2, cmaes, map_elites, novelty, openai_es, xnes)"},
      {"evolve_unknown_descriptor", "evolve --mode soop-f2 --set algorithm=map_elites --set behaviour=final_pose --out {OUT}",
       "behaviour: 'final_pose' is unknown (allowed: final_position, wall_and_heading)"},
      {"evolve_moop_strategy", "evolve --set algorithm=xnes --out {OUT}", "'xnes' searches on one objective"},
      {"evolve_budget_0", "evolve --set budget_episodes=0 --out {OUT}",
       "budget_episodes: 0 is out of range, allowed [1, 1000000000000]"},
      {"evolve_budget_nan", "evolve --set budget_evaluations=NaN --out {OUT}",
       "budget_evaluations: expected an integer, got \"NaN\""},
      {"evolve_budget_1e18", "evolve --set budget_episodes=1000000000000000000 --out {OUT}",
       "budget_episodes: 1000000000000000000 is out of range"},
      {"evolve_curriculum_one_level",
       "evolve --set maze_schedule=fresh --set mazes_per_evaluation=2 --set 'fresh_mazes={\"family\": \"grid\", "
       "\"seeds\": [0, 10]}' --set 'curriculum={\"measure\": \"turns\", \"levels\": 1}' --out {OUT}",
       "curriculum.levels: 1 is out of range, allowed [2, 20]"},
      {"evolve_fresh_overlaps_test_split",
       "evolve --set maze_schedule=fresh --set mazes_per_evaluation=2 --set 'fresh_mazes={\"family\": \"grid\", "
       "\"params\": {\"cell\": 12}, \"seeds\": [2400, 2600], \"exclude\": [\"" +
           source("docs/generalisation/sets/study.json") + ":test\"]}' --out {OUT}",
       "sets/study.json:test's maze 'grid-2400' (seed 2400); a fresh range must leave out"},
  };
  return v;
}

}  // namespace

class BadInput : public ::testing::TestWithParam<Bad> {};

TEST_P(BadInput, ExitsWith2AClearMessageAndNoOutput) {
  const std::string out = kDir + "out-" + GetParam().name;
  fs::remove_all(out);
  std::string args = GetParam().args;
  if (const auto at = args.find("{OUT}"); at != std::string::npos) args.replace(at, 5, out);
  const auto r = run_evonav(args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(GetParam().expect), std::string::npos) << "expected '" << GetParam().expect << "' in: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'),
            r.err.find("Run 'evonav --help'") != std::string::npos ? 2 : 1)
      << "one message: " << r.err;
  EXPECT_FALSE(fs::exists(out)) << "output left behind";
}

INSTANTIATE_TEST_SUITE_P(Cases, BadInput, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return info.param.name; });

TEST(BadInputTable, HasAtLeast30Cases) { EXPECT_GE(cases().size(), 30u); }
