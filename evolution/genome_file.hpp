// Genome files (JSON):
//   {"kind": "cpnc", "params": {"neurons": 9, "winner": "euclidean", "alpha0": 0.5, "tau": 50, "lamarckian": true,
//    ...}, "slope": 1.7, "objectives": {"f1": .., "f2": ..},
//    "origin": {"run": "..", "case": "..", "generation": .., "seed": .., "start": ..}, "learning_steps": ..,
//    "genes": [...163 numbers...]}
// "slope" repeats the last gene for readers; on load it must agree with it. Absent params keep their defaults, so
// files of earlier versions load.
#pragma once

#include "evolution/genome.hpp"
#include "evolution/params_file.hpp"
#include "io/json_fields.hpp"

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace evonav::evolution {

nlohmann::json to_json(const Genome& g);
// `file` names the source in messages.
Genome genome_from_json(const nlohmann::json& j, const std::string& file);
// A genome file, or member K of a population.json or front.json named FILE#K, or `baseline:NAME` for a baseline kind
// at its built-in parameters (baseline_genome). A population file given whole is an io::InputError that says how to
// name a member.
Genome load_genome(const std::string& path);
// What load_genome reads for `spec`: a baseline's name, or a file with the member K of FILE#K (npos for a whole
// genome file). A path that exists is always a file.
struct GenomeSpec {
  std::string baseline, file;
  std::size_t member = std::string::npos;
};
GenomeSpec parse_genome_spec(const std::string& spec);
// The SHA-256 of the file that `spec` (as load_genome takes it) names: of the whole file for FILE#K, of the genome's
// text (genome_text of `g`, the genome it loaded) for a baseline.
std::string genome_source_sha256(const std::string& spec, const Genome& g);
// The genome of baseline kind `name` (a kind with built-in genes, ControllerKind::default_genes) at those genes, under
// the default robot. Any other name is an io::InputError after `where`, listing the baselines.
Genome baseline_genome(const std::string& name, const std::string& where);
// A genome file's "environment" object.
nlohmann::json to_json(const Environment& e);
Environment environment_from_json(const io::JsonFields& o, const std::string& file);
// The file text save_genome writes: one field per line, kind first, genes last.
std::string genome_text(const Genome& g);
void save_genome(const std::string& path, const Genome& g);

}  // namespace evonav::evolution
