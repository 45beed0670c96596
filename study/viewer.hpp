// The HTML report: report.html beside a report's markdown, one self-contained page (inline style and script,
// nothing fetched from the network) with every table sortable by column, the figures, and an episode viewer that
// plays, pauses, steps and scrubs a recorded episode on a canvas: the maze, the robot, its IR rays and target cones,
// the trail by class, and the step's inputs, wheels, class and F1, F2 so far. The episodes are in report-data.js
// beside the page, loaded by a script tag (a page opened from file:// cannot fetch JSON).
//
// report-data.js sets window.EVONAV_DATA = {version, mazes: {NAME: {width, height, segments [[ax, ay, bx, by]],
// boxes [[lox, loy, hix, hiy]], circles [[x, y, r]], targets [[x, y]]}}, episodes: [{group, label, maze, figure,
// robot {radius, places [[phi_deg, psi_deg]], ir_range, target_range, target_span, max_wheel}, max_steps, f1, f2,
// steps, end, n, touches [[step, target]], data}]}. `data` is base64 of n records of 46 bytes, little-endian, one per
// trajectory entry: float32 x, y, heading (rad), wheel left, wheel right, f1 term, f2 term; int8 class (-1 none);
// uint8 flags (1 collided, 2 targets reappeared); uint8 inputs[16] (value x 255, rounded).
#pragma once

#include "engine/episode.hpp"
#include "engine/robot.hpp"
#include "mazes/maze.hpp"

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace evonav::study {

struct ViewerEpisode {
  std::string group;   // the chooser's group: a case name ("cpnc-moop"), a table's row name, or "figures"
  std::string label;   // the chooser's entry
  std::string maze;    // key into ViewerData::mazes
  std::string figure;  // the figure this episode draws, relative to the page (optional): it gets a replay button
  engine::RobotSpec robot;
  int max_steps = 200;            // F1 and F2 so far are the sums of their terms over it
  engine::EpisodeResult episode;  // with its trajectory
};

struct ViewerData {
  std::map<std::string, mazes::Maze> mazes;
  std::vector<ViewerEpisode> episodes;
  std::size_t left_out = 0;   // episodes not included (over the size limit)
  std::size_t max_steps = 0;  // the most trajectory entries the page carries (0: kViewerMaxSteps)
};

// The most trajectory entries a page carries unless ViewerData::max_steps says otherwise (about 60 bytes each in
// report-data.js, so about 19 MB): episodes past it are counted in left_out.
inline constexpr std::size_t kViewerMaxSteps = 300'000;
// Adds `e` unless the page is full.
void add_episode(ViewerData& data, ViewerEpisode e);

// The markdown the reports write (headings, paragraphs, pipe tables, lists, images, links, bold, italics, code) as
// HTML, tables with a head and a body.
std::string markdown_html(const std::string& markdown);
std::string viewer_data_js(const ViewerData& data);
// The whole page: `markdown` converted, with the viewer when the page's report-data.js holds `episodes` episodes
// (`left_out` more were left out).
std::string report_html(const std::string& markdown, const std::string& title, std::size_t episodes,
                        std::size_t left_out = 0);

// Writes DIR/report.html (and DIR/report-data.js with the episodes, removing a stale one when there are none),
// atomically. Returns the page's path.
std::string write_report_html(const std::string& dir, const std::string& markdown, const std::string& title,
                              const ViewerData& data);

// How many episodes (and left out) the report-data.js of DIR holds; nullopt when it has none. Throws io::InputError
// for a file that is not one this program wrote.
std::optional<std::pair<std::size_t, std::size_t>> report_data_counts(const std::string& dir);

}  // namespace evonav::study
