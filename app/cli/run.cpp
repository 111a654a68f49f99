// SPDX-License-Identifier: GPL-3.0-or-later
// `fragsim run CONFIG`: a scene headless, to the stop rule or run.t_max, with its outputs.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/cli/cli.h"
#include "app/lib/resources.h"
#include "app/lib/run.h"

namespace fragsim::cli {

namespace {

// --dry-run: what the run would be, without writing anything.
int dry_run(const Config& config, int threads, bool allow_large) {
  const MemoryEstimate estimate = estimate_memory(config.scene);
  std::printf("%s: about %.3g polygons, memory estimate %s (%s available)\n", config.name.c_str(), estimate.polygons,
              format_bytes(estimate.bytes).c_str(), format_bytes(available_memory()).c_str());
  check_memory(config, 1, allow_large);
  install_signal_handlers();  // the build may take a while: a signal ends it at once
  const Scene scene = build_scene(config.scene, threads);
  const Model& model = scene.world->model();
  const Stability s = scene.world->stability();
  std::printf(
      "%d polygons, %d beams; run.dt = %g s: omega*dt %.3g (lower bound) to %.3g (upper bound), Gear limit %.2g\n",
      model.polygon_count, model.beam_count, config.scene.physics.dt, s.lower_omega_dt(), s.upper_omega_dt(),
      kGearStableOmegaDt);
  check_stability(s, config.source);
  std::printf("dry run: nothing was written\n");
  return 0;
}

}  // namespace

Command add_run(CLI::App& app) {
  struct Args {
    std::string config, out_dir;
    std::vector<std::string> sets;
    OutputArgs output;
    int threads = 0;
    double checkpoint_every = 0;
    bool allow_large = false, dry_run = false;
    VtkArgs vtk;
  };
  auto args = std::make_shared<Args>();
  CLI::App* run = app.add_subcommand("run", "run a scene headless and write its outputs");
  run->add_option("config", args->config,
                  "scene config file, or a scene name from assets/scenes (explosion, impact, uniaxial)")
      ->required();
  run->add_option("--set", args->sets, "override a key: section.key=value (repeatable)");
  run->add_option("--out", args->out_dir, "output folder (default: out/<scene name>)")->check(kNonEmptyPath);
  add_output_options(run, &args->output);
  run->add_option("--checkpoint-every", args->checkpoint_every, "write DIR/checkpoint.bin every T s of simulated time")
      ->check(kPositiveSeconds);
  run->add_option("--threads", args->threads,
                  "threads of the step (default 0: all cores; results are identical for any count)")
      ->check(kThreadCount);
  run->add_flag("--allow-large", args->allow_large,
                "run even when the solid's memory estimate exceeds the available memory");
  run->add_flag("--dry-run", args->dry_run,
                "build the solid and print its size, memory estimate and stability figures; run nothing");
  add_vtk_options(run, &args->vtk);
  return {run, [args] {
            const std::string path = scene_path_or_list(args->config);
            // The default folder is out/<the file's stem>, the scene's name.
            const std::string out_dir =
                args->out_dir.empty() ? "out/" + std::filesystem::path(path).stem().string() : args->out_dir;
            const Config config = load_config_for_run(path, args->sets, out_dir);
            if (args->dry_run) return dry_run(config, args->threads, args->allow_large);
            return run_config(config, out_dir, args->output.verbosity(), args->threads, args->checkpoint_every, nullptr,
                              args->allow_large, args->vtk);
          }};
}

}  // namespace fragsim::cli
