// Animations of one episode: a frame every few steps, drawn off-screen by the Canvas, encoded as a GIF (giflib, one
// fixed palette, so the same episode gives the same bytes) or an MP4 (the ffmpeg program, fed raw frames through a
// pipe, spawned without a shell). Each frame shows the maze with its consumed targets faded, the robot disc and
// heading, the 8 IR rays drawn to the distance each reading implies, the 8 target cones shaded by their readings,
// the trail so far (by Kohonen class for a controller with classes, else by time) and, in a side panel, the 16
// inputs as bars, the two wheel speeds, the winning class, the step and F1, F2 so far.
//
// Frame k shows the pose after step k with what the robot sensed there and did next: the inputs, wheels and class
// of trajectory[k + 1]. The last frame shows the final pose, where nothing more was sensed.
#pragma once

#include "engine/episode.hpp"
#include "engine/robot.hpp"
#include "mazes/maze.hpp"
#include "render/figure.hpp"
#include "render/png.hpp"

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

namespace evonav::render {

struct AnimationSpec {
  engine::EpisodeResult episode;  // with its trajectory (EpisodeOptions::record)
  engine::RobotSpec robot;        // body radius, sensor places, ranges and spans, wheel range
  int max_steps = 200;            // the episode budget: F1 and F2 so far are the sums of their terms over it
  std::string title;
};

struct AnimationOptions {
  int frame_every = 1;  // steps per frame (the last step always has a frame)
  double fps = 10.0;
  int width = 720, height = 400;
  bool panel = true;
  std::function<bool()> should_stop;  // polled between frames (a signal): true abandons the file
};

// The steps that get a frame: 0, every, 2 every, ... and the last step. (Inline: the command line, which opens the
// renderer library only to draw, counts frames too.)
inline std::vector<int> animation_steps(int last_step, int every) {
  std::vector<int> steps;
  for (int s = 0; s < last_step; s += std::max(1, every)) steps.push_back(s);
  steps.push_back(std::max(0, last_step));
  return steps;
}
// Where the arena lies in a frame.
Frame animation_frame_geometry(const mazes::Maze& maze, const AnimationOptions& options);
// The frame at `step` (0 .. trajectory size - 1).
Image animation_frame(const mazes::Maze& maze, const AnimationSpec& spec, const AnimationOptions& options, int step);

// Writes the animation to `path`: a .gif or a .mp4, by its extension. No file is left if anything fails, or when
// `should_stop` said so (then it returns false). Throws io::InputError for another extension, an unwritable path,
// or (MP4) when ffmpeg is missing or fails.
bool write_animation(const mazes::Maze& maze, const AnimationSpec& spec, const AnimationOptions& options,
                     const std::string& path);

// Whether the ffmpeg program can be started.
bool ffmpeg_available();

}  // namespace evonav::render
