// `evonav compare A B`: two experiment (or study-variant) folders, or two test folders, side by side with a Wilcoxon
// test per quantity (study/compare.hpp).
#include "study/compare.hpp"
#include "tools/cli_common.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

namespace evonav::tools {

namespace {

namespace fs = std::filesystem;

struct Args {
  std::string a, b, out;
};

void check(const Args& a) {
  for (const auto& dir : {a.a, a.b}) {
    if (!fs::is_directory(dir)) throw InputError(fmt::format("{}: no such folder", dir));
  }
  if (!a.out.empty() && fs::exists(a.out) && !fs::is_directory(a.out))
    throw InputError(fmt::format("--out {}: exists and is not a folder", a.out));
}

int run(const Args& a) {
  const auto c = study::compare_folders(a.a, a.b);
  const auto md = study::comparison_markdown(c);
  std::cout << md;
  if (!a.out.empty()) {
    const auto lock = lock_out(a.out, "compare");
    write_file_atomic((fs::path(a.out) / "compare.csv").string(), study::comparison_csv(c));
    write_file_atomic((fs::path(a.out) / "compare.md").string(), md);
  }
  return 0;
}

}  // namespace

void add_compare_command(CLI::App& app, Runner& runner) {
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "compare", "Two experiment (or study-variant) folders, or two test folders, side by side with Wilcoxon tests");
  cmd->add_option("A", a->a, "experiment, study-variant or test folder")->required();
  cmd->add_option("B", a->b, "a folder of the same kind")->required();
  cmd->add_option("--out", a->out, "folder for compare.md and compare.csv (the table is printed either way)");
  bind(cmd, runner, a, check, run);
}

}  // namespace evonav::tools
