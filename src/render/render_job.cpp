#include "bubbledem/render/render_job.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>

#include "bubbledem/error.hpp"
#include "bubbledem/base/files.hpp"
#include "render/swarm_data.hpp"
#include "render/compose.hpp"
#include "render/frame_renderer.hpp"
#include "render/staging_dir.hpp"
#include "render/swarm_renderer.hpp"
#include "render/video.hpp"

namespace bubbledem::render {
namespace {

std::string frame_name(size_t i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%04zu.png", i);
  return buf;
}

std::string fixed(double v, int digits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

void check_view(const ViewOptions& v) {
  if (v.width_px < 16 || v.height_px < 16 || v.width_px > 8192 || v.height_px > 8192)
    throw InputError("image size must be 16..8192 pixels per side");
  if (!(v.fov_deg > 1 && v.fov_deg < 170)) throw InputError("--fov-deg must be in (1, 170)");
  if (v.distance_um && !(*v.distance_um > 0)) throw InputError("--distance-um must be > 0");
  if (v.supersample < 1 || v.supersample > 4) throw InputError("--supersample must be 1..4");
}

std::vector<double> planned_times(const RenderJob& job, const RunData& run) {
  if (!job.at.empty()) {
    std::vector<double> t;
    for (const auto& a : job.at) t.push_back(time_of(run, a));
    return t;
  }
  auto ms = [](const std::optional<double>& v) {
    return v ? std::optional<double>(*v * 1e-3) : std::nullopt;
  };
  return frame_times(run, job.fps, ms(job.t_start_ms), ms(job.t_end_ms));
}

// One PNG a frame time into the staging directory, then the MP4 when asked for.
template <class Renderer>
RenderReport write_frames(const RenderJob& job, Renderer& renderer,
                          const std::vector<double>& times, StagingDir& out) {
  RenderReport report;
  for (size_t i = 0; i < times.size(); ++i) {
    write_png(renderer.render(times[i]), out.file(frame_name(i)));
    report.files.push_back(frame_name(i));
  }
  if (job.video) {
    encode_video(out.path(), job.video_fps, out.file("video.mp4"));
    report.files.push_back("video.mp4");
  }
  return report;
}

RenderReport render_sequence(const RenderJob& job, const RunData& run, StagingDir& out) {
  const auto times = planned_times(job, run);
  FrameRenderer renderer(run, job.view);
  RenderReport report = write_frames(job, renderer, times, out);
  report.note = std::to_string(times.size()) + " frames from " + fixed(times.front() * 1e3, 3) +
                " to " + fixed(times.back() * 1e3, 3) + " ms";
  return report;
}

Panel figure8_panel(FrameRenderer& r, const RunData& run, double t, int i, double rot_deg) {
  const Pose pose = pose_at(run, t);
  Panel p;
  p.image = r.render(t);
  p.label = std::string("(") + char('a' + i) + ")";
  p.caption = "t-tD " + fixed((t - *run.t_D_s) * 1e3, 2) + " ms\nalpha " +
              fixed(pose.alpha_deg, 1) + " deg\nturned " + fixed(rot_deg, 1) + " deg";
  return p;
}

double rotation_since(const RunData& run, double t0, double t) {
  return pose_at(run, t0).q.angularDistance(pose_at(run, t).q) * 180 / std::numbers::pi;
}

nlohmann::json figure8_json(const RenderJob& job, const RunData& run,
                            const std::vector<double>& times) {
  nlohmann::json panels = nlohmann::json::array();
  for (size_t i = 0; i < times.size(); ++i) {
    const Pose pose = pose_at(run, times[i]);
    panels.push_back({{"label", std::string(1, char('a' + i))}, {"t_s", times[i]},
                      {"t_after_D_ms", (times[i] - *run.t_D_s) * 1e3},
                      {"alpha_deg", pose.alpha_deg}, {"attached", pose.attached},
                      {"rotation_from_D_deg", rotation_since(run, *run.t_D_s, times[i])}});
  }
  return {{"run", run.dir}, {"until", job.figure8_span.until},
          {"spacing", job.figure8_span.spacing == Spacing::time ? "time" : "rotation"},
          {"panel_width_px", job.view.width_px}, {"panel_height_px", job.view.height_px},
          {"columns", 4}, {"rows", 2}, {"panels", panels}};
}

RenderReport render_figure8(const RenderJob& job, const RunData& run, StagingDir& out) {
  const auto times = figure8_times(run, job.figure8_span);
  FrameRenderer renderer(run, job.view);
  std::vector<Panel> panels;
  for (size_t i = 0; i < times.size(); ++i)
    panels.push_back(figure8_panel(renderer, run, times[i], int(i),
                                   rotation_since(run, *run.t_D_s, times[i])));
  write_png(compose_grid(panels, GridLayout{}), out.file("figure8.png"));
  io::write_file_atomic(out.file("figure8.json"), figure8_json(job, run, times).dump(2) + "\n");
  RenderReport report;
  report.files = {"figure8.png", "figure8.json"};
  report.note = "figure 8 spans D (" + fixed(*run.t_D_s * 1e3, 3) + " ms) to " +
                fixed(times.back() * 1e3, 3) + " ms, turning " +
                fixed(rotation_since(run, times.front(), times.back()), 1) + " deg";
  return report;
}

// A swarm has many particles: one to follow, one path or one attachment to compose is not there.
void check_swarm_options(const RenderJob& job) {
  auto refuse = [&job](const std::string& option, const std::string& why) {
    throw InputError(job.run_dir + " is a swarm directory (swarm.json): " + option +
                     " is not available for a swarm (" + why + ")");
  };
  if (job.figure8) refuse("--figure8", "it composes one particle's attachment");
  if (job.view.draw_path) refuse("--path", "it draws one particle's path");
  if (job.view.mode == CameraMode::follow) refuse("--camera follow", "it follows one particle");
}

std::vector<double> swarm_times(const RenderJob& job, const SwarmData& swarm) {
  std::vector<double> t;
  for (const auto& a : job.at) t.push_back(time_in_span(swarm.t_first_s, swarm.t_last_s, a));
  if (!t.empty()) return t;
  auto s = [](const std::optional<double>& v) {
    return v ? std::optional<double>(*v * 1e-3) : std::nullopt;
  };
  return frame_times(swarm.t_first_s, swarm.t_last_s, job.fps, s(job.t_start_ms), s(job.t_end_ms));
}

RenderReport run_swarm_render_job(const RenderJob& job) {
  check_swarm_options(job);
  const SwarmData swarm = load_swarm(job.run_dir);  // all input checks before any output
  check_view(job.view);
  const auto times = swarm_times(job, swarm);
  if (job.video && !ffmpeg_available()) encode_video("", 0, "");  // throws the clear message
  StagingDir out(job.out_dir);
  SwarmRenderer renderer(swarm, job.view);
  RenderReport report = write_frames(job, renderer, times, out);
  out.commit();
  report.note = "swarm of " + std::to_string(swarm.particles.size()) + ": " +
                std::to_string(times.size()) + " frames from " + fixed(times.front() * 1e3, 3) +
                " to " + fixed(times.back() * 1e3, 3) + " ms";
  return report;
}

}  // namespace

RenderReport run_render_job(const RenderJob& job) {
  if (is_swarm_dir(job.run_dir)) return run_swarm_render_job(job);
  const RunData run = load_run(job.run_dir);  // all input checks before any output
  check_view(job.view);
  if (job.video && !ffmpeg_available()) encode_video("", 0, "");  // throws the clear message
  StagingDir out(job.out_dir);
  RenderReport report = job.figure8 ? render_figure8(job, run, out) : render_sequence(job, run, out);
  out.commit();
  return report;
}

}  // namespace bubbledem::render
