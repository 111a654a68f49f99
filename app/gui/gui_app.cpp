// Sections: helpers | construction and scenes | one frame (reading the simulation, layout) |
// left panel (scene, run, view, parameters, output, messages) | right panel (inspector, plots,
// F(m)) | status bar | the solid's view (drawing, zoom, pan, picking) | output (screenshots,
// recording) | automation and frame-rate measurement.
#include "app/gui/gui_app.h"

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "imgui.h"
#include "imgui_stdlib.h"

#include "app/config.h"
#include "app/gui/picking.h"
#include "app/gui/plot.h"
#include "app/gui/scene_params.h"
#include "app/gui/solid_view.h"
#include "app/output.h"
#include "render/gl.h"

namespace fragsim {
namespace {

// ---------------------------------------------------------------------------------------------
// Helpers

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

constexpr float kLeftWidth = 350, kRightWidth = 430;
constexpr double kRadToDeg = 180.0 / M_PI;
constexpr size_t kHistoryLimit = 40000;  // samples kept per series (older ones thinned)
constexpr int kBootstrap = 200;           // as `fragsim run`

// Tableau 10: readable on the dark panels.
const ImU32 kBlue = IM_COL32(78, 145, 220, 255), kOrange = IM_COL32(255, 152, 48, 255),
            kGreen = IM_COL32(80, 190, 80, 255), kRed = IM_COL32(232, 76, 76, 255),
            kPurple = IM_COL32(175, 130, 215, 255), kGrey = IM_COL32(170, 170, 170, 255),
            kYellow = IM_COL32(225, 205, 60, 255), kCyan = IM_COL32(60, 200, 215, 255);
const ImVec4 kErrorText(1.0f, 0.45f, 0.4f, 1.0f);
const ImVec4 kGoodText(0.55f, 0.85f, 0.55f, 1.0f);

const ColourMode kModes[] = {ColourMode::kRatio, ColourMode::kStrain, ColourMode::kFragments, ColourMode::kSpeed,
                             ColourMode::kPlain};
const char* mode_label(ColourMode m) {
  switch (m) {
    case ColourMode::kRatio: return "breaking ratio (beams)";
    case ColourMode::kStrain: return "strain";
    case ColourMode::kFragments: return "fragments";
    case ColourMode::kSpeed: return "speed";
    case ColourMode::kPlain: return "plain";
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

// An input of a double in the config's units; returns true when edited.
bool input_number(const char* label, double* value, const char* format = "%.6g") {
  ImGui::TextUnformatted(label);
  ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.5f);
  ImGui::SetNextItemWidth(-FLT_MIN);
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

}  // namespace

void GuiApp::History::clear() {
  for (auto* v : {&time_ms, &kinetic, &beam, &broken, &contact, &total, &intact, &fragments, &max_ratio}) v->clear();
}

void GuiApp::History::add(const SeriesSample& s) {
  if (time_ms.size() >= kHistoryLimit) {
    // Keep every other sample: a long run keeps its whole span at half the resolution.
    for (auto* v : {&time_ms, &kinetic, &beam, &broken, &contact, &total, &intact, &fragments, &max_ratio}) {
      size_t out = 0;
      for (size_t k = 0; k < v->size(); k += 2) (*v)[out++] = (*v)[k];
      v->resize(out);
    }
  }
  time_ms.push_back(s.time * 1e3);
  kinetic.push_back(s.energies.kinetic());
  beam.push_back(s.energies.beam);
  broken.push_back(s.energies.broken);
  contact.push_back(s.energies.contact_work);
  total.push_back(s.energies.total());
  intact.push_back(s.intact_beams);
  fragments.push_back(s.fragments);
  max_ratio.push_back(s.max_ratio);
}

// ---------------------------------------------------------------------------------------------
// Construction and scenes

GuiApp::GuiApp(const GuiOptions& options) : options_(options) {
  started_ = now_seconds();
  SimController::Options sim;
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  // One core is left to the UI and the software rasteriser.
  sim.threads = options.threads > 0 ? options.threads : std::max(1, cores - 1);
  sim.paced = !options.unpaced;
  sim.steps_per_frame = std::max(1, options.steps_per_frame);
  controller_ = std::make_unique<SimController>(sim);
  view_ = std::make_unique<SolidView>();
  status_ = controller_->status();
  steps_per_frame_ = sim.steps_per_frame;
  paced_ = sim.paced;
  samples_ = options.samples;
  output_dir_ = options.out_dir;
  scene_names_ = list_scenes(scenes_dir());
  draw_.background = Rgba{255, 255, 255, 255};
  if (!options.mode.empty() && !parse_colour_mode(options.mode, &draw_.mode))
    post("--mode " + options.mode + ": not a colour mode (ratio, strain, fragments, speed, plain)", true);
  load_scene(options.config, options.sets);
  post(std::string("OpenGL: ") + gl_description(), false);
}

GuiApp::~GuiApp() {
  if (analysis_job_.valid()) analysis_job_.wait();
  try {
    recorder_.stop();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fragsim-gui: %s\n", e.what());
  }
}

std::string GuiApp::default_mode_for(const SceneDef& def) const {
  return def.physics.breaking_enabled ? "ratio" : "strain";
}

void GuiApp::load_scene(const std::string& name_or_path, const std::vector<std::string>& sets) {
  const std::string path = resolve_scene_path(name_or_path);
  try {
    const Config config = load_config(path, sets);
    pending_ = config.scene;
    have_pending_ = true;
    pending_problem_.clear();
    scene_index_ = -1;
    for (size_t k = 0; k < scene_names_.size(); ++k)
      if (path == resolve_scene_path(scene_names_[k])) scene_index_ = static_cast<int>(k);
    if (scene_index_ < 0) open_path_ = path;
    if (options_.mode.empty()) parse_colour_mode(default_mode_for(pending_), &draw_.mode);
    config_name_ = pending_.name + ".toml";
    controller_->reset(pending_);
    char text[160];
    std::snprintf(text, sizeof text, "loaded %s: building about %.0f polygons", path.c_str(),
                  estimate_polygons(pending_.lattice));
    post(text, false);
  } catch (const std::exception& e) {
    post(e.what(), true);
    if (options_.exit) {
      std::fprintf(stderr, "fragsim-gui: %s\n", e.what());
      exit_code_ = 2;
      exit_requested_ = true;
    }
  }
}

void GuiApp::apply_parameters() {
  if (!have_pending_) return;
  pending_problem_ = check_scene(pending_);
  if (!pending_problem_.empty()) {
    post("not applied: " + pending_problem_, true);
    return;
  }
  controller_->reset(pending_);
  post("reset: building the solid", false);
}

void GuiApp::post(const std::string& text, bool error) {
  messages_.push_back(Message{text, error});
  while (messages_.size() > 60) messages_.pop_front();
  if (error) {
    std::fprintf(stderr, "fragsim-gui: %s\n", text.c_str());
    if (!options_.exit) {  // automation has no one to close a modal
      modal_text_ = text;
      open_modal_ = true;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// One frame

void GuiApp::frame(int width, int height) {
  const double now = now_seconds();
  if (last_frame_start_ > 0) {
    const float ms = static_cast<float>((now - last_frame_start_) * 1e3);
    if (frame_ms_.size() < 120) frame_ms_.push_back(ms);
    else frame_ms_[frame_ms_next_] = ms;
    frame_ms_next_ = (frame_ms_next_ + 1) % 120;
  }
  last_frame_start_ = now;
  frame_stamps_.push_back(now);
  while (frame_stamps_.size() > 2 && frame_stamps_.front() < now - 1.0) frame_stamps_.pop_front();
  while (view_stamps_.size() > 0 && view_stamps_.front() < now - 1.0) view_stamps_.pop_front();
  if (frame_stamps_.size() >= 2 && frame_stamps_.back() > frame_stamps_.front())
    ui_fps_ = (frame_stamps_.size() - 1) / (frame_stamps_.back() - frame_stamps_.front());

  controller_->frame_tick();
  read_simulation();

  // Keyboard: space runs or pauses, the right arrow steps (not while typing in a field).
  const ImGuiIO& io = ImGui::GetIO();
  if (!io.WantTextInput && status_->generation > 0) {
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space), false)) {
      if (status_->running) controller_->pause();
      else controller_->run();
    }
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow), true)) controller_->step(1);
  }

  const float w = static_cast<float>(width), h = static_cast<float>(height);
  const float bar = ImGui::GetFrameHeight() + 2 * ImGui::GetStyle().WindowPadding.y - 4;
  const float left = std::min(kLeftWidth, 0.3f * w), right = std::min(kRightWidth, 0.32f * w);
  left_panel(left, h - bar);
  right_panel(w - right, right, h - bar);
  view_window(left, 0, w - left - right, h - bar);
  status_bar(h - bar, w, bar);
  error_modal();
  automation();
  measure_frame_rate();
}

void GuiApp::read_simulation() {
  status_ = controller_->status();
  snapshot_ = controller_->latest();
  for (const SeriesSample& s : controller_->take_samples()) {
    if (s.generation != history_.generation) {
      history_.clear();
      history_.generation = s.generation;
    }
    history_.add(s);
  }
  if (status_->error_serial != seen_error_serial_) {
    seen_error_serial_ = status_->error_serial;
    post(status_->error, true);
  }
  if (status_->generation != generation_ && snapshot_) {
    // A new world: the old ids mean nothing in it.
    const bool first = generation_ == 0;
    generation_ = status_->generation;
    selected_polygon_ = selected_beam_ = -1;
    report_.reset();
    was_finished_ = false;
    const ViewRect before = view_->drawn() ? model_bounds(*view_->drawn()->model, 0) : ViewRect{};
    const ViewRect after = model_bounds(*snapshot_->model, 0);
    const double tolerance = 0.02 * std::max(after.x1 - after.x0, after.y1 - after.y0);
    if (first || std::abs(before.x0 - after.x0) > tolerance || std::abs(before.x1 - after.x1) > tolerance ||
        std::abs(before.y0 - after.y0) > tolerance || std::abs(before.y1 - after.y1) > tolerance)
      view_->fit_initial(*snapshot_->model);
    char text[200];
    std::snprintf(text, sizeof text, "world %llu: %d polygons, %d beams, omega*dt <= %.3g, %d thread%s",
                  static_cast<unsigned long long>(generation_), status_->polygons, status_->beams,
                  status_->stability.upper_omega_dt(), status_->threads, status_->threads == 1 ? "" : "s");
    post(text, false);
  }
  if (status_->finished && !was_finished_ && status_->generation == generation_) {
    post("run finished: " + (status_->stop_reason == "quiet_steps" ? std::string("no beam broke for ") +
                                                                      std::to_string(status_->scene->quiet_steps) +
                                                                      " steps (the stop rule)"
                                                                : status_->stop_reason),
         false);
    start_analysis();
  }
  was_finished_ = status_->finished;

  if (analysing_ && analysis_job_.valid() &&
      analysis_job_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    analysing_ = false;
    try {
      FragmentReport report = analysis_job_.get();
      if (report_generation_ == generation_) {
        const FragmentAnalysis& a = report.analysis;
        plot_mass_.clear(), plot_density_multi_.clear(), plot_mass_all_.clear(), plot_density_all_.clear();
        fit_mass_.clear(), fit_density_.clear();
        for (const HistogramBin& b : a.histogram_multi)
          if (b.count > 0) plot_mass_.push_back(std::sqrt(b.low * b.high)), plot_density_multi_.push_back(b.density);
        for (const HistogramBin& b : a.histogram_all)
          if (b.count > 0) plot_mass_all_.push_back(std::sqrt(b.low * b.high)), plot_density_all_.push_back(b.density);
        const int multi = a.fragments - a.singles;
        if (a.mle.valid && multi > 0) {
          // The fitted density of the tail, on F's normalisation: (tail / multi) (beta-1)/xmin (m/xmin)^-beta.
          const double amplitude = static_cast<double>(a.mle.tail) / multi * (a.mle.beta - 1) / a.mle.xmin;
          double largest = a.mle.xmin;
          for (size_t k = 0; k < report.masses.size(); ++k)
            if (report.polygons[k] > 1) largest = std::max(largest, report.masses[k]);
          for (int k = 0; k <= 24; ++k) {
            const double m = a.mle.xmin * std::pow(largest / a.mle.xmin, k / 24.0);
            fit_mass_.push_back(m);
            fit_density_.push_back(amplitude * std::pow(m / a.mle.xmin, -a.mle.beta));
          }
        }
        report_ = std::move(report);
      }
    } catch (const std::exception& e) {
      post(std::string("fragment analysis failed: ") + e.what(), true);
    }
  }
}

void GuiApp::start_analysis() {
  if (analysing_ || !snapshot_) return;
  std::shared_ptr<const Snapshot> s = snapshot_;
  report_generation_ = generation_;
  analysing_ = true;
  analysis_job_ = std::async(std::launch::async, [s] { return analyse_snapshot(*s, kBootstrap); });
}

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
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize("Open").x - 2 * ImGui::GetStyle().FramePadding.x - ImGui::GetStyle().ItemSpacing.x);
  const bool enter = ImGui::InputTextWithHint("##open", "config file (.toml)", &open_path_, ImGuiInputTextFlags_EnterReturnsTrue);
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
  help_marker("On: the simulation does 'steps per frame' steps per UI frame. Off: it runs as fast as it can and "
              "the view shows the newest step.");
  ImGui::SameLine();
  if (ImGui::Checkbox("stop rule", &stop_rule_)) controller_->set_stop_rule(stop_rule_);
  help_marker("Pause when no beam has broken for run.quiet_steps steps (after the first break), or at run.t_max, "
              "as `fragsim run` stops.");

  if (begin_rows("run")) {
    const char* state = st.building            ? "building the solid..."
                        : st.generation == 0   ? "no world"
                        : st.running           ? "running"
                        : st.finished          ? "finished"
                                               : "paused";
    if (st.finished) row("state", "%s (%s)", state, st.stop_reason.c_str());
    else row("state", "%s", state);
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
      draw_.speed_scale = automatic ? 0 : (view_->speed_scale() > 0 ? view_->speed_scale() : 2e4);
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
  if (ImGui::Button("Fit solid") && snapshot_) view_->fit_initial(*snapshot_->model);
  ImGui::SameLine();
  if (ImGui::Button("Fit fragments") && snapshot_) view_->fit_current(*snapshot_);
  ImGui::SameLine();
  ImGui::Checkbox("follow", &follow_);
  ImGui::TextDisabled("zoom %.2fx: wheel; pan: drag; click: inspect", view_->zoom_factor());
}

void GuiApp::parameters_section() {
  if (!ImGui::CollapsingHeader("Parameters", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (!have_pending_) {
    ImGui::TextDisabled("load a scene first");
    return;
  }
  SceneDef& d = pending_;
  bool edited = false;
  ImGui::PushItemWidth(-FLT_MIN);

  const char* kinds[] = {"explosion", "impact", "uniaxial"};
  int kind = static_cast<int>(d.kind);
  ImGui::TextUnformatted("scene");
  ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.5f);
  ImGui::SetNextItemWidth(-FLT_MIN);
  if (ImGui::Combo("##kind", &kind, kinds, 3)) {
    d.kind = static_cast<SceneKind>(kind);
    d.lattice.shape = d.kind == SceneKind::kExplosion ? SolidShape::kDisc : SolidShape::kBlock;
    edited = true;
  }
  const char* shapes[] = {"disc", "block"};
  int shape = static_cast<int>(d.lattice.shape);
  ImGui::TextUnformatted("solid");
  ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.5f);
  ImGui::SetNextItemWidth(-FLT_MIN);
  if (ImGui::Combo("##shape", &shape, shapes, 2)) d.lattice.shape = static_cast<SolidShape>(shape), edited = true;
  if (d.lattice.shape == SolidShape::kDisc) {
    edited |= input_number("diameter (cm)", &d.lattice.diameter);
  } else {
    edited |= input_number("width (cm)", &d.lattice.width);
    edited |= input_number("height (cm)", &d.lattice.height);
  }
  edited |= input_number("cell (cm)", &d.lattice.cell);
  ImGui::TextUnformatted("seed");
  ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.5f);
  ImGui::SetNextItemWidth(-FLT_MIN);
  edited |= ImGui::InputScalar("##seed", ImGuiDataType_U64, &d.lattice.seed);
  ImGui::TextDisabled("about %.0f polygons; size for", estimate_polygons(d.lattice));
  for (double target : {1e3, 1e4, 3e4}) {
    ImGui::SameLine();
    char label[16];
    std::snprintf(label, sizeof label, "%g", target);
    if (ImGui::SmallButton(label)) {
      // Scale the solid (not the cell, which sets the physics) to about `target` polygons.
      const double f = std::sqrt(target / std::max(1.0, estimate_polygons(d.lattice)));
      d.lattice.diameter *= f, d.lattice.width *= f, d.lattice.height *= f;
      edited = true;
    }
  }

  ImGui::Separator();
  edited |= input_number("density (g/cm\xc2\xb3)", &d.material.density);
  edited |= input_number("E (dyn/cm\xc2\xb2)", &d.material.E);
  edited |= input_number("Y (dyn/cm\xc2\xb2)", &d.material.Y);

  ImGui::Separator();
  edited |= ImGui::Checkbox("breaking", &d.physics.breaking_enabled);
  ImGui::SameLine();
  int mode = d.physics.break_mode == BreakMode::kStretch ? 0 : 1;
  ImGui::SetNextItemWidth(-FLT_MIN);
  const char* modes[] = {"stretch only", "stretch and compression"};
  if (ImGui::Combo("##breakmode", &mode, modes, 2))
    d.physics.break_mode = mode == 0 ? BreakMode::kStretch : BreakMode::kAll, edited = true;
  edited |= input_scaled("t_\xce\xb5 (%)", &d.physics.t_eps, 100.0);
  edited |= input_scaled("t_\xce\xb8 (deg)", &d.physics.t_theta, kRadToDeg);

  ImGui::Separator();
  if (d.kind == SceneKind::kExplosion) edited |= input_number("explosion energy (erg)", &d.explosion_energy);
  if (d.kind == SceneKind::kImpact) edited |= input_scaled("impact speed (m/s)", &d.impact_speed, 0.01);
  if (d.kind == SceneKind::kUniaxial) {
    int compression = d.uniaxial_compression ? 1 : 0;
    const char* ways[] = {"elongation", "compression"};
    ImGui::SetNextItemWidth(-FLT_MIN);
    if (ImGui::Combo("##uniaxial", &compression, ways, 2)) d.uniaxial_compression = compression == 1, edited = true;
    edited |= input_number("layer speed (cm/s)", &d.uniaxial_speed);
    edited |= input_number("ramp time (s)", &d.uniaxial_ramp_time);
  }
  edited |= input_number("dt (s)", &d.physics.dt);
  if (ImGui::TreeNode("more")) {
    edited |= input_number("disorder", &d.lattice.disorder);
    edited |= ImGui::Checkbox("beams", &d.physics.beams_enabled);
    ImGui::SameLine();
    edited |= ImGui::Checkbox("contacts", &d.physics.contacts_enabled);
    ImGui::SameLine();
    edited |= ImGui::Checkbox("damping", &d.physics.damping_enabled);
    if (d.physics.damping_enabled) {
      edited |= input_number("contact damping", &d.physics.contact_damping_ratio);
      edited |= input_number("beam damping", &d.physics.beam_damping_ratio);
    }
    edited |= input_number("t_max (s)", &d.t_max);
    ImGui::TextUnformatted("quiet steps");
    ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.5f);
    ImGui::SetNextItemWidth(-FLT_MIN);
    edited |= ImGui::InputInt("##quiet", &d.quiet_steps);
    ImGui::TextUnformatted("sample every");
    ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.5f);
    ImGui::SetNextItemWidth(-FLT_MIN);
    edited |= ImGui::InputInt("##every", &d.series_every);
    ImGui::TreePop();
  }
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
  plots_section();
  mass_plot();
  ImGui::End();
}

void GuiApp::inspector_section() {
  if (!ImGui::CollapsingHeader("Inspector", ImGuiTreeNodeFlags_DefaultOpen)) return;
  // The snapshot the view shows, so that the numbers belong to the picture.
  const std::shared_ptr<const Snapshot>& shown = view_->drawn() ? view_->drawn() : snapshot_;
  if (!shown || (selected_polygon_ < 0 && selected_beam_ < 0)) {
    ImGui::TextDisabled("click a polygon or a beam in the view");
    return;
  }
  const Snapshot& s = *shown;
  const Model& m = *s.model;
  const SceneDef* def = status_->scene.get();
  if (selected_polygon_ >= m.polygon_count) selected_polygon_ = -1;
  if (selected_beam_ >= m.beam_count) selected_beam_ = -1;

  if (selected_beam_ >= 0) {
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
    if (selected_beam_ >= 0 && begin_rows("beam")) {
      const bool intact = s.beam_intact[b] != 0;
      row("state", "%s", intact ? "intact" : "broken (values at its last evaluation)");
      row("l0, S", "%.4g cm, %.4g cm", m.beam_length[b], m.beam_section[b]);
      row("strain \xce\xb5", "%+.4f %%", s.beam_strain[b] * 100);
      row("\xce\xb8_i", "%+.4f deg (%+.3g rad)", s.beam_theta_i[b] * kRadToDeg, s.beam_theta_i[b]);
      row("\xce\xb8_j", "%+.4f deg (%+.3g rad)", s.beam_theta_j[b] * kRadToDeg, s.beam_theta_j[b]);
      row("breaking ratio", "%.4f", s.beam_ratio[b]);
      if (def) {
        const double stretch = std::pow(s.beam_strain[b] / def->physics.t_eps, 2);
        const double bend = std::max(std::abs(s.beam_theta_i[b]), std::abs(s.beam_theta_j[b])) / def->physics.t_theta;
        row("  (\xce\xb5/t_\xce\xb5)\xc2\xb2", "%.4f", stretch);
        row("  max|\xce\xb8|/t_\xce\xb8", "%.4f", bend);
      }
      ImGui::EndTable();
      char overlay[32];
      std::snprintf(overlay, sizeof overlay, "%.2f of the threshold", s.beam_ratio[b]);
      ImGui::PushStyleColor(ImGuiCol_PlotHistogram, s.beam_ratio[b] >= 0.8 ? ImVec4(0.85f, 0.3f, 0.2f, 1)
                                                                            : ImVec4(0.85f, 0.65f, 0.2f, 1));
      ImGui::ProgressBar(static_cast<float>(std::clamp(s.beam_ratio[b], 0.0, 1.0)), ImVec2(-FLT_MIN, 0), overlay);
      ImGui::PopStyleColor();
    }
    return;
  }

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
    const double speed = std::hypot(s.vx[k], s.vy[k]);
    row("mass", "%.4g g (area %.4g cm\xc2\xb2)", m.mass[k], m.area[k]);
    row("position", "(%.3f, %.3f) cm", s.x[k], s.y[k]);
    row("velocity", "(%.4g, %.4g) cm/s", s.vx[k], s.vy[k]);
    row("speed", "%.4g m/s", speed / 100);
    row("rotation", "%+.4f deg, %.4g rad/s", s.phi[k] * kRadToDeg, s.omega[k]);
    row("kinetic energy", "%.4g erg",
        0.5 * m.mass[k] * speed * speed + 0.5 * m.inertia[k] * s.omega[k] * s.omega[k]);
    ImGui::EndTable();
  }
  const std::vector<int> beams = beams_of_polygon(m, k);
  if (ImGui::BeginTable("beams", 5, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_SizingStretchSame)) {
    ImGui::TableSetupColumn("beam");
    ImGui::TableSetupColumn("to");
    ImGui::TableSetupColumn("\xce\xb5 (%)");
    ImGui::TableSetupColumn("max|\xce\xb8| (deg)");
    ImGui::TableSetupColumn("ratio");
    ImGui::TableHeadersRow();
    for (int b : beams) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      char label[32];
      std::snprintf(label, sizeof label, "%d%s", b, s.beam_intact[b] ? "" : " x");
      if (ImGui::Selectable(label, false, ImGuiSelectableFlags_SpanAllColumns)) selected_beam_ = b;
      ImGui::TableSetColumnIndex(1);
      ImGui::Text("%d", m.beam_i[b] == k ? m.beam_j[b] : m.beam_i[b]);
      ImGui::TableSetColumnIndex(2);
      ImGui::Text("%+.3f", s.beam_strain[b] * 100);
      ImGui::TableSetColumnIndex(3);
      ImGui::Text("%.3f", std::max(std::abs(s.beam_theta_i[b]), std::abs(s.beam_theta_j[b])) * kRadToDeg);
      ImGui::TableSetColumnIndex(4);
      if (s.beam_intact[b]) ImGui::Text("%.3f", s.beam_ratio[b]);
      else ImGui::TextDisabled("broken");
    }
    ImGui::EndTable();
  }
}

void GuiApp::plots_section() {
  if (!ImGui::CollapsingHeader("Live plots", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (history_.time_ms.empty()) {
    ImGui::TextDisabled("no samples yet");
    return;
  }
  const History& h = history_;
  const float tall = std::max(120.0f, ImGui::GetContentRegionAvail().y * 0.22f);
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
  PlotAxes beams;
  beams.x_label = "t (ms)";
  beams.y_label = "intact beams";
  plot("beams", beams, {{"", &h.time_ms, &h.intact, kGreen}}, 0.75f * tall);
  PlotAxes fragments;
  fragments.x_label = "t (ms)";
  fragments.y_label = "fragments";
  fragments.y_from_zero = true;
  plot("fragments", fragments, {{"", &h.time_ms, &h.fragments, kYellow}}, 0.75f * tall);
}

void GuiApp::mass_plot() {
  if (!ImGui::CollapsingHeader("Fragment masses F(m)", ImGuiTreeNodeFlags_DefaultOpen)) return;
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
  ImGui::Text("%d fragments, %d of 2+ polygons; largest %.4g g of %.4g g", a.fragments, a.fragments - a.singles,
              a.largest_mass, a.total_mass);
  if (a.mle.valid) {
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kBlue), "\xce\xb2 = %.3f \xc2\xb1 %.3f (max. likelihood, m \xe2\x89\xa5 %.3g g, %d fragments)",
                       a.mle.beta, a.mle.beta_err, a.mle.xmin, a.mle.tail);
    if (a.slope.valid) ImGui::Text("\xce\xb2 = %.3f \xc2\xb1 %.3f (slope of F over %d bins)", a.slope.beta, a.slope.beta_err, a.slope.bins);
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
       std::max(150.0f, ImGui::GetContentRegionAvail().y - 4));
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
    if (m.error) ImGui::TextColored(kErrorText, "%s", m.text.c_str());
    else ImGui::TextUnformatted(m.text.c_str());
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

// ---------------------------------------------------------------------------------------------
// The solid's view

void GuiApp::view_window(float x, float y, float width, float height) {
  ImGui::SetNextWindowPos(ImVec2(x, y));
  ImGui::SetNextWindowSize(ImVec2(width, height));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0);
  ImGui::Begin("##view", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoScrollWithMouse);
  const int w = std::max(16, static_cast<int>(width)), h = std::max(16, static_cast<int>(height));
  const double now = now_seconds();

  // A new step is drawn at most every view_interval_ (the redraw of a large solid is the UI's
  // biggest cost); zoom, pan, colours and resizing redraw at once.
  view_drew_new_step_ = false;
  std::shared_ptr<const Snapshot> to_draw = snapshot_;
  const std::shared_ptr<const Snapshot>& drawn = view_->drawn();
  if (to_draw && drawn && drawn->model == to_draw->model && now - last_view_draw_ < view_interval_) to_draw = drawn;
  if (follow_ && to_draw && to_draw != drawn) view_->fit_current(*to_draw);
  try {
    if (view_->update(to_draw, draw_, w, h, samples_)) {
      glFinish();  // llvmpipe draws at the flush: count it in the cost
      const double cost = now_seconds() - now;
      view_cost_ = view_cost_ > 0 ? 0.8 * view_cost_ + 0.2 * cost : cost;
      // Redraws for new steps take at most about half of the UI's time.
      view_interval_ = view_cost_ > 0.006 ? std::min(0.25, 2.0 * view_cost_) : 0.0;
      last_view_draw_ = now;
      view_stamps_.push_back(now);
      const Snapshot& d = *view_->drawn();
      if (d.step != last_drawn_step_ || generation_ != last_drawn_generation_) {
        view_drew_new_step_ = true;
        last_drawn_step_ = d.step;
        last_drawn_generation_ = generation_;
      }
    }
  } catch (const std::exception& e) {
    post(std::string("drawing failed: ") + e.what(), true);
  }

  const ImVec2 origin = ImGui::GetCursorScreenPos();
  view_origin_[0] = origin.x;
  view_origin_[1] = origin.y;
  ImDrawList* list = ImGui::GetWindowDrawList();
  if (view_->drawn()) {
    list->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(view_->texture())), origin,
                   ImVec2(origin.x + view_->width(), origin.y + view_->height()));
  } else {
    list->AddRectFilled(origin, ImVec2(origin.x + w, origin.y + h), IM_COL32(255, 255, 255, 255));
  }
  ImGui::InvisibleButton("solid", ImVec2(static_cast<float>(w), static_cast<float>(h)),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  const ImGuiIO& io = ImGui::GetIO();
  const bool hovered = ImGui::IsItemHovered();
  const double px = io.MousePos.x - origin.x, py = io.MousePos.y - origin.y;
  mouse_in_view_ = hovered && view_->drawn();
  if (mouse_in_view_) {
    const Vec2 p = view_->to_world(px, py);
    mouse_world_[0] = p.x();
    mouse_world_[1] = p.y();
  }
  if (hovered && io.MouseWheel != 0) view_->zoom(px, py, std::pow(1.25, io.MouseWheel));
  if (ImGui::IsItemActivated()) drag_distance_ = 0;
  if (ImGui::IsItemActive()) {
    drag_distance_ += std::abs(io.MouseDelta.x) + std::abs(io.MouseDelta.y);
    if (drag_distance_ > 3 && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) view_->pan(io.MouseDelta.x, io.MouseDelta.y);
  }
  if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && snapshot_) view_->fit_initial(*snapshot_->model);
  if (ImGui::IsItemDeactivated() && drag_distance_ <= 3 && ImGui::IsMouseReleased(ImGuiMouseButton_Left) &&
      view_->drawn()) {
    // Picking in world coordinates against the snapshot on screen. Beams are drawn (and picked)
    // in the ratio and plain modes; the middle of a beam wins over the polygons under it.
    const Snapshot& s = *view_->drawn();
    const Vec2 p = view_->to_world(px, py);
    int beam = -1;
    if (draw_.mode == ColourMode::kRatio || draw_.mode == ColourMode::kPlain)
      beam = pick_beam(s, p, 4.0 / view_->transform().scale, 0.2);
    if (beam >= 0) {
      selected_beam_ = beam;
      selected_polygon_ = -1;
    } else {
      selected_polygon_ = pick_polygon(s, p);
      selected_beam_ = -1;
    }
  }
  draw_selection(view_origin_);

  if (status_->building || !view_->drawn()) {
    const char* text = status_->building ? "building the solid..." : "no scene: pick one on the left";
    const ImVec2 size = ImGui::CalcTextSize(text);
    const ImVec2 at(origin.x + 0.5f * (w - size.x), origin.y + 0.5f * (h - size.y));
    list->AddRectFilled(ImVec2(at.x - 12, at.y - 8), ImVec2(at.x + size.x + 12, at.y + size.y + 8), IM_COL32(30, 30, 36, 220), 6);
    list->AddText(at, IM_COL32(255, 255, 255, 255), text);
  }
  ImGui::End();
  ImGui::PopStyleVar(2);
}

void GuiApp::draw_selection(const float origin[2]) {
  const std::shared_ptr<const Snapshot>& shown = view_->drawn();
  if (!shown) return;
  const Snapshot& s = *shown;
  const Model& m = *s.model;
  const ViewTransform& t = view_->transform();
  ImDrawList* list = ImGui::GetWindowDrawList();
  const auto screen = [&](const Vec2& p) { return ImVec2(origin[0] + t.x(p.x()), origin[1] + t.y(p.y())); };
  if (selected_polygon_ >= 0 && selected_polygon_ < m.polygon_count) {
    std::vector<Vec2> outline;
    snapshot_polygon(s, selected_polygon_, &outline);
    std::vector<ImVec2> points;
    for (const Vec2& p : outline) points.push_back(screen(p));
    list->AddPolyline(points.data(), static_cast<int>(points.size()), IM_COL32(255, 255, 255, 255), ImDrawFlags_Closed, 5.0f);
    list->AddPolyline(points.data(), static_cast<int>(points.size()), IM_COL32(0, 140, 255, 255), ImDrawFlags_Closed, 2.5f);
  }
  if (selected_beam_ >= 0 && selected_beam_ < m.beam_count) {
    const int i = m.beam_i[selected_beam_], j = m.beam_j[selected_beam_];
    const ImVec2 a = screen(Vec2(s.x[i], s.y[i])), b = screen(Vec2(s.x[j], s.y[j]));
    list->AddLine(a, b, IM_COL32(255, 255, 255, 255), 6.0f);
    list->AddLine(a, b, IM_COL32(230, 40, 200, 255), 3.0f);
    list->AddCircleFilled(a, 3.5f, IM_COL32(230, 40, 200, 255));
    list->AddCircleFilled(b, 3.5f, IM_COL32(230, 40, 200, 255));
  }
}

// ---------------------------------------------------------------------------------------------
// Output

PngText GuiApp::png_text() const {
  PngText text = {{"Software", std::string("fragsim-gui ") + FRAGSIM_VERSION}};
  if (const auto& s = view_->drawn()) {
    text.push_back({"time_s", format_exact(s->time)});
    text.push_back({"step", std::to_string(s->step)});
  }
  if (status_->scene) {
    text.push_back({"config_hash", config_hash(*status_->scene)});
    text.push_back({"scene", status_->scene->name});
  }
  text.push_back({"mode", colour_mode_name(draw_.mode)});
  return text;
}

void GuiApp::take_screenshot_now(int width, int height) {
  std::string path = options_.screenshot;
  if (!automation_done_ || path.empty()) {
    char name[96];
    std::snprintf(name, sizeof name, "screenshot-%s-step%lld.png", status_->scene ? status_->scene->name.c_str() : "none",
                  static_cast<long long>(view_->drawn() ? view_->drawn()->step : 0));
    path = (std::filesystem::path(output_dir_) / name).string();
  }
  try {
    save_png(read_window_pixels(width, height), png_text(), path);
    post("screenshot " + path, false);
  } catch (const std::exception& e) {
    post(std::string("cannot save the screenshot: ") + e.what(), true);
    if (automation_done_) exit_code_ = 1;
  }
}

void GuiApp::after_render(int width, int height) {
  if (screenshot_requested_) {
    screenshot_requested_ = false;
    take_screenshot_now(width, height);
    if (automation_done_ && options_.exit && (options_.measure_seconds <= 0 || measure_done_)) exit_requested_ = true;
  }
  if (recorder_.recording() && view_drew_new_step_) {
    try {
      const auto& s = view_->drawn();
      recorder_.add(record_view_only_ ? read_view_pixels(view_->target()) : read_window_pixels(width, height),
                    png_text(), s->step, s->time);
    } catch (const std::exception& e) {
      post(std::string("recording stopped: ") + e.what(), true);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Automation (the smoke test) and frame-rate measurement

void GuiApp::automation() {
  const double now = now_seconds();
  if (options_.timeout > 0 && now - started_ > options_.timeout && !exit_requested_) {
    std::fprintf(stderr, "fragsim-gui: --timeout %.0f s reached before the automation finished\n", options_.timeout);
    exit_code_ = 3;
    exit_requested_ = true;
    return;
  }
  const SimStatus& st = *status_;
  if (!automation_started_ && st.generation > 0) {
    automation_started_ = true;
    if (options_.select_polygon >= 0) selected_polygon_ = options_.select_polygon;
    if (options_.select_beam >= 0) selected_beam_ = options_.select_beam, selected_polygon_ = -1;
    if (options_.run_steps >= 0) {
      paced_ = false;
      controller_->set_paced(false);
      controller_->run_until(options_.run_steps);
    } else if (options_.run) {
      controller_->run();
    }
    return;
  }
  if (!automation_started_ || automation_done_) return;
  const bool wants_end = !options_.screenshot.empty() || options_.exit;
  if (!wants_end || options_.measure_seconds > 0) {
    // Measuring: done when the measurement is.
    if (measure_done_) {
      automation_done_ = true;
      if (!options_.screenshot.empty()) screenshot_requested_ = true;
      else if (options_.exit) exit_requested_ = true;
    }
    return;
  }
  const bool reached = options_.run_steps < 0 || st.step >= options_.run_steps || st.finished;
  const bool shown = snapshot_ && view_->drawn() == snapshot_ && snapshot_->step == st.step;
  if (!reached || st.running || st.building || !shown) return;
  if (options_.analyse && !report_) {
    if (!analysing_) start_analysis();
    return;
  }
  // A few more frames so that the panels' layout (auto-sized on the first frames) has settled.
  if (++settle_frames_ < 4) return;
  automation_done_ = true;
  if (!options_.screenshot.empty()) screenshot_requested_ = true;
  else if (options_.exit) exit_requested_ = true;
}

void GuiApp::measure_frame_rate() {
  if (options_.measure_seconds <= 0 || measure_done_) return;
  const double now = now_seconds();
  const SimStatus& st = *status_;
  if (!measuring_) {
    if (!st.running || st.step == 0) return;
    measuring_ = true;
    measure_warmup_until_ = now + 1.0;  // the first second after the start is not counted
    return;
  }
  if (now < measure_warmup_until_) {
    measure_start_ = now;
    measure_view_draws_ = view_->draws();
    measure_step_start_ = st.step;
    return;
  }
  if (!frame_ms_.empty()) measured_frame_s_.push_back(frame_ms_[(frame_ms_next_ + frame_ms_.size() - 1) % frame_ms_.size()] / 1e3);
  if (now - measure_start_ < options_.measure_seconds && st.running) return;
  measure_done_ = true;
  const double span = now - measure_start_;
  std::vector<double> sorted = measured_frame_s_;
  std::sort(sorted.begin(), sorted.end());
  const double p95 = sorted.empty() ? 0 : sorted[std::min(sorted.size() - 1, static_cast<size_t>(0.95 * sorted.size()))];
  const double worst = sorted.empty() ? 0 : sorted.back();
  std::printf(
      "fragsim-gui frame rate: %d polygons, %zu frames in %.1f s: %.1f UI fps (95 %% of frames under %.1f ms, "
      "worst %.1f ms); %ld view redraws (%.1f/s, %.1f ms each); simulation %.0f steps/s (%lld steps)%s; %s\n",
      st.polygons, measured_frame_s_.size(), span, span > 0 ? measured_frame_s_.size() / span : 0.0, p95 * 1e3,
      worst * 1e3, view_->draws() - measure_view_draws_, span > 0 ? (view_->draws() - measure_view_draws_) / span : 0.0,
      view_cost_ * 1e3, span > 0 ? (st.step - measure_step_start_) / span : 0.0,
      static_cast<long long>(st.step - measure_step_start_), st.running ? "" : " (the run ended early)",
      gl_description().c_str());
  std::fflush(stdout);
}

}  // namespace fragsim
