// Renderer benchmark (prints figures; not a test):
//  1. one 1000 x 1000 frame of the paper's ~1100-polygon disc: geometry, GL drawing and
//     read-back, PNG encoding (issue target: render + encode well under 0.2 s on llvmpipe);
//  2. the explosion's simulation wall time with 100 frames rendered against no rendering
//     (target: < 25 % slower).
// Usage: fragsim_bench_render [--size WxH] [--repeat N] [--samples N] [--skip-sequence]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "app/config.h"
#include "app/render_command.h"
#include "app/run.h"
#include "render/font.h"
#include "render/offscreen_renderer.h"
#include "render/png_io.h"
#include "sim/scene.h"
#include "sim/snapshot.h"

using namespace fragsim;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  std::string size = "1000x1000";
  int repeat = 10, samples = 4;
  bool sequence = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--size") && i + 1 < argc) size = argv[++i];
    else if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--samples") && i + 1 < argc) samples = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--skip-sequence")) sequence = false;
    else {
      std::fprintf(stderr, "usage: %s [--size WxH] [--repeat N] [--samples N] [--skip-sequence]\n", argv[0]);
      return 2;
    }
  }
  int width = 0, height = 0;
  parse_frame_size(size, &width, &height);

  // ---- 1. one frame of the paper's disc, 300 steps into the explosion (a visible wave)
  const Config config = load_config(resolve_scene_path("explosion"));
  Scene scene = build_scene(config.scene);
  for (int k = 0; k < 300; ++k) scene.world->step();
  const auto snapshot = make_snapshot(*scene.world);
  std::printf("scene: %s, %d polygons, %d beams, t = %.3g ms\n", config.scene.name.c_str(),
              snapshot->model->polygon_count, snapshot->model->beam_count, snapshot->time * 1e3);

  OffscreenRenderer renderer(width, height, samples);
  std::printf("renderer: %s\n", renderer.description().c_str());
  for (ColourMode mode : {ColourMode::kRatio, ColourMode::kStrain, ColourMode::kFragments}) {
    DrawOptions options;
    options.mode = mode;
    options.view = model_bounds(*snapshot->model, 0.06);
    std::vector<double> geometry, draw, encode_fast, encode_default;
    size_t bytes_fast = 0, bytes_default = 0;
    Image image;
    renderer.render(*snapshot, options, &image);  // warm-up
    for (int r = 0; r < repeat; ++r) {
      auto t0 = Clock::now();
      const FrameGeometry frame = build_frame(*snapshot, options, &renderer.font(), width, height);
      geometry.push_back(since(t0));
      t0 = Clock::now();
      renderer.render(*snapshot, options, &image);
      draw.push_back(since(t0));
      t0 = Clock::now();
      bytes_fast = encode_png(image, {{"time_s", "0"}}, kFastPngLevel).size();
      encode_fast.push_back(since(t0));
      t0 = Clock::now();
      bytes_default = encode_png(image, {{"time_s", "0"}}, 6).size();
      encode_default.push_back(since(t0));
    }
    std::printf("%dx%d %-9s  geometry %5.1f ms | render (geometry + GL + read-back) %5.1f ms | PNG level %d %5.1f ms "
                "(%zu kB), level 6 %5.1f ms (%zu kB) | render + encode %5.1f ms  (medians of %d)\n",
                width, height, colour_mode_name(mode), 1e3 * median(geometry), 1e3 * median(draw), kFastPngLevel,
                1e3 * median(encode_fast), bytes_fast / 1024, 1e3 * median(encode_default), bytes_default / 1024,
                1e3 * (median(draw) + median(encode_fast)), repeat);
  }
  if (!sequence) return 0;

  // ---- 2. simulation wall time: no frames vs 100 frames (the `fragsim render` pipeline)
  const std::string dir = (std::filesystem::temp_directory_path() / "fragsim_bench_render").string();
  RunOptions plain;
  plain.out_dir = dir + "/plain";
  const RunResult base = run_headless(config, plain);
  SequenceSettings settings;
  settings.out_dir = dir + "/frames";
  settings.width = width;
  settings.height = height;
  settings.every = static_cast<int>(std::max<int64_t>(1, base.steps / 99));
  settings.draw.mode = ColourMode::kRatio;
  const SequenceResult frames = render_sequence(config, settings);
  std::printf("simulation to the stop rule: %lld steps, t = %.3g ms\n", static_cast<long long>(base.steps),
              base.sim_time_s * 1e3);
  std::printf("  no rendering:   simulation %.2f s\n", base.wall_s);
  std::printf("  %3d frames:     simulation %.2f s (%+.1f %%; it waited %.2f s for the renderer), whole pipeline %.2f s "
              "(%+.1f %%)\n",
              frames.frames, frames.run.wall_s, 100 * (frames.run.wall_s / base.wall_s - 1), frames.simulation_blocked_s,
              frames.wall_s, 100 * (frames.wall_s / base.wall_s - 1));
  std::printf("  per frame:      drawing %.1f ms (main thread), PNG %.1f ms (encoder thread)\n",
              1e3 * frames.draw_s / std::max(1, frames.frames), 1e3 * frames.encode_s / std::max(1, frames.frames));
  std::filesystem::remove_all(dir);
  return 0;
}
