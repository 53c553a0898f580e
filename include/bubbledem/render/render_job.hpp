#pragma once
// `bubbledem render`: a run directory in, frames or a Figure-8 composite out.
#include <optional>
#include <string>
#include <vector>

#include "bubbledem/render/frame_plan.hpp"
#include "bubbledem/render/view.hpp"

namespace bubbledem::render {

struct RenderJob {
  std::string run_dir, out_dir;
  ViewOptions view;
  double fps = 200;  // frames per simulated second
  std::optional<double> t_start_ms, t_end_ms;
  std::vector<std::string> at;  // single frames at events or times (ms) instead of a sequence
  bool video = false;
  double video_fps = 25;  // playback rate of the MP4
  bool figure8 = false;
  Figure8Span figure8_span;
};

struct RenderReport {
  std::vector<std::string> files;  // written, relative to out_dir
  std::string note;                // how the frames were chosen
};

// Validates the run directory before anything is written; renders into a staging directory
// and moves the files into out_dir at the end. Throws InputError on bad input.
RenderReport run_render_job(const RenderJob& job);

}  // namespace bubbledem::render
