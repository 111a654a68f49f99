// SPDX-License-Identifier: GPL-3.0-or-later
// render_sequence: the simulation, drawing and encoding threads of a frame sequence.
#include "app/frames/frame_sequence.h"

#include <nlohmann/json.hpp>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <fstream>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <filesystem>
#include <future>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "app/lib/build_info.h"
#include "app/lib/config.h"
#include "app/lib/format.h"
#include "app/lib/output.h"
#include "app/lib/plots.h"
#include "app/lib/run_outputs.h"
#include "app/lib/statistics.h"
#include "app/lib/vtk_writer.h"
#include "render/offscreen_renderer.h"
#include "render/png_encoder.h"
#include "render/thread_priority.h"
#include "sim/snapshot.h"

namespace fragsim {
namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string frame_name(int index) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "frame_%06d.png", index);
  return buffer;
}

// Thrown on the simulation thread when the renderer has stopped, to end run_headless early.
struct RenderStopped : std::runtime_error {
  RenderStopped() : std::runtime_error("the renderer stopped") {}
};

}  // namespace

PngText frame_metadata(const Snapshot& s, const Config& config, const char* mode, const std::string& hash) {
  return {{"Software", build_identity()}, {"time_s", format_exact(s.time)}, {"step", std::to_string(s.step)},
          {"config_hash", hash},          {"scene", config.name},           {"mode", mode}};
}

namespace {

// Removes frame_NNNNNN.png files of an earlier run in dir; returns how many.
int remove_old_frames(const std::string& dir) {
  static const std::regex pattern("frame_[0-9]{6}\\.png");
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_regular_file(ec) && std::regex_match(entry.path().filename().string(), pattern)) {
      fs::remove(entry.path(), ec);
      ++removed;
    }
  }
  return removed;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Argument parsing

int frame_every(std::optional<int> every, std::optional<double> fps, double dt) {
  if (every && *every < 1)
    throw std::invalid_argument("--every " + std::to_string(*every) + ": expected a positive number of steps");
  if (fps && !(*fps > 0 && std::isfinite(*fps)))
    throw std::invalid_argument("--fps " + format_general(*fps) +
                                ": expected a positive rate (frames per simulated second)");
  if (every && fps)
    throw std::invalid_argument("--every " + std::to_string(*every) + " and --fps " + format_general(*fps) +
                                ": give one of them");
  if (every) return *every;
  const double period = fps ? 1.0 / *fps : 2e-5;  // s of simulated time between frames
  const double steps = std::round(period / dt);
  if (!(steps <= std::numeric_limits<int>::max()))
    throw std::invalid_argument((fps ? "--fps " + format_general(*fps) : "the default frame interval") +
                                ": a frame every " + format_general(period) +
                                " s of simulated time is more than 2^31 - 1 steps of run.dt = " + format_general(dt) +
                                " s" + (fps ? "" : "; give --every"));
  return std::max(1, static_cast<int>(steps));
}

void parse_frame_size(const std::string& text, int* width, int* height) {
  static const std::regex pattern("([0-9]{1,5})[xX]([0-9]{1,5})");
  std::smatch m;
  const std::string expected = "expected WxH, e.g. 1000x1000, each side " + std::to_string(kMinFrameSide) + " to " +
                               std::to_string(kMaxFrameSide) + " px";
  if (!std::regex_match(text, m, pattern)) throw std::invalid_argument("--size '" + text + "': " + expected);
  const int w = std::stoi(m[1]), h = std::stoi(m[2]);
  if (w < kMinFrameSide || h < kMinFrameSide || w > kMaxFrameSide || h > kMaxFrameSide)
    throw std::invalid_argument("--size '" + text + "': " + expected);
  *width = w;
  *height = h;
}

ViewChoice parse_view(const std::string& text) {
  ViewChoice v;
  if (text == "initial") return v;
  if (text == "fit") {
    v.kind = ViewChoice::kFit;
    return v;
  }
  std::stringstream in(text);
  double c[4];
  char comma = 0;
  if (in >> c[0] >> comma && comma == ',' && in >> c[1] >> comma && comma == ',' && in >> c[2] >> comma &&
      comma == ',' && in >> c[3] && in.eof()) {
    v.kind = ViewChoice::kFixed;
    v.rect = ViewRect{c[0], c[1], c[2], c[3]};
    if (!v.rect.empty()) return v;
  }
  throw std::invalid_argument("--view '" + text +
                              "': expected initial, fit or X0,Y0,X1,Y1 in cm with X0 < X1, Y0 < Y1");
}

double default_strain_scale(const SceneDef& scene) { return scene.physics.t_eps; }

size_t snapshot_queue_capacity(const SceneDef& scene) {
  const LatticeDef& l = scene.lattice;
  const double area = l.shape == SolidShape::kDisc ? M_PI * 0.25 * l.diameter * l.diameter : l.width * l.height;
  const double polygons = std::max(1.0, area / (l.cell * l.cell));
  // Per polygon: x, y, phi, vx, vy, omega, fragment; about 3 beams: intact, ratio, strain, 2 angles.
  const double bytes = polygons * (6 * 8 + 4 + 3 * (1 + 4 * 8));
  return static_cast<size_t>(std::clamp(256e6 / bytes, 4.0, 1024.0));
}

// ---------------------------------------------------------------------------------------------
// render_sequence

namespace {

// The simulation thread's part: run_headless with the frame (and VTK) hooks. Snapshots go into
// the queue; the old frames are cleared once the renderer has started (renderer_ok), so that a
// renderer that cannot start loses nothing of an earlier sequence.
void simulate(const Config& config, const SequenceSettings& settings, SnapshotQueue* snapshots,
              std::shared_future<bool> renderer_ok, SequenceResult* result) {
  RunOptions options;
  options.out_dir = settings.out_dir;
  options.progress = settings.progress;
  options.interrupt = settings.interrupt;
  options.allow_large = settings.allow_large;
  options.threads = settings.threads;
  // Frames and VTK files share the snapshots, each on its own interval (SnapshotFanOut).
  SnapshotFanOut fan;
  fan.add(settings.every, [snapshots](const std::shared_ptr<const Snapshot>& s) {
    if (!snapshots->push(s)) throw RenderStopped();
  });
  std::unique_ptr<VtkSeries> vtk;
  if (settings.vtk_every > 0) {
    vtk = std::make_unique<VtkSeries>(settings.out_dir, VtkProvenance{config_hash(config), config.name},
                                      settings.vtk_compress);
    fan.add(settings.vtk_every, [&](const std::shared_ptr<const Snapshot>& s) { vtk->write(*s); });
  }
  const RunHooks hooks = fan.hooks([&] {
    if (!renderer_ok.get()) throw RenderStopped();
    remove_old_frames(settings.out_dir);
    remove_output(settings.out_dir, "frames.csv");
    remove_output(settings.out_dir, "frames.mp4");
    if (vtk)
      vtk->start();
    else
      remove_vtk_output(settings.out_dir);
  });
  result->run = run_headless(config, options, hooks);
  try {
    fan.finish();  // the final state to a series whose interval it was not on
  } catch (...) {
    remove_output(settings.out_dir, "summary.json");  // written already: the folder must not look complete
    throw;
  }
  result->vtk_files = vtk ? vtk->written() : 0;
}

bool contains(const ViewRect& outer, const ViewRect& inner) {
  return inner.x0 >= outer.x0 && inner.y0 >= outer.y0 && inner.x1 <= outer.x1 && inner.y1 <= outer.y1;
}

// The drawing thread's part: pops snapshots until the queue closes, draws each offscreen and
// hands the pixels to the PNG encoder; returns frames.csv's text. Interrupted, it drops the
// frames still queued (the run ends after its step).
std::string draw_frames(const Config& config, const SequenceSettings& settings, SnapshotQueue* snapshots,
                        OffscreenRenderer* renderer, PngEncoderQueue* encoder, SequenceResult* result) {
  std::string index = "frame,file,step,time_s\n";
  const std::string hash = config_hash(config);
  DrawOptions draw = settings.draw;
  bool first = true;
  while (std::shared_ptr<const Snapshot> s = snapshots->pop()) {
    if (settings.interrupt && *settings.interrupt) continue;
    const auto t0 = Clock::now();
    if (first) {
      if (settings.view.kind == ViewChoice::kInitial) draw.view = with_plate(model_bounds(*s->model, 0.06), *s);
      if (settings.view.kind == ViewChoice::kFixed) draw.view = settings.view.rect;
      first = false;
    }
    // Every polygon's box (centroid +- bounding radius) in this frame: O(polygons), small beside
    // the drawing.
    const ViewRect extent = snapshot_bounds(*s, 0);
    result->extent = union_of(result->extent, extent);
    if (settings.view.kind == ViewChoice::kFit) {
      // The fit view only grows: the union of every frame's extent so far, so the picture does
      // not zoom back and forth between frames (and a fragment that came back stays in view).
      // With a plate, a band of it under the solid (with_plate).
      draw.view = union_of(draw.view, with_plate(snapshot_bounds(*s, 0.03), *s));
    } else if (result->first_frame_outside < 0 && !contains(draw.view, extent)) {
      result->first_frame_outside = result->frames;
      result->first_time_outside = s->time;
    }
    PngEncoderQueue::Job job;
    job.name = frame_name(result->frames);
    renderer->render(*s, draw, &job.image);
    job.text = frame_metadata(*s, config, colour_mode_name(draw.mode), hash);
    // The region drawn (cm: x0,y0,x1,y1; a wider or taller frame shows more around it).
    job.text.emplace_back("view_cm", format_exact(draw.view.x0) + "," + format_exact(draw.view.y0) + "," +
                                         format_exact(draw.view.x1) + "," + format_exact(draw.view.y1));
    result->draw_s += seconds_since(t0);
    index += std::to_string(result->frames) + "," + job.name + "," + std::to_string(s->step) + "," +
             format_exact(s->time) + "\n";
    encoder->push(std::move(job));
    ++result->frames;
  }
  encoder->finish();
  return index;
}

}  // namespace

// Steps: start the simulation thread (simulate), start the renderer at a lower priority, draw
// (draw_frames), join; then a failed frame removes summary.json, an interrupt marks it
// incomplete, and frames.csv indexes what was drawn.
SequenceResult render_sequence(const Config& config, const SequenceSettings& settings) {
  const auto start = Clock::now();
  std::error_code ec;
  const bool folder_existed = fs::exists(settings.out_dir, ec);
  SequenceResult result;
  // Whether the renderer started: the run clears the old frames only once it has (without
  // OSMesa it fails at once, and an earlier sequence must not be lost to that).
  std::promise<bool> renderer_started;
  std::shared_future<bool> renderer_ok = renderer_started.get_future().share();
  bool renderer_reported = false;
  SnapshotQueue snapshots(settings.snapshot_capacity ? settings.snapshot_capacity
                                                     : snapshot_queue_capacity(config.scene));

  // The simulation thread first, at the caller's priority; it inherits it from this thread.
  std::exception_ptr simulation_error;
  std::thread simulation([&] {
    const double cpu0 = thread_cpu_seconds();
    try {
      simulate(config, settings, &snapshots, renderer_ok, &result);
    } catch (...) {
      simulation_error = std::current_exception();
    }
    result.simulation_cpu_s = thread_cpu_seconds() - cpu0;
    snapshots.close();
  });

  // Then this thread draws, at a lower priority (as do llvmpipe's and the encoder's threads,
  // which inherit it): when the cores are busy, the simulation gets them first.
  lower_thread_priority(kRenderNiceIncrement);
  std::string index;
  std::exception_ptr render_error;
  std::unique_ptr<PngEncoderQueue> encoder;
  try {
    OffscreenRenderer renderer(settings.width, settings.height);  // fails at once without OSMesa
    renderer_started.set_value(true);
    renderer_reported = true;
    result.renderer = renderer.description();
    const std::string dir = settings.out_dir;
    encoder = std::make_unique<PngEncoderQueue>(
        [dir](const std::string& name, const std::string& png) { write_file_atomic(dir, name, png); },
        settings.encoder_capacity, settings.encoder_threads);
    index = draw_frames(config, settings, &snapshots, &renderer, encoder.get(), &result);
  } catch (...) {
    render_error = std::current_exception();
    if (!renderer_reported) renderer_started.set_value(false);
    snapshots.close();  // the simulation's next push fails and ends the run
  }
  simulation.join();
  if (render_error) {
    // The run may have finished and written a complete summary.json before the frame failed.
    remove_output(settings.out_dir, "summary.json");
    if (!folder_existed) fs::remove(settings.out_dir, ec);  // a folder made for it, if empty
    std::rethrow_exception(render_error);
  }
  if (simulation_error) std::rethrow_exception(simulation_error);
  write_file_atomic(settings.out_dir, "frames.csv", index);
  if (settings.interrupt && *settings.interrupt) {  // in any phase, even after the simulation ended
    mark_render_interrupted(settings.out_dir, result.frames);
    result.run.complete = false;
    result.run.stop_reason = StopReason::kInterrupted;
  }
  result.encode_s = encoder->encode_seconds();
  result.draw_blocked_s = encoder->blocked_seconds();
  result.simulation_blocked_s = snapshots.blocked_seconds();
  result.wall_s = seconds_since(start);
  return result;
}

}  // namespace fragsim
