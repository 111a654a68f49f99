// SPDX-License-Identifier: GPL-3.0-or-later
// The offscreen frame-sequence pipeline behind `fragsim render` and `fragsim figures` (render/ library).
//
// Threads of `fragsim render` (render_sequence):
//   simulation  runs run_headless; every N steps its RunHooks.on_frame copies the World into a
//               Snapshot and pushes it into a bounded SnapshotQueue (blocks only when the
//               renderer is that far behind)
//   main        (the caller) owns the OSMesa context: pops snapshots, draws them, reads the
//               pixels back and pushes them to the PNG encoder queue
//   encoder(s)  encode PNGs and write them atomically (PngEncoderQueue)
// The drawing side runs at a lower priority (nice +10: the caller after it has started the
// simulation thread, llvmpipe's and the encoder's threads), so that on busy cores rendering
// never takes CPU time from the simulation; the caller keeps that priority afterwards.
#pragma once

#include <csignal>
#include <optional>
#include <string>
#include <vector>

#include "app/lib/run.h"
#include "render/frame_geometry.h"
#include "render/png_io.h"
#include "sim/snapshot.h"

namespace fragsim {

// The frame step for --every / --fps (one or neither); throws std::invalid_argument naming
// the option and its value. Neither: a frame every 20 us of simulated time.
int frame_every(std::optional<int> every, std::optional<double> fps, double dt);
// "WxH" -> width, height; throws std::invalid_argument naming the value.
void parse_frame_size(const std::string& text, int* width, int* height);
// "initial" | "fit" | "X0,Y0,X1,Y1"; throws std::invalid_argument naming the value.
struct ViewChoice {
  enum Kind { kInitial, kFit, kFixed } kind = kInitial;
  ViewRect rect;
};
ViewChoice parse_view(const std::string& text);
// Default strain colour scale for a scene: the stretching threshold t_eps.
double default_strain_scale(const SceneDef& scene);
// How many snapshots the simulation may run ahead of the renderer: about 256 MB of them
// (estimated from the solid's size; 4 to 1024), so that a slower renderer delays only the end
// of the pipeline, not the simulation.
size_t snapshot_queue_capacity(const SceneDef& scene);

struct SequenceSettings {
  std::string out_dir;
  int width = 1000, height = 1000;
  int every = 20;    // steps between frames
  DrawOptions draw;  // its view is resolved from `view` and the first frame
  ViewChoice view;
  bool progress = false;  // run_headless's progress bar
  int encoder_threads = 1;
  size_t snapshot_capacity = 0;                           // frames the simulation may run ahead of the renderer
                                                          // (0: snapshot_queue_capacity(scene))
  size_t encoder_capacity = 4;                            // frames waiting for the encoder
  const volatile std::sig_atomic_t* interrupt = nullptr;  // RunOptions::interrupt
  bool allow_large = false;                               // RunOptions::allow_large
  int threads = 1;                                        // RunOptions::threads
  int vtk_every = 0;                                      // steps between VTK files (app/lib/vtk_writer.h; 0: none)
  bool vtk_compress = false;
};

struct SequenceResult {
  RunResult run;
  int frames = 0;
  double wall_s = 0;                // s, the whole pipeline
  double draw_s = 0;                // s, main thread: geometry, GL drawing and read-back
  double encode_s = 0;              // s, encoder threads: PNG encoding and writing
  double simulation_cpu_s = 0;      // s, CPU time of the simulation thread
  double simulation_blocked_s = 0;  // s, the simulation waited for the renderer
  double draw_blocked_s = 0;        // s, the renderer waited for the encoder
  std::string renderer;             // GL renderer description
  int vtk_files = 0;                // times written to fragsim.pvd
  // A fixed view (--view initial or X0,Y0,X1,Y1) that polygons left: the first frame (and its
  // time, s) where a polygon's box is not inside the view; -1 when every frame holds them all.
  int first_frame_outside = -1;
  double first_time_outside = 0;
  ViewRect extent;  // cm, every polygon's box over every frame drawn
};

// Runs the scene with run_headless on its own thread and writes frame_000000.png, ... (tEXt:
// time_s, step, config_hash, scene, mode), frames.csv and the run's outputs into out_dir, and
// with vtk_every the VTK series (written on the simulation thread; an earlier one is removed
// either way once the run is accepted).
// An earlier sequence's frames, frames.csv and frames.mp4 are removed once the run is accepted
// (a run refused for its config or time step removes only summary.json, and a folder it made);
// if drawing or writing a frame fails, summary.json is removed too, so the folder never looks
// complete. Interrupted (settings.interrupt), it stops drawing: the frames queued are dropped.
SequenceResult render_sequence(const Config& config, const SequenceSettings& settings);

// The tEXt chunks of a frame: Software, time_s, step, config_hash, scene, mode.
PngText frame_metadata(const Snapshot& s, const Config& config, const char* mode, const std::string& hash);

}  // namespace fragsim
