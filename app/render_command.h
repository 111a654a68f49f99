// `fragsim render` and `fragsim figures`: offscreen PNG frame sequences (render/ library).
#pragma once

#include <string>
#include <vector>

namespace fragsim {

struct RenderArgs {
  std::string config;               // scene file or name
  std::vector<std::string> sets;    // --set overrides
  std::string out_dir;              // --out
  int every = 0;                    // --every N: a frame every N steps (0: use fps)
  double fps = 0;                   // --fps F: frames per second of simulated time (5e4: every 20 us)
  std::string size = "1000x1000";   // --size WxH
  std::string mode = "ratio";       // --mode: ratio | strain | fragments | speed | plain
  bool mp4 = false;                 // --mp4: also write frames.mp4 when ffmpeg is on the PATH
  bool quiet = false;
};

struct FiguresArgs {
  std::string out_dir;
  std::string size = "1000x1000";
  bool quiet = false;
};

int render_command(const RenderArgs& args);
int figures_command(const FiguresArgs& args);

}  // namespace fragsim
