// SPDX-License-Identifier: GPL-3.0-or-later
// `fragsim elastic`: elastic moduli K and nu against E by uniaxial loading (paper Figs. 3-5).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli/cli.h"
#include "app/lib/config.h"
#include "app/lib/format.h"
#include "app/lib/output.h"
#include "app/lib/plots.h"
#include "app/lib/run.h"
#include "app/lib/uniaxial.h"

namespace fragsim::cli {

namespace {

struct ElasticArgs {
  std::string out_dir;            // default out/elastic
  std::vector<std::string> sets;  // overrides applied to every run
  bool quiet = false;
};

// The paper's range of beam moduli (Figs. 4 and 5), dyn/cm^2.
const double kModuli[] = {1e9, 2e9, 5e9, 1e10, 2e10, 4e10};

// A time step safely inside the Gear limit for this material: omega_upper * dt <= 0.2.
double stable_dt(const Config& config) {
  const Scene scene = build_scene(config.scene);
  const Stability s = scene.world->stability();
  const double dt = config.scene.physics.dt;
  if (s.upper_omega_dt() <= 0.2) return dt;
  return dt * 0.2 / s.upper_omega_dt();
}

// One uniaxial run: a modulus, with or without contacts, pulled or pushed.
struct ModulusRun {
  double E = 0, Y = 0;  // dyn/cm^2
  bool contacts = false, compression = false;
  ElasticFit fit;
  double dt = 0;  // s, the stable step it ran at
  int polygons = 0;
  std::string series_csv;  // its series.csv (the stress-strain curve)
};

ModulusRun run_modulus(const ElasticArgs& args, const std::string& out, double E, bool contacts, bool compression) {
  std::vector<std::string> sets = {"material.E=" + format_general(E),
                                   std::string("contacts.enabled=") + (contacts ? "true" : "false"),
                                   std::string("uniaxial.mode=") + (compression ? "compression" : "elongation")};
  sets.insert(sets.end(), args.sets.begin(), args.sets.end());
  Config config = load_config(resolve_scene_path("uniaxial"), sets);
  config.scene.physics.dt = stable_dt(config);
  char name[96];
  std::snprintf(name, sizeof name, "E%.0e_%s_%s", E, compression ? "compression" : "elongation",
                contacts ? "contacts" : "beams_only");
  RunOptions o;
  o.out_dir = out + "/runs/" + name;
  run_headless(config, o);
  std::ifstream in(o.out_dir + "/summary.json");
  const auto summary = nlohmann::json::parse(in);
  const auto& u = summary["uniaxial"];
  ModulusRun run{E,
                 config.scene.material.Y,
                 contacts,
                 compression,
                 ElasticFit{},
                 config.scene.physics.dt,
                 summary["polygons"].get<int>(),
                 o.out_dir + "/series.csv"};
  if (!u["K_dyn_per_cm2"].is_null()) {
    run.fit.valid = true;
    run.fit.K = u["K_dyn_per_cm2"];
    run.fit.K_r2 = u["K_r2"];
    run.fit.nu = u["nu"];
    run.fit.max_strain = u["max_strain"];
  }
  if (!args.quiet)
    std::printf("E = %.0e %-11s %-10s K = %.4g dyn/cm^2 (K/E = %.3f, R^2 = %.4f), nu = %.3f\n", E,
                compression ? "compression" : "elongation", contacts ? "contacts" : "beams only", run.fit.K,
                run.fit.K / E, run.fit.K_r2, run.fit.nu);
  return run;
}

// elastic.csv: one row per run.
void modulus_columns(CsvRow& r, const ModulusRun& m) {
  r("E_dyn_per_cm2", format_general(m.E))("Y_dyn_per_cm2", format_general(m.Y))("contacts", m.contacts ? "on" : "off")(
      "mode", m.compression ? "compression" : "elongation")("K_dyn_per_cm2", m.fit.K)("K_over_E", m.fit.K / m.E)(
      "K_r2", m.fit.K_r2)("nu", m.fit.nu)("max_strain", m.fit.max_strain)("dt_s", m.dt)("polygons", m.polygons);
}

// elastic_summary.json: the linearity of K(E) under elongation (with contacts), the longitudinal
// wave speeds the moduli predict at E = 5e9, and the compression fronts of the explosion for the
// same material (breaking off), with and without contacts, to compare them with.
nlohmann::ordered_json elastic_summary(const std::vector<ModulusRun>& runs, const ElasticArgs& args,
                                       const std::string& out) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (const ModulusRun& r : runs)
    if (r.contacts && !r.compression && r.fit.valid)
      n += 1, sx += r.E, sy += r.fit.K, sxx += r.E * r.E, sxy += r.E * r.fit.K, syy += r.fit.K * r.fit.K;
  const double r2 = (n * sxy - sx * sy) * (n * sxy - sx * sy) / ((n * sxx - sx * sx) * (n * syy - sy * sy));
  nlohmann::ordered_json result;
  result["K_elongation_linear_in_E_r2"] = r2;
  const Config material = load_config(resolve_scene_path("uniaxial"), args.sets);
  const double rho = material.scene.material.density;
  for (const ModulusRun& r : runs) {
    if (r.E != 5e9 || !r.fit.valid) continue;
    const double c = std::sqrt(r.fit.K / (rho * (1 - r.fit.nu * r.fit.nu)));  // cm/s
    result[std::string(r.contacts ? "contacts_" : "beams_only_") + (r.compression ? "compression" : "elongation") +
           "_c_L_m_per_s"] = c / 100;
  }
  for (int contacts = 1; contacts >= 0; --contacts) {
    Config wave = load_config(resolve_scene_path("explosion"),
                              {"breaking.enabled=false", "run.t_max=1e-3", "material.E=5e9",
                               std::string("contacts.enabled=") + (contacts ? "true" : "false")});
    RunOptions o;
    o.out_dir = out + "/runs/wave_" + (contacts ? "contacts" : "beams_only");
    const RunResult w = run_headless(wave, o);
    result[std::string(contacts ? "contacts" : "beams_only") + "_wave_front_m_per_s"] =
        w.wave && w.wave->valid ? nlohmann::json(w.wave->front_speed / 100) : nlohmann::json(nullptr);
  }
  return result;
}

// The paper's Figs. 3-5 with gnuplot: stress against strain at E = 5e9, K and nu against E. Each
// PNG is drawn by a script beside it (fig3_stress_strain.gp, ...) that names its CSVs relative to
// `out`, so that it runs from there wherever the folder is.
void plot_elastic(const std::string& out, const std::string stress_curves[2]) {
  const std::string axes = "set grid\nset key inside top left opaque box lc rgb '#bbbbbb'\n";
  const auto line = [](size_t k) { return std::string(" lw 2 lc rgb '") + kPalette[k] + "'"; };
  draw_plot(out, "fig3_stress_strain",
            script_preamble("fig3_stress_strain.png", "900,650",
                            "Stress against strain at E = 5e9 dyn/cm^2, from two runs' series.csv") +
                axes +
                "set xlabel 'strain {/Symbol e} = {/Symbol D}L/L'\nset ylabel 'stress {/Symbol s} = F/S (dyn/cm^2)'\n"
                "set title 'Uniaxial loading, E = 5e9, Y = 1e10 dyn/cm^2 (paper Fig. 3)'\n"
                "plot " +
                gnuplot_quoted(path_relative_to(out, stress_curves[0])) + " every ::1 using 18:17 with lines" +
                line(0) + " title 'elongation', " + gnuplot_quoted(path_relative_to(out, stress_curves[1])) +
                " every ::1 using 18:17 with lines" + line(1) + " title 'compression'\n");
  // Figs. 4 and 5: a column of elastic.csv against E, elongation and compression with contacts,
  // and the pure beam lattice under elongation; grep picks one kind of run's rows.
  auto against_E = [&](const char* name, const char* scale, const char* ylabel, const char* title, const char* column,
                       const char* beams_only) {
    auto select = [&](const char* contacts, const char* mode) {
      return "'< grep \"," + std::string(contacts) + "," + mode + ",\" elastic.csv' using 1:" + column;
    };
    draw_plot(out, name,
              script_preamble(std::string(name) + ".png", "900,650",
                              std::string(title) + ", from elastic.csv (column " + column + ")") +
                  axes + "set logscale " + scale + "\nset xlabel 'beam Young modulus E (dyn/cm^2)'\nset ylabel '" +
                  ylabel + "'\nset title '" + title + "'\nplot " + select("on", "elongation") + " with linespoints" +
                  line(0) + " pt 7 title 'elongation', " + select("on", "compression") + " with linespoints" + line(1) +
                  " pt 5 title 'compression', " + select("off", "elongation") + " with linespoints" + line(2) +
                  " dt 2 pt 9 title '" + beams_only + "'\n");
  };
  against_E("fig4_K_vs_E", "xy", "effective Young modulus K (dyn/cm^2)",
            "K against E, Y = 1e10 dyn/cm^2 (paper Fig. 4)", "5", "pure beam lattice, elongation");
  against_E("fig5_nu_vs_E", "x", "Poisson ratio {/Symbol n}", "Poisson ratio against E (paper Fig. 5)", "8",
            "pure beam lattice");
}

// Elongation and compression for E from 1e9 to 4e10 dyn/cm^2 with Y = 1e10, and the pure-beam
// lattice (contacts off); writes elastic.csv, elastic_summary.json and the plots.
int elastic_command(const ElasticArgs& args) {
  const std::string out = args.out_dir.empty() ? std::string("out/elastic") : args.out_dir;
  prepare_output_dir(out);
  remove_output(out, "elastic.csv");
  std::vector<ModulusRun> runs;
  std::string stress_curves[2];  // E = 5e9 with contacts: elongation, compression series.csv
  for (const bool contacts : {true, false})
    for (const double E : kModuli)
      for (const bool compression : {false, true}) {
        runs.push_back(run_modulus(args, out, E, contacts, compression));
        if (contacts && E == 5e9) stress_curves[compression] = runs.back().series_csv;
      }
  write_file_atomic(out, "elastic.csv", csv_text(runs, modulus_columns));
  const nlohmann::ordered_json summary = elastic_summary(runs, args, out);
  write_file_atomic(out, "elastic_summary.json", summary.dump(2) + "\n");
  if (!args.quiet) std::printf("%s\n", summary.dump(2).c_str());
  if (gnuplot_available()) plot_elastic(out, stress_curves);
  std::printf("elastic: %s/elastic.csv, elastic_summary.json and plots (fig3/4/5)\n", out.c_str());
  return 0;
}

}  // namespace

Command add_elastic(CLI::App& app) {
  auto args = std::make_shared<ElasticArgs>();
  CLI::App* elastic =
      app.add_subcommand("elastic", "elastic moduli K and nu against E by uniaxial loading (paper Figs. 3-5)");
  elastic->add_option("--out", args->out_dir, "output folder (default: out/elastic)")->check(kNonEmptyPath);
  elastic->add_option("--set", args->sets, "override a key in every run: section.key=value (repeatable)");
  elastic->add_flag("--quiet", args->quiet, "no per-run lines");
  return {elastic, [args] { return elastic_command(*args); }};
}

}  // namespace fragsim::cli
