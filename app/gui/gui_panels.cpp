// SPDX-License-Identifier: GPL-3.0-or-later
// The panels of the desktop app (GuiApp's member functions that lay out ImGui windows).
// Sections: helpers | parameters' groups (solid, material, breaking, drive, more) | inspector rows |
// left panel (scene, run, view, parameters, output, messages) | right panel (inspector, live
// plots, F(m)) | status bar and error modal.
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>

#include "imgui.h"
#include "imgui_stdlib.h"

#include "app/gui/gui_app.h"
#include "app/gui/picking.h"
#include "app/gui/plot.h"
#include "app/gui/scene_params.h"
#include "app/lib/config.h"

namespace fragsim {
namespace {

// ---------------------------------------------------------------------------------------------
// Helpers

constexpr double kRadToDeg = 180.0 / M_PI;

// Tableau 10: readable on the dark panels.
const ImU32 kBlue = IM_COL32(78, 145, 220, 255), kOrange = IM_COL32(255, 152, 48, 255),
            kGreen = IM_COL32(80, 190, 80, 255), kRed = IM_COL32(232, 76, 76, 255),
            kPurple = IM_COL32(175, 130, 215, 255), kGrey = IM_COL32(170, 170, 170, 255),
            kYellow = IM_COL32(225, 205, 60, 255);
const ImVec4 kErrorText(1.0f, 0.45f, 0.4f, 1.0f);
const ImVec4 kGoodText(0.55f, 0.85f, 0.55f, 1.0f);

const ColourMode kModes[] = {ColourMode::kRatio, ColourMode::kStrain, ColourMode::kFragments, ColourMode::kSpeed,
                             ColourMode::kPlain};
const char* mode_label(ColourMode m) {
  switch (m) {
    case ColourMode::kRatio:
      return "breaking ratio (beams)";
    case ColourMode::kStrain:
      return "strain";
    case ColourMode::kFragments:
      return "fragments";
    case ColourMode::kSpeed:
      return "speed";
    case ColourMode::kPlain:
      return "plain";
  }
  return "?";
}

void help_marker(const char* text) {
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

// A label on the left and the value right of it, as a two-column table row.
void row(const char* label, const char* format, ...) IM_FMTARGS(2);
void row(const char* label, const char* format, ...) {
  ImGui::TableNextRow();
  ImGui::TableSetColumnIndex(0);
  ImGui::TextDisabled("%s", label);
  ImGui::TableSetColumnIndex(1);
  va_list args;
  va_start(args, format);
  ImGui::TextV(format, args);
  va_end(args);
}

bool begin_rows(const char* id) {
  if (!ImGui::BeginTable(id, 2, ImGuiTableFlags_SizingStretchProp)) return false;
  ImGui::TableSetupColumn("label", ImGuiTableColumnFlags_WidthStretch, 0.42f);
  ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch, 0.58f);
  return true;
}

// A field's label on the left; the next item goes right of the panel's middle, to its edge.
void field_label(const char* label) {
  ImGui::TextUnformatted(label);
  ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.5f);
  ImGui::SetNextItemWidth(-FLT_MIN);
}

// An input of a double in the config's units; returns true when edited.
bool input_number(const char* label, double* value, const char* format = "%.6g") {
  field_label(label);
  ImGui::PushID(label);
  const bool changed = ImGui::InputDouble("##v", value, 0, 0, format);
  ImGui::PopID();
  return changed;
}

// The same for a quantity shown in other units (display = stored * factor).
bool input_scaled(const char* label, double* value, double factor, const char* format = "%.6g") {
  double shown = *value * factor;
  if (!input_number(label, &shown, format)) return false;
  *value = shown / factor;
  return true;
}

// ---------------------------------------------------------------------------------------------
// Parameters' groups: each edits part of a config and returns true when it edited something.

// The solid: the scene's kind, the shape and its size, the cell, the seed, and presets that scale
// the solid to about 1e3, 1e4 or 3e4 polygons.
bool edit_solid(Config& d) {
  bool edited = false;
  const char* kinds[] = {"explosion", "impact", "uniaxial", "plate"};  // SceneKind's order
  int kind = static_cast<int>(d.scene.kind);
  field_label("scene");
  if (ImGui::Combo("##kind", &kind, kinds, 4)) {
    d.scene.kind = static_cast<SceneKind>(kind);
    d.scene.lattice.shape = d.scene.kind == SceneKind::kExplosion || d.scene.kind == SceneKind::kPlate
                                ? SolidShape::kDisc
                                : SolidShape::kBlock;
    edited = true;
  }
  const char* shapes[] = {"disc", "block"};
  int shape = static_cast<int>(d.scene.lattice.shape);
  field_label("solid");
  if (ImGui::Combo("##shape", &shape, shapes, 2)) d.scene.lattice.shape = static_cast<SolidShape>(shape), edited = true;
  if (d.scene.lattice.shape == SolidShape::kDisc) {
    edited |= input_number("diameter (cm)", &d.scene.lattice.diameter);
  } else {
    edited |= input_number("width (cm)", &d.scene.lattice.width);
    edited |= input_number("height (cm)", &d.scene.lattice.height);
  }
  edited |= input_number("cell (cm)", &d.scene.lattice.cell);
  field_label("seed");
  edited |= ImGui::InputScalar("##seed", ImGuiDataType_U64, &d.scene.lattice.seed);
  ImGui::TextDisabled("about %.0f polygons; size for", estimate_polygons(d.scene.lattice));
  for (const auto& [target, label] : {std::pair<double, const char*>{1e3, "1e3"}, {1e4, "1e4"}, {3e4, "3e4"}}) {
    ImGui::SameLine();
    if (ImGui::SmallButton(label)) {
      // Scale the solid (not the cell, which sets the physics) to about `target` polygons.
      const double f = std::sqrt(target / std::max(1.0, estimate_polygons(d.scene.lattice)));
      d.scene.lattice.diameter *= f, d.scene.lattice.width *= f, d.scene.lattice.height *= f;
      edited = true;
    }
  }
  return edited;
}

// The material: density, the beams' Young modulus E, the grains' Young modulus Y (contacts).
bool edit_material(Config& d) {
  bool edited = false;
  edited |= input_number("density (g/cm\xc2\xb3)", &d.scene.material.density);
  edited |= input_number("E (dyn/cm\xc2\xb2)", &d.scene.material.E);
  edited |= input_number("Y (dyn/cm\xc2\xb2)", &d.scene.material.Y);
  return edited;
}

// Breaking: on or off, the mode (stretch only, or compression too), the thresholds t_eps (%) and
// t_theta (deg).
bool edit_breaking(Config& d) {
  bool edited = ImGui::Checkbox("breaking", &d.scene.physics.breaking_enabled);
  ImGui::SameLine();
  int mode = d.scene.physics.break_mode == BreakMode::kStretch ? 0 : 1;
  ImGui::SetNextItemWidth(-FLT_MIN);
  const char* modes[] = {"stretch only", "stretch and compression"};
  if (ImGui::Combo("##breakmode", &mode, modes, 2))
    d.scene.physics.break_mode = mode == 0 ? BreakMode::kStretch : BreakMode::kAll, edited = true;
  edited |= input_scaled("t_\xce\xb5 (%)", &d.scene.physics.t_eps, 100.0);
  edited |= input_scaled("t_\xce\xb8 (deg)", &d.scene.physics.t_theta, kRadToDeg);
  return edited;
}

// The scene's drive (the explosion's energy, the impact's speed, or the uniaxial drive), and dt.
bool edit_drive(Config& d) {
  bool edited = false;
  if (d.scene.kind == SceneKind::kExplosion)
    edited |= input_number("explosion energy (erg)", &d.scene.explosion.energy);
  if (d.scene.kind == SceneKind::kImpact) edited |= input_scaled("impact speed (m/s)", &d.scene.impact.speed, 0.01);
  if (d.scene.kind == SceneKind::kPlate) {
    edited |= input_scaled("plate speed (m/s)", &d.scene.plate.speed, 0.01);
    edited |= input_scaled("angle from normal (deg)", &d.scene.plate.angle, kRadToDeg);
  }
  if (d.scene.kind == SceneKind::kUniaxial) {
    int compression = d.scene.uniaxial.compression ? 1 : 0;
    const char* ways[] = {"elongation", "compression"};
    ImGui::SetNextItemWidth(-FLT_MIN);
    if (ImGui::Combo("##uniaxial", &compression, ways, 2))
      d.scene.uniaxial.compression = compression == 1, edited = true;
    edited |= input_number("layer speed (cm/s)", &d.scene.uniaxial.speed);
    edited |= input_number("ramp time (s)", &d.scene.uniaxial.ramp_time);
  }
  edited |= input_number("dt (s)", &d.scene.physics.dt);
  return edited;
}

// The "more" tree node: disorder, the physics switches and dampings, the run's stop keys and
// sampling.
bool edit_more(Config& d) {
  if (!ImGui::TreeNode("more")) return false;
  bool edited = false;
  edited |= input_number("disorder", &d.scene.lattice.disorder);
  edited |= ImGui::Checkbox("beams", &d.scene.physics.beams_enabled);
  ImGui::SameLine();
  edited |= ImGui::Checkbox("contacts", &d.scene.physics.contacts_enabled);
  ImGui::SameLine();
  edited |= ImGui::Checkbox("damping", &d.scene.physics.damping_enabled);
  if (d.scene.physics.damping_enabled) {
    edited |= input_number("contact damping", &d.scene.physics.contact_damping_ratio);
    edited |= input_number("beam damping", &d.scene.physics.beam_damping_ratio);
  }
  edited |= input_number("t_max (s)", &d.run.t_max);
  edited |= input_number("quiet time (s)", &d.run.quiet_time);
  field_label("quiet steps (0: time)");
  edited |= ImGui::InputInt("##quiet", &d.run.quiet_steps);
  field_label("sample every");
  edited |= ImGui::InputInt("##every", &d.run.series_every);
  ImGui::TreePop();
  return edited;
}

// ---------------------------------------------------------------------------------------------
// Inspector rows

// The rows of beam b: state, l0 and S, strain, the two angles, the breaking ratio and (with the
// scene's thresholds) its two terms.
void beam_rows(const Snapshot& s, int b, const Config* def) {
  const Model& m = *s.model;
  const bool intact = s.beam_intact[b] != 0;
  row("state", "%s", intact ? "intact" : "broken");
  if (!intact && ImGui::IsItemHovered()) ImGui::SetTooltip("the values below are from its last evaluation");
  row("l0, S", "%.4g cm, %.4g cm", m.beam_length[b], m.beam_section[b]);
  row("strain \xce\xb5", "%+.4f %%", s.beam_strain[b] * 100);
  row("\xce\xb8_i", "%+.4f deg (%+.3g rad)", s.beam_theta_i[b] * kRadToDeg, s.beam_theta_i[b]);
  row("\xce\xb8_j", "%+.4f deg (%+.3g rad)", s.beam_theta_j[b] * kRadToDeg, s.beam_theta_j[b]);
  if (def && def->scene.physics.break_mode == BreakMode::kStretch && !(s.beam_strain[b] > 0))
    row("breaking ratio", "0 (not stretched: mode stretch cannot break it)");
  else
    row("breaking ratio", "%.4f", s.beam_ratio[b]);
  if (def) {
    const double stretch = std::pow(s.beam_strain[b] / def->scene.physics.t_eps, 2);
    const double bend = std::max(std::abs(s.beam_theta_i[b]), std::abs(s.beam_theta_j[b])) / def->scene.physics.t_theta;
    row("  (\xce\xb5/t_\xce\xb5)\xc2\xb2", "%.4f", stretch);
    row("  max|\xce\xb8|/t_\xce\xb8", "%.4f", bend);
  }
}

// A bar of a beam's breaking ratio (1: it breaks), red from 0.8.
void ratio_bar(double ratio) {
  char overlay[32];
  std::snprintf(overlay, sizeof overlay, "%.2f of the threshold", ratio);
  ImGui::PushStyleColor(ImGuiCol_PlotHistogram,
                        ratio >= 0.8 ? ImVec4(0.85f, 0.3f, 0.2f, 1) : ImVec4(0.85f, 0.65f, 0.2f, 1));
  ImGui::ProgressBar(static_cast<float>(std::clamp(ratio, 0.0, 1.0)), ImVec2(-FLT_MIN, 0), overlay);
  ImGui::PopStyleColor();
}

// The rows of polygon k: mass and area, position, velocity, speed, rotation, kinetic energy.
void polygon_rows(const Snapshot& s, int k) {
  const Model& m = *s.model;
  const double speed = std::hypot(s.vx[k], s.vy[k]);
  row("mass", "%.4g g (area %.4g cm\xc2\xb2)", m.mass[k], m.area[k]);
  row("position", "(%.3f, %.3f) cm", s.x[k], s.y[k]);
  row("velocity", "(%.4g, %.4g) cm/s", s.vx[k], s.vy[k]);
  row("speed", "%.4g m/s", speed / 100);
  row("rotation", "%+.4f deg, %.4g rad/s", s.phi[k] * kRadToDeg, s.omega[k]);
  row("kinetic energy", "%.4g erg", 0.5 * m.mass[k] * speed * speed + 0.5 * m.inertia[k] * s.omega[k] * s.omega[k]);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Left panel

void GuiApp::left_panel(float width, float height) {
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(width, height));
  ImGui::Begin("fragsim  \xc2\xb7  simulation", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings);
  scene_section();
  run_section();
  view_section();
  parameters_section();
  output_section();
  messages_section();
  ImGui::End();
}

void GuiApp::scene_section() {
  if (!ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::SetNextItemWidth(-FLT_MIN);
  const char* preview = scene_index_ >= 0 ? scene_names_[scene_index_].c_str() : "(config file)";
  if (ImGui::BeginCombo("##scene", preview)) {
    for (size_t k = 0; k < scene_names_.size(); ++k) {
      if (ImGui::Selectable(scene_names_[k].c_str(), static_cast<int>(k) == scene_index_))
        load_scene(scene_names_[k], {});
    }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("scenes in %s", scenes_dir().c_str());
  const ImGuiStyle& style = ImGui::GetStyle();
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize("Open").x - 2 * style.FramePadding.x -
                          style.ItemSpacing.x);
  const bool enter =
      ImGui::InputTextWithHint("##open", "config file (.toml)", &open_path_, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if ((ImGui::Button("Open") || enter) && !open_path_.empty()) load_scene(open_path_, {});
}

void GuiApp::run_section() {
  if (!ImGui::CollapsingHeader("Run", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const SimStatus& st = *status_;
  const bool ready = st.generation > 0 && !st.building;
  const float button = (ImGui::GetContentRegionAvail().x - 2 * ImGui::GetStyle().ItemSpacing.x) / 3;
  ImGui::BeginDisabled(!ready);
  if (st.running) {
    if (ImGui::Button("Pause", ImVec2(button, 0))) controller_->pause();
  } else {
    ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.20f, 0.45f, 0.25f, 1));
    ImGui::PushStyleColor(ImGuiCol_ButtonHovered, ImVec4(0.25f, 0.55f, 0.30f, 1));
    if (ImGui::Button(st.finished ? "Run on" : "Run", ImVec2(button, 0))) controller_->run();
    ImGui::PopStyleColor(2);
  }
  ImGui::SameLine();
  if (ImGui::Button("Step", ImVec2(button, 0))) controller_->step(1);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!have_pending_ || st.building);
  if (ImGui::Button("Reset", ImVec2(button, 0))) apply_parameters();
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("rebuild the solid with the parameters below (space: run/pause, right arrow: step)");

  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);
  if (ImGui::SliderInt("steps per frame", &steps_per_frame_, 1, 1000, "%d", ImGuiSliderFlags_Logarithmic))
    controller_->set_steps_per_frame(std::max(1, steps_per_frame_));
  if (ImGui::Checkbox("paced by the UI", &paced_)) controller_->set_paced(paced_);
  help_marker(
      "On: the simulation does 'steps per frame' steps per UI frame. Off: it runs as fast as it can and "
      "the view shows the newest step.");
  ImGui::SameLine();
  if (ImGui::Checkbox("stop rule", &stop_rule_)) controller_->set_stop_rule(stop_rule_);
  help_marker(
      "Pause when no beam has broken for run.quiet_time (or run.quiet_steps steps, where set) after the first "
      "break, or at run.t_max, "
      "as `fragsim run` stops.");

  if (begin_rows("run")) {
    const char* state = st.building          ? "building the solid..."
                        : st.generation == 0 ? "no world"
                        : st.running         ? "running"
                        : st.finished        ? "finished"
                                             : "paused";
    if (st.finished)
      row("state", "%s (%s)", state, st.stop_reason.c_str());
    else
      row("state", "%s", state);
    row("step", "%lld", static_cast<long long>(st.step));
    row("time", "%.4f ms", st.time * 1e3);
    row("speed", "%.0f steps/s", st.running ? st.steps_per_second : 0.0);
    if (snapshot_) {
      row("polygons", "%d", snapshot_->model->polygon_count);
      row("intact beams", "%d of %d (%.1f %%)", snapshot_->intact_beam_count, snapshot_->model->beam_count,
          snapshot_->model->beam_count ? 100.0 * snapshot_->intact_beam_count / snapshot_->model->beam_count : 0.0);
      row("fragments", "%d", snapshot_->fragment_count);
    }
    ImGui::EndTable();
  }
}

void GuiApp::view_section() {
  if (!ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::SetNextItemWidth(-FLT_MIN);
  if (ImGui::BeginCombo("##mode", mode_label(draw_.mode))) {
    for (ColourMode m : kModes)
      if (ImGui::Selectable(mode_label(m), m == draw_.mode)) draw_.mode = m;
    ImGui::EndCombo();
  }
  if (draw_.mode == ColourMode::kStrain) {
    float percent = static_cast<float>(draw_.strain_scale * 100);
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);
    if (ImGui::SliderFloat("strain scale", &percent, 0.05f, 10.0f, "%.2f %%", ImGuiSliderFlags_Logarithmic))
      draw_.strain_scale = percent / 100.0;
  }
  if (draw_.mode == ColourMode::kSpeed) {
    bool automatic = draw_.speed_scale <= 0;
    if (ImGui::Checkbox("automatic speed scale", &automatic))
      draw_.speed_scale =
          automatic ? 0 : (shown_ && shown_->geometry.speed_scale > 0 ? shown_->geometry.speed_scale : 2e4);
    if (!automatic) {
      float mps = static_cast<float>(draw_.speed_scale / 100);
      ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);
      if (ImGui::SliderFloat("top (m/s)", &mps, 1.0f, 2000.0f, "%.0f", ImGuiSliderFlags_Logarithmic))
        draw_.speed_scale = mps * 100.0;
    }
  }
  bool overlays = draw_.show_time;
  if (ImGui::Checkbox("time and scales", &overlays))
    draw_.show_time = draw_.show_colour_bar = draw_.show_scale_bar = overlays;
  ImGui::SameLine();
  bool antialias = samples_ > 1;
  if (ImGui::Checkbox("antialiased", &antialias)) samples_ = antialias ? 4 : 0;
  if (ImGui::Button("Fit solid") && snapshot_) camera_.fit_initial(*snapshot_);
  ImGui::SameLine();
  if (ImGui::Button("Fit fragments") && snapshot_) camera_.fit_current(*snapshot_);
  ImGui::SameLine();
  ImGui::Checkbox("follow", &follow_);
  ImGui::TextDisabled("zoom %.2fx: wheel; pan: drag; click: inspect", camera_.zoom_factor());
}

// The parameters being edited, in groups (solid | material | breaking | drive and dt | more),
// checked as they change (check_scene), and applied by Reset.
void GuiApp::parameters_section() {
  if (!ImGui::CollapsingHeader("Parameters", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (!have_pending_) {
    ImGui::TextDisabled("load a scene first");
    return;
  }
  Config& d = pending_;
  bool edited = false;
  ImGui::PushItemWidth(-FLT_MIN);
  edited |= edit_solid(d);
  ImGui::Separator();
  edited |= edit_material(d);
  ImGui::Separator();
  edited |= edit_breaking(d);
  ImGui::Separator();
  edited |= edit_drive(d);
  edited |= edit_more(d);
  ImGui::PopItemWidth();
  if (edited) pending_problem_ = check_scene(pending_);

  const bool differs = status_->scene && resolved_config_toml(*status_->scene) != resolved_config_toml(pending_);
  if (!pending_problem_.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorText);
    ImGui::TextWrapped("%s", pending_problem_.c_str());
    ImGui::PopStyleColor();
  } else if (differs) {
    ImGui::TextColored(ImVec4(0.95f, 0.8f, 0.35f, 1), "edited: Reset applies it");
  }
  ImGui::BeginDisabled(!differs || status_->building);
  if (ImGui::Button("Apply (Reset)")) apply_parameters();
  ImGui::SameLine();
  if (ImGui::Button("Revert") && status_->scene) {
    pending_ = *status_->scene;
    pending_problem_.clear();
  }
  ImGui::EndDisabled();
}

void GuiApp::output_section() {
  if (!ImGui::CollapsingHeader("Output", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::TextUnformatted("folder");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-FLT_MIN);
  ImGui::InputText("##folder", &output_dir_);
  ImGui::BeginDisabled(!snapshot_);
  if (ImGui::Button("Screenshot")) screenshot_requested_ = true;
  ImGui::SameLine();
  if (!recorder_.recording()) {
    if (ImGui::Button("Record PNGs")) {
      char name[64];
      std::snprintf(name, sizeof name, "/frames-%s-%lld", status_->scene ? status_->scene->name.c_str() : "scene",
                    static_cast<long long>(snapshot_ ? snapshot_->step : 0));
      try {
        recorder_.start(output_dir_ + name);
        post("recording into " + recorder_.dir(), false);
      } catch (const std::exception& e) {
        post(std::string("cannot record: ") + e.what(), true);
      }
    }
    ImGui::SameLine();
    ImGui::Checkbox("view only", &record_view_only_);
  } else {
    ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.6f, 0.15f, 0.15f, 1));
    char label[64];
    std::snprintf(label, sizeof label, "Stop recording (%d)", recorder_.frames());
    if (ImGui::Button(label)) {
      try {
        const int frames = recorder_.stop();
        post(std::to_string(frames) + " frames in " + recorder_.dir(), false);
      } catch (const std::exception& e) {
        post(std::string("recording failed: ") + e.what(), true);
      }
    }
    ImGui::PopStyleColor();
  }
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("one PNG per new step shown (the window, or only the solid), with frames.csv");

  ImGui::BeginDisabled(!snapshot_ || !status_->scene);
  if (ImGui::Button("Export VTK")) export_vtk();
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(
        "the state shown, as ParaView files (fragsim run --vtk-every's format): "
        "folder/vtk-SCENE-stepN/fragsim.pvd (docs/paraview.md)");
  ImGui::SameLine();
  ImGui::Checkbox("zlib", &vtk_compress_);
  help_marker("Compress the VTK files' arrays (smaller, slower to write).");

  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
  ImGui::InputText("##configname", &config_name_);
  ImGui::SameLine();
  ImGui::BeginDisabled(!status_->scene);
  if (ImGui::Button("Save config")) {
    const std::string path = (std::filesystem::path(output_dir_) / config_name_).string();
    try {
      save_config(*status_->scene, path);
      last_saved_config_ = path;
      post("saved " + path + " (the current world's parameters)", false);
    } catch (const std::exception& e) {
      post(std::string("cannot save the config: ") + e.what(), true);
    }
  }
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("the parameters of the running world (not unapplied edits), as `fragsim run` reads them");
  if (!last_saved_config_.empty()) {
    std::string command = "fragsim run " + last_saved_config_;
    ImGui::SetNextItemWidth(-FLT_MIN);
    ImGui::InputText("##command", &command, ImGuiInputTextFlags_ReadOnly);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("reproduces this run (copy with Ctrl+A, Ctrl+C)");
  }
}

void GuiApp::messages_section() {
  if (!ImGui::CollapsingHeader("Messages")) return;
  for (auto it = messages_.rbegin(); it != messages_.rend(); ++it) {
    if (it->error) ImGui::PushStyleColor(ImGuiCol_Text, kErrorText);
    ImGui::TextWrapped("%s", it->text.c_str());
    if (it->error) ImGui::PopStyleColor();
  }
}

// ---------------------------------------------------------------------------------------------
// Right panel

void GuiApp::right_panel(float x, float width, float height) {
  ImGui::SetNextWindowPos(ImVec2(x, 0));
  ImGui::SetNextWindowSize(ImVec2(width, height));
  ImGui::Begin("inspector and plots", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings);
  inspector_section();
  if (ImGui::BeginTabBar("plots")) {
    if (ImGui::BeginTabItem("Live plots")) {
      plots_section();
      ImGui::EndTabItem();
    }
    // A new F(m) brings its tab to the front once.
    if (ImGui::BeginTabItem("Fragment masses F(m)", nullptr, select_mass_tab_ ? ImGuiTabItemFlags_SetSelected : 0)) {
      mass_plot();
      ImGui::EndTabItem();
    }
    select_mass_tab_ = false;
    ImGui::EndTabBar();
  }
  ImGui::End();
}

// The selected beam or polygon, in the snapshot the view shows (so that the numbers belong to
// the picture).
void GuiApp::inspector_section() {
  if (!ImGui::CollapsingHeader("Inspector", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const std::shared_ptr<const Snapshot>& shown = shown_ ? shown_->request.snapshot : snapshot_;
  if (shown) {  // ids of another world (the view not yet redrawn) select nothing
    if (selected_polygon_ >= shown->model->polygon_count) selected_polygon_ = -1;
    if (selected_beam_ >= shown->model->beam_count) selected_beam_ = -1;
  }
  if (!shown || (selected_polygon_ < 0 && selected_beam_ < 0)) {
    ImGui::TextDisabled("click a polygon or a beam in the view");
    return;
  }
  if (selected_beam_ >= 0)
    beam_inspector(*shown);
  else
    polygon_inspector(*shown);
}

// Beam b: its two polygons (buttons that select them), its rows, its breaking ratio as a bar.
void GuiApp::beam_inspector(const Snapshot& s) {
  const Model& m = *s.model;
  const int b = selected_beam_;
  const int i = m.beam_i[b], j = m.beam_j[b];
  ImGui::TextColored(ImVec4(1, 0.55f, 0.95f, 1), "beam %d", b);
  ImGui::SameLine();
  ImGui::TextDisabled("between polygons");
  ImGui::SameLine();
  if (ImGui::SmallButton(std::to_string(i).c_str())) selected_polygon_ = i, selected_beam_ = -1;
  ImGui::SameLine();
  ImGui::TextDisabled("and");
  ImGui::SameLine();
  if (ImGui::SmallButton(std::to_string(j).c_str())) selected_polygon_ = j, selected_beam_ = -1;
  if (selected_beam_ < 0 || !begin_rows("beam")) return;
  beam_rows(s, b, status_->scene.get());
  ImGui::EndTable();
  ratio_bar(s.beam_ratio[b]);
}

// Polygon k: its fragment (size and mass), its rows, and the table of its beams.
void GuiApp::polygon_inspector(const Snapshot& s) {
  const Model& m = *s.model;
  const int k = selected_polygon_;
  ImGui::TextColored(ImVec4(0.35f, 0.75f, 1, 1), "polygon %d", k);
  ImGui::SameLine();
  const int fragment = static_cast<int>(s.fragment.size()) > k ? s.fragment[k] : -1;
  int fragment_size = 0;
  double fragment_mass = 0;
  for (int q = 0; q < m.polygon_count; ++q)
    if (s.fragment[q] == fragment) ++fragment_size, fragment_mass += m.mass[q];
  ImGui::TextDisabled("in fragment %d (%d polygon%s, %.4g g)", fragment, fragment_size, fragment_size == 1 ? "" : "s",
                      fragment_mass);
  if (begin_rows("polygon")) {
    polygon_rows(s, k);
    ImGui::EndTable();
  }
  polygon_beams_table(s, k);
}

// The beams of polygon k, a row each (id, the other polygon, strain, largest angle, ratio or
// "broken"); clicking a row selects the beam.
void GuiApp::polygon_beams_table(const Snapshot& s, int k) {
  const Model& m = *s.model;
  const std::vector<int> beams = beams_of_polygon(m, k);
  const ImGuiTableFlags flags =
      ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_SizingStretchSame;
  if (!ImGui::BeginTable("beams", 5, flags)) return;
  ImGui::TableSetupColumn("beam");
  ImGui::TableSetupColumn("to");
  ImGui::TableSetupColumn("\xce\xb5 (%)");
  ImGui::TableSetupColumn("|\xce\xb8| (deg)");
  ImGui::TableSetupColumn("ratio");
  ImGui::TableHeadersRow();
  for (int b : beams) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    char label[32];
    std::snprintf(label, sizeof label, "%d", b);
    if (ImGui::Selectable(label, false, ImGuiSelectableFlags_SpanAllColumns)) selected_beam_ = b;
    ImGui::TableSetColumnIndex(1);
    ImGui::Text("%d", m.beam_i[b] == k ? m.beam_j[b] : m.beam_i[b]);
    ImGui::TableSetColumnIndex(2);
    ImGui::Text("%+.3f", s.beam_strain[b] * 100);
    ImGui::TableSetColumnIndex(3);
    ImGui::Text("%.3f", std::max(std::abs(s.beam_theta_i[b]), std::abs(s.beam_theta_j[b])) * kRadToDeg);
    ImGui::TableSetColumnIndex(4);
    if (s.beam_intact[b])
      ImGui::Text("%.3f", s.beam_ratio[b]);
    else
      ImGui::TextDisabled("broken");
  }
  ImGui::EndTable();
}

void GuiApp::plots_section() {
  if (history_.time_ms.empty()) {
    ImGui::TextDisabled("no samples yet");
    return;
  }
  const History& h = history_;
  const float tall = 180;
  PlotAxes energy;
  energy.x_label = "t (ms)";
  energy.y_label = "energy (erg)";
  energy.y_from_zero = true;
  plot("energy", energy,
       {{"kinetic", &h.time_ms, &h.kinetic, kOrange},
        {"elastic", &h.time_ms, &h.beam, kBlue},
        {"broken", &h.time_ms, &h.broken, kRed},
        {"contact work", &h.time_ms, &h.contact, kPurple},
        {"total", &h.time_ms, &h.total, kGrey, true, false, 1.0f}},
       tall);
  if (ImGui::BeginTable("counts", 2, ImGuiTableFlags_SizingStretchSame)) {
    ImGui::TableNextColumn();
    PlotAxes beams;
    beams.x_label = "t (ms)";
    beams.y_label = "intact beams";
    plot("beams", beams, {{"", &h.time_ms, &h.intact, kGreen}}, 0.75f * tall);
    ImGui::TableNextColumn();
    PlotAxes fragments;
    fragments.x_label = "t (ms)";
    fragments.y_label = "fragments";
    fragments.y_from_zero = true;
    plot("fragments", fragments, {{"", &h.time_ms, &h.fragments, kYellow}}, 0.75f * tall);
    ImGui::EndTable();
  }
}

void GuiApp::mass_plot() {
  ImGui::BeginDisabled(analysing_ || !snapshot_);
  if (ImGui::Button(analysing_ ? "analysing..." : "Analyse now")) start_analysis();
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (!report_) {
    ImGui::TextDisabled("computed when the run ends");
    return;
  }
  const FragmentAnalysis& a = report_->analysis;
  ImGui::TextDisabled("at t = %.3f ms (step %lld)", report_->time * 1e3, static_cast<long long>(report_->step));
  ImGui::TextWrapped("%d fragments, %d of 2+ polygons; the largest %.4g g of %.4g g", a.fragments,
                     a.fragments - a.singles, a.largest_mass, a.total_mass);
  if (a.mle.valid) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(kBlue));
    ImGui::TextWrapped("\xce\xb2 = %.3f \xc2\xb1 %.3f  maximum likelihood over m \xe2\x89\xa5 %.3g g (%d fragments)",
                       a.mle.beta, a.mle.beta_err, a.mle.xmin, a.mle.tail);
    ImGui::PopStyleColor();
    if (a.slope.valid)
      ImGui::TextWrapped("\xce\xb2 = %.3f \xc2\xb1 %.3f  slope of F(m) over %d bins", a.slope.beta, a.slope.beta_err,
                         a.slope.bins);
  } else {
    ImGui::TextDisabled("too few fragments of 2+ polygons for a fit");
  }
  PlotAxes axes;
  axes.x_label = "m (g)";
  axes.y_label = "F(m) (1/g)";
  axes.log_x = axes.log_y = true;
  plot("mass", axes,
       {{"all fragments", &plot_mass_all_, &plot_density_all_, kGrey, false, true},
        {"2+ polygons", &plot_mass_, &plot_density_multi_, kOrange, false, true},
        {a.mle.valid ? "power-law fit" : "", &fit_mass_, &fit_density_, kBlue, true, false, 2.0f}},
       std::max(230.0f, ImGui::GetContentRegionAvail().y - 4));
}

// ---------------------------------------------------------------------------------------------
// Status bar

void GuiApp::status_bar(float y, float width, float height) {
  ImGui::SetNextWindowPos(ImVec2(0, y));
  ImGui::SetNextWindowSize(ImVec2(width, height));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 4));
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  const ImVec4 fps_colour = ui_fps_ >= 30 ? kGoodText : kErrorText;
  ImGui::TextColored(fps_colour, "UI %.0f fps", ui_fps_);
  ImGui::SameLine();
  ImGui::TextDisabled("| view %d redraws/s | sim %.0f steps/s |", static_cast<int>(view_stamps_.size()),
                      status_->running ? status_->steps_per_second : 0.0);
  ImGui::SameLine();
  if (mouse_in_view_) {
    ImGui::TextDisabled("(%.2f, %.2f) cm |", mouse_world_[0], mouse_world_[1]);
    ImGui::SameLine();
  }
  if (recorder_.recording()) {
    ImGui::TextColored(kErrorText, "REC %d |", recorder_.frames());
    ImGui::SameLine();
  }
  if (!messages_.empty()) {
    const Message& m = messages_.back();
    if (m.error)
      ImGui::TextColored(kErrorText, "%s", m.text.c_str());
    else
      ImGui::TextUnformatted(m.text.c_str());
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

void GuiApp::error_modal() {
  if (open_modal_) {
    ImGui::OpenPopup("Error");
    open_modal_ = false;
  }
  ImGui::SetNextWindowSize(ImVec2(480, 0));
  if (ImGui::BeginPopupModal("Error", nullptr, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::TextWrapped("%s", modal_text_.c_str());
    ImGui::Spacing();
    if (ImGui::Button("OK", ImVec2(120, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter)) ||
        ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
      ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

}  // namespace fragsim
