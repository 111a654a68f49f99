// SPDX-License-Identifier: GPL-3.0-or-later
// Sections: summary.json blocks | the end-of-run tables | write_run_outputs.
#include "app/lib/run_outputs.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "app/lib/build_info.h"
#include "app/lib/damage.h"
#include "app/lib/format.h"
#include "app/lib/order_parameters.h"
#include "app/lib/output.h"
#include "app/lib/uniaxial.h"
#include "sim/fragments.h"

namespace fragsim {
namespace {

using Json = nlohmann::ordered_json;

// A value, or null where it is not defined.
Json number_or_null(bool valid, double v) { return valid ? Json(v) : Json(nullptr); }

// The fragments at the end of the run, measured and fitted.
struct FinalFragments {
  std::vector<int> label;  // fragment id of each polygon
  std::vector<Fragment> fragments;
  FragmentAnalysis analysis;
};

FinalFragments final_fragments(const World& world, int bootstrap) {
  const Model& model = world.model();
  FinalFragments f;
  const int count =
      label_fragments(model.polygon_count, model.beam_i, model.beam_j, world.state().beam_intact, &f.label);
  f.fragments = measure_fragments(world, f.label, count);
  std::vector<double> masses;
  std::vector<int> sizes;
  for (const Fragment& fragment : f.fragments) masses.push_back(fragment.mass), sizes.push_back(fragment.polygons);
  f.analysis = analyse_fragments(masses, sizes, bootstrap);
  return f;
}

// ---------------------------------------------------------------- summary.json blocks

// What ran, how far and how fast.
void add_run_block(Json* summary, const FinishedRun& run, const RunResult& result) {
  const World& world = *run.scene.world;
  const Model& model = world.model();
  Json& s = *summary;
  s["complete"] = result.complete;
  s["scene"] = run.config.name;
  s["config_hash"] = config_hash(run.config);
  s["fragsim_version"] = FRAGSIM_VERSION;
  s["fragsim_commit"] = build_commit();
  s["seed"] = run.config.scene.lattice.seed;
  s["polygons"] = model.polygon_count;
  s["beams"] = model.beam_count;
  s["intact_beams"] = world.intact_beam_count();
  s["broken_beams"] = model.beam_count - world.intact_beam_count();
  s["steps"] = result.steps;
  s["dt_s"] = run.config.scene.physics.dt;
  s["sim_time_s"] = result.sim_time_s;
  s["stop_reason"] = stop_reason_name(result.stop_reason);
  s["wall_s"] = result.wall_s;
  s["build_s"] = run.build_s;
  s["polygon_steps_per_s"] = result.wall_s > 0 ? model.polygon_count * result.steps / result.wall_s : 0.0;
  s["total_mass_g"] = model.total_mass();
  s["input_energy_erg"] = run.scene.input_energy;
}

// Energies at the end, the stability estimate and the step's profile.
void add_energy_blocks(Json* summary, const FinishedRun& run) {
  const World& world = *run.scene.world;
  const Energies e = world.energies();
  Json& s = *summary;
  s["energy"] = {{"kinetic_erg", e.kinetic()},
                 {"beam_erg", e.beam},
                 {"contact_work_erg", e.contact_work},
                 {"broken_erg", e.broken},
                 {"total_erg", e.total()}};
  // The potential contact law has a stored energy: kinetic + beam + contact_energy + broken =
  // input up to the integration error, without damping (contact_work_erg is the integrated
  // work, first order in dt, and includes the damping work).
  if (world.physics().contact_law == ContactLaw::kPotential && world.physics().contacts_enabled)
    s["energy"]["contact_energy_erg"] = world.contact_energy();
  s["stability"] = {{"omega_dt_lower", run.stability.lower_omega_dt()},
                    {"omega_dt_upper", run.stability.upper_omega_dt()},
                    {"gear_limit", kGearStableOmegaDt}};
  const StepProfile& p = world.profile();
  s["profile_s"] = {{"predict", p.predict},   {"geometry", p.geometry}, {"broad_phase", p.broad_phase},
                    {"contacts", p.contacts}, {"beams", p.beams},       {"accumulate", p.accumulate},
                    {"correct", p.correct}};
}

// Explosions: the compression front (docs/model.md#waves).
Json wave_block(const WaveResult& wave, const SceneDef& scene) {
  Json w;
  w["front_arrival_s"] = number_or_null(wave.valid, wave.front_arrival_s);
  w["front_speed_m_per_s"] = number_or_null(wave.valid, wave.front_speed / 100);
  w["boundary_radius_cm"] = wave.boundary_radius;
  w["lattice_estimate_m_per_s"] = lattice_wave_speed_estimate(scene.material.E, scene.material.density) / 100;
  w["method"] =
      "first time each ring's mean radial velocity reaches 10% of its peak; slope of radius vs time over the outer "
      "half";
  w["ring_radius_cm"] = wave.ring_radius;
  w["ring_arrival_s"] = wave.ring_arrival;
  return w;
}

// Explosions: the kicked neighbours' speeds at t = 0 (sim/scene.h), in cm/s and m/s.
Json explosion_block(const Scene& scene) {
  return {{"kicked_polygons", scene.kicked.size()},
          {"initial_mean_speed_cm_per_s", scene.kicked_mean_speed},
          {"initial_rms_speed_cm_per_s", scene.kicked_rms_speed},
          {"initial_mean_speed_m_per_s", scene.kicked_mean_speed / 100},
          {"initial_rms_speed_m_per_s", scene.kicked_rms_speed / 100}};
}

// Uniaxial runs: K and nu, fitted after the layers reached their speed and the ramp's transient
// had a ramp time to settle.
Json uniaxial_block(const std::vector<UniaxialSample>& samples, const UniaxialDef& uniaxial) {
  const double from = 2 * uniaxial.ramp_time;
  const ElasticFit fit = fit_elastic(samples, from);
  return {{"mode", uniaxial.compression ? "compression" : "elongation"},
          {"K_dyn_per_cm2", number_or_null(fit.valid, fit.K)},
          {"K_r2", number_or_null(fit.valid, fit.K_r2)},
          {"nu", number_or_null(fit.valid, fit.nu)},
          {"max_strain", fit.max_strain},
          {"fit_from_s", from},
          {"samples", fit.samples}};
}

// Impacts: the layer opposite the impact, fragments whose initial centre lies within two cells
// of the top face, and their mean upward speed against that of the whole block
// (docs/model.md#impact).
Json impact_block(const std::vector<Fragment>& fragments, const LatticeDef& lattice) {
  double block_momentum = 0, block_mass = 0, layer_momentum = 0, layer_mass = 0;
  const double top = 0.5 * lattice.height;
  for (const Fragment& f : fragments) {
    block_momentum += f.mass * f.velocity.y();
    block_mass += f.mass;
    if (f.initial_centre.y() > top - 2 * lattice.cell) {
      layer_momentum += f.mass * f.velocity.y();
      layer_mass += f.mass;
    }
  }
  return {{"block_centre_of_mass_vy_cm_per_s", block_momentum / block_mass},
          // null: no fragment starts near the far face (no layer came off)
          {"far_face_layer_vy_cm_per_s", number_or_null(layer_mass > 0, layer_momentum / layer_mass)},
          {"far_face_layer_mass_g", layer_mass}};
}

// ---------------------------------------------------------------- the end-of-run tables

struct FragmentRow {
  size_t id = 0;
  Fragment fragment;
};

void fragment_columns(CsvRow& r, const FragmentRow& row) {
  const Fragment& f = row.fragment;
  r("id", row.id)("polygons", f.polygons)("mass_g", f.mass)("x_cm", f.centre.x())("y_cm", f.centre.y())(
      "vx_cm_per_s", f.velocity.x())("vy_cm_per_s", f.velocity.y())("speed_cm_per_s", f.velocity.norm())(
      "translational_ke_erg", f.translational_ke)("rotational_ke_erg", f.rotational_ke)(
      "initial_x_cm", f.initial_centre.x())("initial_y_cm", f.initial_centre.y());
}

std::string fragments_csv(const std::vector<Fragment>& fragments) {
  std::vector<FragmentRow> rows;
  for (size_t k = 0; k < fragments.size(); ++k) rows.push_back({k, fragments[k]});
  return csv_text(rows, fragment_columns);
}

struct BeamRow {
  int id = 0, i = 0, j = 0;
  double length = 0, section = 0, s_over_l = 0;  // cm, cm, 1
  bool broken = false;
};

void beam_columns(CsvRow& r, const BeamRow& b) {
  r("id", b.id)("i", b.i)("j", b.j)("l0_cm", b.length)("S_cm", b.section)("s_over_l", b.s_over_l)("broken", b.broken);
}

std::vector<BeamRow> beam_rows(const World& world) {
  const Model& model = world.model();
  std::vector<BeamRow> rows(model.beam_count);
  for (int b = 0; b < model.beam_count; ++b)
    rows[b] = {b,
               model.beam_i[b],
               model.beam_j[b],
               model.beam_length[b],
               model.beam_section[b],
               model.beam_section[b] / model.beam_length[b],
               !world.state().beam_intact[b]};
  return rows;
}

// polygons.csv: each polygon's fragment at the end, so a fragment's polygons can be listed.
struct PolygonRow {
  int id = 0, fragment = 0;
  double mass = 0;                                  // g
  Vec2 initial = Vec2::Zero(), now = Vec2::Zero();  // cm, centroids
  Vec2 velocity = Vec2::Zero();                     // cm/s
  double omega = 0;                                 // rad/s
};

void polygon_columns(CsvRow& r, const PolygonRow& p) {
  r("id", p.id)("fragment_id", p.fragment)("mass_g", p.mass)("initial_x_cm", p.initial.x())(
      "initial_y_cm", p.initial.y())("x_cm", p.now.x())("y_cm", p.now.y())("vx_cm_per_s", p.velocity.x())(
      "vy_cm_per_s", p.velocity.y())("angular_velocity_rad_per_s", p.omega);
}

std::string polygons_csv(const World& world, const std::vector<int>& label) {
  const Model& model = world.model();
  std::vector<PolygonRow> rows(model.polygon_count);
  for (int k = 0; k < model.polygon_count; ++k)
    rows[k] = {k,
               label[k],
               model.mass[k],
               model.initial_position[k],
               world.position(k),
               world.velocity(k),
               world.angular_velocity(k)};
  return csv_text(rows, polygon_columns);
}

}  // namespace

nlohmann::ordered_json fragment_json(const FragmentAnalysis& a) {
  Json j;
  j["count"] = a.fragments;
  j["singles"] = a.singles;
  j["multi"] = a.fragments - a.singles;
  j["total_mass_g"] = a.total_mass;
  j["largest_mass_g"] = a.largest_mass;
  const bool bootstrapped = a.mle.valid && a.mle.bootstrap > 1;
  j["beta_mle"] = number_or_null(a.mle.valid, a.mle.beta);
  j["beta_mle_err"] = number_or_null(bootstrapped, a.mle.beta_err);
  j["beta_mle_half68"] = number_or_null(bootstrapped, a.mle.beta_half68);
  j["xmin"] = number_or_null(a.mle.valid, a.mle.xmin);
  j["ks_distance"] = number_or_null(a.mle.valid, a.mle.ks);
  j["xmin_candidates"] = a.mle.candidates;
  j["xmin_candidates_scanned"] = a.mle.scanned;
  j["tail"] = a.mle.tail;
  j["tail_decades"] = a.tail_decades;
  j["bootstrap"] = a.mle.bootstrap;
  // beta_large: the upper segment of a broken power law above x_min (docs/model.md#beta-large).
  const bool large = a.large.valid, large_bootstrapped = large && a.large.bootstrap > 1;
  j["beta_large"] = number_or_null(large, a.large.beta);
  j["beta_large_err"] = number_or_null(large_bootstrapped, a.large.beta_err);
  j["beta_large_half68"] = number_or_null(large_bootstrapped, a.large.beta_half68);
  j["large_range_g"] = large ? Json::array({a.large.break_mass, a.large.largest}) : Json(nullptr);
  j["large_fragments"] = large ? a.large.above : 0;
  j["large_break_at_limit"] = large ? Json(a.large.break_at_limit) : Json(nullptr);
  j["beta_below_break"] = number_or_null(large, a.large.beta_low);
  j["beta_slope"] = number_or_null(a.slope.valid, a.slope.beta);
  j["beta_slope_err"] = number_or_null(a.slope.valid, a.slope.beta_err);
  j["slope_range_g"] = {a.slope.low, a.slope.high};
  j["slope_bins"] = a.slope.bins;
  j["exp_lambda_per_g"] = number_or_null(a.mle.valid, a.mle.exp_lambda);
  j["llr_powerlaw_vs_exp"] = number_or_null(a.mle.valid, a.mle.llr);
  j["llr_p_value"] = number_or_null(a.mle.valid, a.mle.llr_p);
  j["llr_full_range"] = number_or_null(a.mle.valid, a.mle.llr_full);
  j["llr_full_range_p_value"] = number_or_null(a.mle.valid, a.mle.llr_full_p);
  auto verdict = [](double llr, double p) {
    return p > 0.1 ? "neither (p > 0.1)" : llr > 0 ? "power law" : "exponential";
  };
  j["favoured"] = a.mle.valid ? verdict(a.mle.llr, a.mle.llr_p) : "none";
  j["favoured_full_range"] = a.mle.valid ? verdict(a.mle.llr_full, a.mle.llr_full_p) : "none";
  return j;
}

void write_run_outputs(const FinishedRun& run, RunResult* result) {
  const World& world = *run.scene.world;
  const Model& model = world.model();
  const SceneDef& scene = run.config.scene;
  const std::string& dir = run.options.out_dir;

  Json summary;
  add_run_block(&summary, run, *result);
  add_energy_blocks(&summary, run);
  if (run.recorder.measures_wave()) {
    result->wave = run.recorder.wave().analyse();
    summary["wave"] = wave_block(*result->wave, scene);
  }
  const FinalFragments final = final_fragments(world, run.options.bootstrap);
  summary["fragments"] = fragment_json(final.analysis);
  {  // the order parameters of the damage-fragmentation transition (app/lib/order_parameters.h)
    const OrderParameters p = order_parameters(final.fragments, model.beam_count, world.intact_beam_count());
    Json& f = summary["fragments"];
    f["largest_fraction"] = p.largest_fraction;
    f["second_largest_fraction"] = p.second_largest_fraction;
    f["mean_mass_ratio"] = p.mean_mass_ratio;
    f["damage"] = p.damage;
  }
  if (scene.kind == SceneKind::kPlate) {
    const DamageProfile d = damage_profile(model, world.state().beam_intact, run.scene.source);
    Json fractions = Json::array();
    for (double v : d.broken_fraction) fractions.push_back(number_or_null(std::isfinite(v), v));
    summary["plate"] = {{"speed_cm_per_s", scene.plate.speed},
                        {"angle_deg", scene.plate.angle * 180 / M_PI},
                        {"normal_speed_cm_per_s", scene.plate.speed * std::cos(scene.plate.angle)},
                        {"impact_x_cm", run.scene.source.x()},
                        {"impact_y_cm", run.scene.source.y()},
                        {"damage_depth_cm", d.depth_cm},
                        {"shell_outer_radius_cm", d.shell_outer_cm},
                        {"shell_broken_fraction", fractions}};
  }
  const std::vector<BeamRow> beams = beam_rows(world);
  summary["broken_fraction_p0"] =
      model.beam_count ? (model.beam_count - world.intact_beam_count()) / static_cast<double>(model.beam_count) : 0.0;
  if (scene.kind == SceneKind::kUniaxial)
    summary["uniaxial"] = uniaxial_block(run.recorder.uniaxial_samples(), scene.uniaxial);
  if (scene.kind == SceneKind::kImpact) summary["impact"] = impact_block(final.fragments, scene.lattice);
  std::optional<DamageMap> damage;  // explosions (app/lib/damage.h)
  if (scene.kind == SceneKind::kExplosion) {
    summary["explosion"] = explosion_block(run.scene);
    // R: the disc's radius; for a block, half its shorter side (the outer ring then takes the corners).
    const double radius = scene.lattice.shape == SolidShape::kDisc
                              ? 0.5 * scene.lattice.diameter
                              : 0.5 * std::min(scene.lattice.width, scene.lattice.height);
    damage = damage_map(world, final.label, final.fragments, run.scene.source, radius);
    summary["damage"] = damage_json(*damage);
  }

  std::vector<double> s_over_l;
  std::vector<uint8_t> broken;
  for (const BeamRow& b : beams) s_over_l.push_back(b.s_over_l), broken.push_back(b.broken);
  write_file_atomic(dir, "beams.csv", csv_text(beams, beam_columns));
  write_file_atomic(dir, "fragments.csv", fragments_csv(final.fragments));
  write_file_atomic(dir, "polygons.csv", polygons_csv(world, final.label));
  write_file_atomic(dir, "histogram.csv", histogram_csv(final.analysis.histogram_all, final.analysis.histogram_multi));
  if (damage) write_file_atomic(dir, "damage.csv", damage_csv(*damage));
  write_file_atomic(dir, "broken_fraction.csv", broken_fraction_csv(broken_fraction(s_over_l, broken, 20)));
  write_file_atomic(dir, "config.toml", resolved_config_toml(run.config));
  write_file_atomic(dir, "series.csv", run.recorder.series_csv());
  write_file_atomic(dir, "breaks.csv", run.recorder.breaks_csv());
  write_file_atomic(dir, "fragments_series.csv", run.recorder.fragments_series_csv());
  write_file_atomic(dir, "summary.json", summary.dump(2) + "\n");
}

void mark_render_interrupted(const std::string& dir, int frames_drawn) {
  std::ifstream in(dir + "/summary.json");
  if (!in) return;
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::ordered_json summary = nlohmann::ordered_json::parse(text.str());
  summary["complete"] = false;
  summary["stop_reason"] = stop_reason_name(StopReason::kInterrupted);
  summary["frames_drawn"] = frames_drawn;
  write_file_atomic(dir, "summary.json", summary.dump(2) + "\n");
}

}  // namespace fragsim
