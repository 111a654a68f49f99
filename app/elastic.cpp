// Sections: monitor | fit | the `fragsim elastic` command.
#include "app/elastic.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/config.h"
#include "app/output.h"
#include "app/plots.h"
#include "app/run.h"
#include "sim/wave.h"

namespace fragsim {

// ---------------------------------------------------------------- monitor

namespace {

double mean_coordinate(const World& world, const std::vector<int>& polygons, bool x) {
  double sum = 0;
  for (int k : polygons) sum += x ? world.position(k).x() : world.position(k).y();
  return sum / static_cast<double>(polygons.size());
}

double mean_initial(const Model& model, const std::vector<int>& polygons, bool x) {
  double sum = 0;
  for (int k : polygons) sum += x ? model.initial_position[k].x() : model.initial_position[k].y();
  return sum / static_cast<double>(polygons.size());
}

}  // namespace

UniaxialMonitor::UniaxialMonitor(const Scene& scene)
    : bottom_(scene.bottom), top_(scene.top), left_(scene.left), right_(scene.right) {
  const Model& m = scene.world->model();
  length0_ = mean_initial(m, top_, false) - mean_initial(m, bottom_, false);
  width0_ = mean_initial(m, right_, true) - mean_initial(m, left_, true);
}

UniaxialSample UniaxialMonitor::sample(const World& world) const {
  UniaxialSample s;
  s.time = world.state().time;
  // World groups: 0 = bottom, 1 = top. The sample pulls the bottom layer up (+) and the top
  // layer down (-) when it is stretched.
  s.force = 0.5 * (world.driven_force_y(0) - world.driven_force_y(1));
  s.length = mean_coordinate(world, top_, false) - mean_coordinate(world, bottom_, false);
  s.width = mean_coordinate(world, right_, true) - mean_coordinate(world, left_, true);
  s.stress = s.force / (width0_ * kThickness);
  s.strain = (s.length - length0_) / length0_;
  s.lateral_strain = (s.width - width0_) / width0_;
  return s;
}

// ---------------------------------------------------------------- fit

ElasticFit fit_elastic(const std::vector<UniaxialSample>& samples, double from_time) {
  ElasticFit fit;
  double n = 0, sx = 0, sy = 0, sz = 0, sxx = 0, sxy = 0, sxz = 0, syy = 0;
  for (const UniaxialSample& s : samples) {
    if (s.time < from_time) continue;
    const double x = s.strain, y = s.stress, z = s.lateral_strain;
    n += 1, sx += x, sy += y, sz += z, sxx += x * x, sxy += x * y, sxz += x * z, syy += y * y;
    fit.max_strain = std::abs(x) > std::abs(fit.max_strain) ? x : fit.max_strain;
  }
  fit.samples = static_cast<int>(n);
  const double d = n * sxx - sx * sx;
  if (n < 3 || !(d > 0)) return fit;
  fit.K = (n * sxy - sx * sy) / d;
  fit.nu = -(n * sxz - sx * sz) / d;
  const double var_y = n * syy - sy * sy;
  fit.K_r2 = var_y > 0 ? (n * sxy - sx * sy) * (n * sxy - sx * sy) / (d * var_y) : 0;
  fit.valid = true;
  return fit;
}

// ---------------------------------------------------------------- the command

namespace {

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

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

int elastic_command(const ElasticArgs& args) {
  const std::string out = args.out_dir.empty() ? std::string("out/elastic") : args.out_dir;
  prepare_output_dir(out);
  remove_output(out, "elastic.csv");
  std::ostringstream csv;
  csv << "E_dyn_per_cm2,Y_dyn_per_cm2,contacts,mode,K_dyn_per_cm2,K_over_E,K_r2,nu,max_strain,dt_s,polygons\n";
  struct Row {
    double E;
    bool contacts, compression;
    ElasticFit fit;
  };
  std::vector<Row> rows;
  std::string stress_curves[2];  // E = 5e9 with contacts: elongation, compression series.csv
  for (int contacts = 1; contacts >= 0; --contacts) {
    for (double E : kModuli) {
      for (int compression = 0; compression <= 1; ++compression) {
        std::vector<std::string> sets = {"material.E=" + number(E), std::string("contacts.enabled=") + (contacts ? "true" : "false"),
                                         std::string("uniaxial.mode=") + (compression ? "compression" : "elongation")};
        sets.insert(sets.end(), args.sets.begin(), args.sets.end());
        Config config = load_config(resolve_scene_path("uniaxial"), sets);
        const double dt = stable_dt(config);
        config.scene.physics.dt = dt;
        char name[96];
        std::snprintf(name, sizeof name, "E%.0e_%s_%s", E, compression ? "compression" : "elongation",
                      contacts ? "contacts" : "beams_only");
        RunOptions o;
        o.out_dir = out + "/runs/" + name;
        run_headless(config, o);
        std::ifstream in(o.out_dir + "/summary.json");
        const auto summary = nlohmann::json::parse(in);
        const auto& u = summary["uniaxial"];
        Row row{E, contacts == 1, compression == 1, ElasticFit{}};
        if (!u["K_dyn_per_cm2"].is_null()) {
          row.fit.valid = true;
          row.fit.K = u["K_dyn_per_cm2"];
          row.fit.K_r2 = u["K_r2"];
          row.fit.nu = u["nu"];
          row.fit.max_strain = u["max_strain"];
        }
        rows.push_back(row);
        if (contacts && E == 5e9) stress_curves[compression] = o.out_dir + "/series.csv";
        csv << E << ',' << config.scene.material.Y << ',' << (contacts ? "on" : "off") << ','
            << (compression ? "compression" : "elongation") << ',' << format_exact(row.fit.K) << ','
            << format_exact(row.fit.K / E) << ',' << format_exact(row.fit.K_r2) << ',' << format_exact(row.fit.nu)
            << ',' << format_exact(row.fit.max_strain) << ',' << format_exact(dt) << ','
            << summary["polygons"].get<int>() << '\n';
        if (!args.quiet)
          std::printf("E = %.0e %-11s %-10s K = %.4g dyn/cm^2 (K/E = %.3f, R^2 = %.4f), nu = %.3f\n", E,
                      compression ? "compression" : "elongation", contacts ? "contacts" : "beams only", row.fit.K,
                      row.fit.K / E, row.fit.K_r2, row.fit.nu);
      }
    }
  }
  write_file_atomic(out, "elastic.csv", csv.str());

  // Linearity of K(E) under elongation (with contacts), and the wave speed check at E = 5e9.
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (const Row& r : rows)
    if (r.contacts && !r.compression && r.fit.valid)
      n += 1, sx += r.E, sy += r.fit.K, sxx += r.E * r.E, sxy += r.E * r.fit.K, syy += r.fit.K * r.fit.K;
  const double r2 = (n * sxy - sx * sy) * (n * sxy - sx * sy) / ((n * sxx - sx * sx) * (n * syy - sy * sy));
  nlohmann::ordered_json result;
  result["K_elongation_linear_in_E_r2"] = r2;
  const Config material = load_config(resolve_scene_path("uniaxial"), args.sets);
  const double rho = material.scene.material.density;
  for (const Row& r : rows) {
    if (r.E != 5e9 || !r.fit.valid) continue;
    const double c = std::sqrt(r.fit.K / (rho * (1 - r.fit.nu * r.fit.nu)));  // cm/s
    result[std::string(r.contacts ? "contacts_" : "beams_only_") + (r.compression ? "compression" : "elongation") +
           "_c_L_m_per_s"] = c / 100;
  }
  // The compression front of the explosion for the same material (breaking off), with and
  // without contacts: the speeds the moduli should predict.
  for (int contacts = 1; contacts >= 0; --contacts) {
    Config wave = load_config(resolve_scene_path("explosion"),
                              {"breaking.enabled=false", "run.t_max=1e-3", "material.E=5e9",
                               std::string("contacts.enabled=") + (contacts ? "true" : "false")});
    RunOptions o;
    o.out_dir = out + "/runs/wave_" + (contacts ? "contacts" : "beams_only");
    const RunResult w = run_headless(wave, o);
    result[std::string(contacts ? "contacts" : "beams_only") + "_wave_front_m_per_s"] =
        w.wave.valid ? nlohmann::json(w.wave.front_speed / 100) : nlohmann::json(nullptr);
  }
  write_file_atomic(out, "elastic_summary.json", result.dump(2) + "\n");
  if (!args.quiet) std::printf("%s\n", result.dump(2).c_str());

  if (gnuplot_available()) {
    const std::string common = "set terminal pngcairo size 900,650 enhanced font 'DejaVu Sans,11'\n"
                               "set datafile separator ','\nset grid\nset key top left\n";
    run_gnuplot(common + "set output '" + out + "/fig3_stress_strain.png'\n" +
                "set xlabel 'strain {/Symbol e} = {/Symbol D}L/L'\nset ylabel 'stress {/Symbol s} = F/S (dyn/cm^2)'\n"
                "set title 'Uniaxial loading, E = 5e9, Y = 1e10 dyn/cm^2 (paper Fig. 3)'\n"
                "plot '" + stress_curves[0] + "' every ::1 using 18:17 with lines lw 2 title 'elongation', '" +
                stress_curves[1] + "' every ::1 using 18:17 with lines lw 2 title 'compression'\n");
    const std::string e = out + "/elastic.csv";
    auto select = [&e](const char* contacts, const char* mode, const char* column) {
      return "'< grep \"," + std::string(contacts) + "," + mode + ",\" " + e + "' using 1:" + column;
    };
    run_gnuplot(common + "set output '" + out + "/fig4_K_vs_E.png'\nset logscale xy\n"
                "set xlabel 'beam Young modulus E (dyn/cm^2)'\nset ylabel 'effective Young modulus K (dyn/cm^2)'\n"
                "set title 'K against E, Y = 1e10 dyn/cm^2 (paper Fig. 4)'\n"
                "plot " + select("on", "elongation", "5") + " with linespoints lw 2 title 'elongation', " +
                select("on", "compression", "5") + " with linespoints lw 2 title 'compression', " +
                select("off", "elongation", "5") + " with linespoints dt 2 title 'pure beam lattice, elongation'\n");
    run_gnuplot(common + "set output '" + out + "/fig5_nu_vs_E.png'\nset logscale x\n"
                "set xlabel 'beam Young modulus E (dyn/cm^2)'\nset ylabel 'Poisson ratio {/Symbol n}'\n"
                "set title 'Poisson ratio against E (paper Fig. 5)'\n"
                "plot " + select("on", "elongation", "8") + " with linespoints lw 2 title 'elongation', " +
                select("on", "compression", "8") + " with linespoints lw 2 title 'compression', " +
                select("off", "elongation", "8") + " with linespoints dt 2 title 'pure beam lattice'\n");
  }
  std::printf("elastic: %s/elastic.csv, elastic_summary.json and plots (fig3/4/5)\n", out.c_str());
  return 0;
}

}  // namespace fragsim
