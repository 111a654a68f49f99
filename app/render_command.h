// `fragsim render` and `fragsim figures`: offscreen PNG frame sequences (render/ library).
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

#include "app/run.h"
#include "render/frame_geometry.h"

namespace fragsim {

struct RenderArgs {
  std::string config;               // scene file or name
  std::vector<std::string> sets;    // --set overrides
  std::string out_dir;              // --out
  std::optional<int> every;         // --every N: a frame every N steps
  std::optional<double> fps;        // --fps F: frames per second of simulated time (5e4: every 20 us)
  std::string size = "1000x1000";   // --size WxH
  std::string mode = "auto";        // --mode: auto | ratio | strain | fragments | speed | plain
                                    // (auto: strain when breaking is off, else ratio)
  bool mp4 = false;                 // --mp4: also write frames.mp4 when ffmpeg is on the PATH
  bool quiet = false;
  std::string view = "initial";     // --view: initial | fit | X0,Y0,X1,Y1 (cm)
  double strain_scale = 0;          // --strain-scale: |eps| at the colour bar's ends (0: automatic)
  double speed_scale = 0;           // --speed-scale: m/s at the colour bar's top (0: each frame's 99th percentile)
  double mp4_rate = 25;             // --mp4-rate: frames per second of the video
  // Set by a signal handler: the run ends after the current step, the frames so far are kept
  // and indexed, and summary.json says "complete": false (exit 130).
  const volatile std::sig_atomic_t* interrupt = nullptr;
};

struct FiguresArgs {
  std::string out_dir;
  std::string size = "1000x1000";
  bool quiet = false;
};

int render_command(const RenderArgs& args);
int figures_command(const FiguresArgs& args);

// ---- the pipeline behind `fragsim render`, for the tests and the benchmark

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
  int every = 20;                   // steps between frames
  DrawOptions draw;                 // its view is resolved from `view` and the first frame
  ViewChoice view;
  bool progress = false;            // run_headless's progress bar
  int encoder_threads = 1;
  size_t snapshot_capacity = 0;     // frames the simulation may run ahead of the renderer
                                    // (0: snapshot_queue_capacity(scene))
  size_t encoder_capacity = 4;      // frames waiting for the encoder
  const volatile std::sig_atomic_t* interrupt = nullptr;  // RunOptions::interrupt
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
};

// Runs the scene with run_headless on its own thread and writes frame_000000.png, ... (tEXt:
// time_s, step, config_hash, scene, mode), frames.csv and the run's outputs into out_dir.
// An earlier sequence's frames, frames.csv and frames.mp4 are removed once the run is accepted
// (a run refused for its config or time step removes only summary.json, and a folder it made);
// if drawing or writing a frame fails, summary.json is removed too, so the folder never looks
// complete. Interrupted (settings.interrupt), it stops drawing: the frames queued are dropped.
SequenceResult render_sequence(const Config& config, const SequenceSettings& settings);

}  // namespace fragsim
