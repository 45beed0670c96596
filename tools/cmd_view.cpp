// `evonav view PATH`: writes the HTML report with its episode viewer (study/viewer.hpp) for a run folder,
// an experiment, a test folder or a study, and prints its file:// URL.
#include "io/files.hpp"
#include "study/episode_views.hpp"
#include "study/viewer.hpp"
#include "tools/cli_common.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

namespace evonav::tools {

namespace {

namespace fs = std::filesystem;

struct Args {
  std::string path;
  bool quiet = false;
};

void check(const Args& a) {
  if (!fs::is_directory(a.path)) {
    throw InputError(fmt::format("{}: not a folder (view takes a run, experiment, test or study folder)", a.path));
  }
}

// The page of a folder whose command wrote its markdown (and, with this version, its report-data.js).
std::string page_of_report(const std::string& dir, const std::string& md_file, const std::string& title, bool quiet) {
  const auto md = io::read_text_file((fs::path(dir) / md_file).string());
  const auto counts = study::report_data_counts(dir);
  if (!counts && !quiet) {
    std::cerr << fmt::format(
        "evonav view: {} has no report-data.js (written by an earlier version), so the page has no episode viewer; "
        "run its command again on the same --out to add it\n",
        dir);
  }
  const auto html = (fs::path(dir) / "report.html").string();
  io::write_file_atomic(html, study::report_html(md, title, counts ? counts->first : 0, counts ? counts->second : 0));
  return html;
}

int run(const Args& a) {
  const fs::path dir(a.path);
  std::vector<std::string> pages;
  if (fs::is_regular_file(dir / "study.md")) {
    pages.push_back(page_of_report(a.path, "study.md", "evonav study", a.quiet));
    if (fs::is_directory(dir / "variants")) {
      std::vector<fs::path> variants;
      for (const auto& e : fs::directory_iterator(dir / "variants")) {
        if (fs::is_regular_file(e.path() / "report.md")) variants.push_back(e.path());
      }
      std::sort(variants.begin(), variants.end());
      for (const auto& v : variants) {
        pages.push_back(
            page_of_report(v.string(), "report.md", "evonav study variant " + v.filename().string(), a.quiet));
      }
    }
  } else if (fs::is_regular_file(dir / "report.md")) {
    pages.push_back(page_of_report(a.path, "report.md", "evonav experiment", a.quiet));
  } else if (fs::is_regular_file(dir / "summary.md") && fs::is_regular_file(dir / "trials.csv")) {
    pages.push_back(page_of_report(a.path, "summary.md", "evonav test", a.quiet));
  } else if (fs::is_regular_file(dir / "config.json") && fs::is_regular_file(dir / "front.json")) {
    const auto v = study::run_viewer(a.path);
    pages.push_back(study::write_report_html(a.path, v.markdown, "evonav run " + dir.filename().string(), v.data));
  } else {
    throw InputError(fmt::format(
        "{}: neither a run folder (config.json, front.json), an experiment (report.md), a test folder (summary.md, "
        "trials.csv) nor a study (study.md)",
        a.path));
  }
  for (const auto& p : pages) std::cout << "file://" << fs::absolute(p).lexically_normal().string() << "\n";
  return 0;
}

}  // namespace

void add_view_command(CLI::App& app, Runner& runner) {
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "view", "Write report.html with its episode viewer for a run, experiment, test or study folder; print its URL");
  cmd->add_option("path", a->path, "the folder")->required();
  cmd->add_flag("--quiet", a->quiet, "no notes on stderr");
  bind(cmd, runner, a, check, run);
}

}  // namespace evonav::tools
