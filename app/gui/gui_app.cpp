// SPDX-License-Identifier: GPL-3.0-or-later
// Sections: helpers | construction and scenes | one frame (layout; reading the simulation: samples,
// errors, a new world, the run's end, F(m)) | the solid's view (request, draw, place; zoom, pan,
// picking) | output (screenshots, recording) | automation and frame-rate measurement. The panels are in gui_panels.cpp.
#include "app/gui/gui_app.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "imgui.h"

#include "app/gui/chunked_renderer.h"
#include "app/gui/picking.h"
#include "app/gui/scene_params.h"
#include "app/gui/vtk_export.h"
#include "app/lib/build_info.h"
#include "app/lib/config.h"
#include "app/lib/output.h"
#include "render/gl.h"

namespace fragsim {
namespace {

// ---------------------------------------------------------------------------------------------
// Helpers

constexpr float kLeftWidth = 350, kRightWidth = 430;
constexpr size_t kHistoryLimit = 40000;  // samples kept per series (older ones thinned)
constexpr int kBootstrap = 200;          // as `fragsim run`
// Time a UI frame spends drawing its slice of the solid's picture: the UI's own drawing takes
// ~10-15 ms with llvmpipe at 1600 x 900, so frames stay under 33 ms (30 fps).
constexpr double kSliceSeconds = 0.007;
// Above this many polygons the picture is drawn without multisampling (llvmpipe's resolve of a
// 4x target costs a frame's budget; polygons are then only a few pixels wide anyway).
constexpr int kMultisampleLimit = 4000;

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
  sim.nice = options.sim_nice;  // under load the UI (the app's responsiveness) wins over the simulation
  controller_ = std::make_unique<SimController>(sim);
  builder_ = std::make_unique<FrameBuilder>();
  chunks_ = std::make_unique<ChunkedRenderer>();
  status_ = controller_->status();
  steps_per_frame_ = sim.steps_per_frame;
  paced_ = sim.paced;
  samples_ = options.samples;
  follow_ = options.follow;
  output_dir_ = options.out_dir;
  scene_names_ = list_scenes(scenes_dir());
  draw_.background = Rgba{255, 255, 255, 255};
  if (!options.mode.empty()) parse_colour_mode(options.mode, &draw_.mode);  // checked by main()
  post(std::string("OpenGL: ") + gl_description(), false);
  load_scene(options.config, options.sets);
}

GuiApp::~GuiApp() {
  if (blit_fbo_) glDeleteFramebuffers(1, &blit_fbo_);
  shown_.reset();
  chunks_.reset();  // GL objects go before the context
  if (analysis_job_.valid()) analysis_job_.wait();
  try {
    recorder_.stop();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fragsim-gui: %s\n", e.what());
  }
}

std::string GuiApp::default_mode_for(const Config& def) const {
  return def.scene.physics.breaking_enabled ? "ratio" : "strain";
}

void GuiApp::load_scene(const std::string& name_or_path, const std::vector<std::string>& sets) {
  const std::string path = resolve_scene_path(name_or_path);
  try {
    const Config config = load_config(path, sets);
    pending_ = config;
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
                  estimate_polygons(pending_.scene.lattice));
    post(text, false);
  } catch (const std::exception& e) {
    if (name_or_path.find('/') != std::string::npos || name_or_path.find(".toml") != std::string::npos)
      open_path_ = name_or_path;  // there to correct
    post(e.what(), true);
    if (options_.exit) {  // automation: nothing to wait for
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

void GuiApp::shortcut(Shortcut key) {
  // Not while typing in a field (ImGui's flag from the last frame).
  if (ImGui::GetIO().WantTextInput || status_->generation == 0) return;
  switch (key) {
    case Shortcut::kRunPause:
      if (status_->running)
        controller_->pause();
      else
        controller_->run();
      break;
    case Shortcut::kStep:
      controller_->step(1);
      break;
    case Shortcut::kFit:
      if (snapshot_) camera_.fit_initial(*snapshot_);
      break;
  }
}

void GuiApp::frame(int width, int height) {
  const double now = now_seconds();
  frame_work_start_ = now;
  if (last_frame_start_ > 0) {
    const float ms = static_cast<float>((now - last_frame_start_) * 1e3);
    if (frame_ms_.size() < 120)
      frame_ms_.push_back(ms);
    else
      frame_ms_[frame_ms_next_] = ms;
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

// What the simulation published since the last frame, and the UI's answers to it, in order.
void GuiApp::read_simulation() {
  status_ = controller_->status();
  snapshot_ = controller_->latest();
  take_samples();
  if (status_->error_serial != seen_error_serial_) on_simulation_error();
  if (status_->generation != generation_ && snapshot_) on_new_world();
  if (status_->finished && !was_finished_ && status_->generation == generation_) on_run_finished();
  was_finished_ = status_->finished;
  poll_analysis();
}

// The new series samples into the live plots' history (cleared when a new world's come).
void GuiApp::take_samples() {
  for (const SeriesSample& s : controller_->take_samples()) {
    if (s.generation != history_.generation) {
      history_.clear();
      history_.generation = s.generation;
    }
    history_.add(s);
  }
}

// A new error of the simulation thread: the message (and modal); automation quits with status 2.
void GuiApp::on_simulation_error() {
  seen_error_serial_ = status_->error_serial;
  post(status_->error, true);
  if (options_.exit && !automation_done_) {  // automation: the run it waits for will not come
    exit_code_ = 2;
    exit_requested_ = true;
  }
}

// A new world: the old ids mean nothing in it; the camera fits it if its outline differs.
void GuiApp::on_new_world() {
  const bool first = generation_ == 0;
  generation_ = status_->generation;
  selected_polygon_ = selected_beam_ = -1;
  report_.reset();
  was_finished_ = false;
  // The camera stays where it was unless the new solid has another outline.
  const ViewRect before = shown_ ? model_bounds(*shown_->request.snapshot->model, 0) : ViewRect{};
  const ViewRect after = model_bounds(*snapshot_->model, 0);
  const double tolerance = 0.02 * std::max(after.x1 - after.x0, after.y1 - after.y0);
  if (first || camera_.empty() || std::abs(before.x0 - after.x0) > tolerance ||
      std::abs(before.x1 - after.x1) > tolerance || std::abs(before.y0 - after.y0) > tolerance ||
      std::abs(before.y1 - after.y1) > tolerance)
    camera_.fit_initial(*snapshot_);
  char text[200];
  std::snprintf(text, sizeof text, "world %llu: %d polygons, %d beams, omega*dt <= %.3g, %d thread%s",
                static_cast<unsigned long long>(generation_), status_->polygons, status_->beams,
                status_->stability.upper_omega_dt(), status_->threads, status_->threads == 1 ? "" : "s");
  post(text, false);
}

// The run has just stopped: say why, and compute F(m).
void GuiApp::on_run_finished() {
  post("run finished: " +
           (status_->stop_reason == "quiet_steps"
                ? std::string("no beam broke for ") +
                      std::to_string(quiet_steps_for(status_->scene->run, status_->scene->scene.physics.dt)) +
                      " steps (the stop rule)"
                : status_->stop_reason),
       false);
  start_analysis();
}

// F(m) computed on its thread: taken up (its plot's points made) if it is of the current world.
void GuiApp::poll_analysis() {
  if (!(analysing_ && analysis_job_.valid() &&
        analysis_job_.wait_for(std::chrono::seconds(0)) == std::future_status::ready))
    return;
  analysing_ = false;
  try {
    FragmentReport report = analysis_job_.get();
    if (report_generation_ != generation_) return;  // of a world that is gone
    set_mass_plot(report);
    report_ = std::move(report);
    select_mass_tab_ = true;
  } catch (const std::exception& e) {
    post(std::string("fragment analysis failed: ") + e.what(), true);
  }
}

namespace {

// The non-empty bins of a histogram as points of a log-log plot: geometric bin centre (g) and
// density (1/g).
void histogram_points(const std::vector<HistogramBin>& bins, std::vector<double>* mass, std::vector<double>* density) {
  mass->clear(), density->clear();
  for (const HistogramBin& b : bins)
    if (b.count > 0) mass->push_back(std::sqrt(b.low * b.high)), density->push_back(b.density);
}

}  // namespace

// The F(m) tab's points: the two histograms and, with a valid fit, 25 points of the power law.
void GuiApp::set_mass_plot(const FragmentReport& report) {
  const FragmentAnalysis& a = report.analysis;
  histogram_points(a.histogram_multi, &plot_mass_, &plot_density_multi_);
  histogram_points(a.histogram_all, &plot_mass_all_, &plot_density_all_);
  fit_mass_.clear(), fit_density_.clear();
  const int multi = a.fragments - a.singles;
  if (!a.mle.valid || multi <= 0) return;
  // The fitted density of the tail, on F's normalisation: tail_share (beta-1)/xmin (m/xmin)^-beta.
  const double amplitude = tail_share(a.mle.tail, a.fragments) * (a.mle.beta - 1) / a.mle.xmin;
  double largest = a.mle.xmin;
  for (size_t k = 0; k < report.masses.size(); ++k)
    if (report.polygons[k] > 1) largest = std::max(largest, report.masses[k]);
  for (int k = 0; k <= 24; ++k) {
    const double m = a.mle.xmin * std::pow(largest / a.mle.xmin, k / 24.0);
    fit_mass_.push_back(m);
    fit_density_.push_back(amplitude * std::pow(m / a.mle.xmin, -a.mle.beta));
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
// The solid's view

// The solid's view, a borderless window between the panels: the picture's steps (request, draw a
// slice, place), the mouse on it (zoom, pan, pick), the selection, and a notice while there is
// no picture.
void GuiApp::view_window(float x, float y, float width, float height) {
  ImGui::SetNextWindowPos(ImVec2(x, y));
  ImGui::SetNextWindowSize(ImVec2(width, height));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0);
  ImGui::Begin("##view", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoScrollWithMouse |
                   ImGuiWindowFlags_NoBackground);
  const int w = std::max(16, static_cast<int>(width)), h = std::max(16, static_cast<int>(height));
  view_width_ = w;
  view_height_ = h;
  const double now = now_seconds();
  if (snapshot_) request_picture(w, h);
  const std::string error = builder_->take_error();
  if (!error.empty()) {
    post(error, true);
    have_request_ = false;  // ask afresh next frame
  }
  advance_picture(now);

  const ImVec2 origin = ImGui::GetCursorScreenPos();
  view_origin_[0] = origin.x;
  view_origin_[1] = origin.y;
  if (shown_) place_picture(origin, w, h);
  view_mouse(origin, w, h);
  if (shown_) {
    ImDrawList* list = ImGui::GetWindowDrawList();
    list->PushClipRect(origin, ImVec2(origin.x + w, origin.y + h), true);
    draw_selection(*shown_->request.snapshot, camera_view_, view_origin_);
    list->PopClipRect();
  }
  if (status_->building || !shown_) view_notice(origin, w, h);
  ImGui::End();
  ImGui::PopStyleVar(2);
}

namespace {

// Whether two requests make the same picture but for the snapshot: colouring, scales, overlays,
// the view's rectangle, the size.
bool same_look(const ViewRequest& a, const ViewRequest& b) {
  const DrawOptions& o = a.options;
  return o.mode == b.options.mode && o.strain_scale == b.options.strain_scale &&
         o.speed_scale == b.options.speed_scale && o.show_time == b.options.show_time &&
         o.show_colour_bar == b.options.show_colour_bar && o.show_scale_bar == b.options.show_scale_bar &&
         o.view.x0 == b.options.view.x0 && o.view.y0 == b.options.view.y0 && o.view.x1 == b.options.view.x1 &&
         o.view.y1 == b.options.view.y1 && a.width == b.width && a.height == b.height;
}

}  // namespace

// Asks for the picture of now, w x h px: the builder thread makes its triangles, then chunks_
// draws them a slice per UI frame. A new camera, colouring or size restarts a picture in
// progress; a new snapshot waits for it to finish.
void GuiApp::request_picture(int w, int h) {
  if (camera_.empty()) camera_.fit_initial(*snapshot_);
  if (follow_ && (!have_request_ || last_request_.snapshot != snapshot_)) camera_.fit_current(*snapshot_);
  ViewRequest r;
  r.snapshot = snapshot_;
  r.options = draw_;
  r.options.view = camera_.rect();
  r.width = w;
  r.height = h;
  const bool look_unchanged = have_request_ && same_look(last_request_, r) && last_samples_ == samples_;
  r.urgent = !look_unchanged && !follow_;
  // A new look goes at once; a new snapshot only when the builder has nothing in hand (its last
  // frame built and taken up for drawing), so it never builds frames that would be dropped.
  const std::shared_ptr<const BuiltFrame> built = builder_->latest();
  const bool builder_idle =
      !have_request_ || (built && built->request.id == last_request_.id && built == started_frame_);
  if (!look_unchanged || (last_request_.snapshot != snapshot_ && builder_idle)) {
    r.id = ++requests_;
    builder_->request(r);
    last_request_ = r;
    last_samples_ = samples_;
    have_request_ = true;
  }
}

// Draws this frame's slice of the picture in progress (starting the newest built frame when
// chunks_ is free, or at once if it is urgent); a finished picture becomes shown_.
void GuiApp::advance_picture(double now) {
  view_drew_new_step_ = false;
  try {
    std::shared_ptr<const BuiltFrame> built = builder_->latest();
    if (built && built != started_frame_ && (!chunks_->busy() || built->request.urgent)) {
      const bool small = built->request.snapshot->model->polygon_count <= kMultisampleLimit;
      chunks_->begin(built, small ? samples_ : 0);
      started_frame_ = built;
    }
    bool done = false;
    if (chunks_->busy()) {
      done = chunks_->advance(static_cast<size_t>(slice_budget_));
      // The next slice's size: about kSliceSeconds of rasterising, whatever the triangles' sizes.
      if (chunks_->last_vertices() > 0) {
        const double per_vertex = chunks_->last_seconds() / chunks_->last_vertices();
        slice_budget_ = std::clamp(0.5 * slice_budget_ + 0.5 * kSliceSeconds / std::max(per_vertex, 1e-9), 3000.0, 3e6);
      }
    }
    if (done) {
      shown_ = chunks_->front();
      view_stamps_.push_back(now);
      ++view_pictures_;
      const Snapshot* s = shown_->request.snapshot.get();
      if (s != last_shown_snapshot_ || s->step != last_shown_step_) {
        view_drew_new_step_ = true;
        last_shown_snapshot_ = s;
        last_shown_step_ = s->step;
      }
    }
  } catch (const std::exception& e) {
    post(std::string("drawing the view failed: ") + e.what(), true);
  }
}

// Where shown_ goes on screen (picture_) for the camera now, the view at `origin`, w x h px.
void GuiApp::place_picture(const ImVec2& origin, int w, int h) {
  // The picture was drawn for shown_->view; the camera may have moved since: place it so that
  // every world point lands where the camera puts it now (frame pixel p -> o + r (p - o_f)).
  const FrameGeometry& g = shown_->geometry;
  camera_view_ = camera_.transform(*shown_->request.snapshot, draw_, w, h);
  const double ratio = camera_view_.scale / g.view.scale;
  const ImVec2 p0(static_cast<float>(origin.x + camera_view_.origin_x - ratio * g.view.origin_x),
                  static_cast<float>(origin.y + camera_view_.origin_y - ratio * g.view.origin_y));
  const ImVec2 p1(static_cast<float>(p0.x + ratio * g.width), static_cast<float>(p0.y + ratio * g.height));
  // draw_background() copies it there before ImGui draws (a blit costs a software rasteriser
  // far less than a textured quad).
  picture_[0] = p0.x, picture_[1] = p0.y, picture_[2] = p1.x, picture_[3] = p1.y;
}

// The mouse on the view (an invisible button over it): the cursor in cm for the status bar; with
// a picture, the wheel zooms about the cursor, a drag pans, a double click fits the solid, a
// click picks.
void GuiApp::view_mouse(const ImVec2& origin, int w, int h) {
  ImGui::InvisibleButton(
      "solid", ImVec2(static_cast<float>(w), static_cast<float>(h)),
      ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
  const ImGuiIO& io = ImGui::GetIO();
  const bool hovered = ImGui::IsItemHovered();
  const double px = io.MousePos.x - origin.x, py = io.MousePos.y - origin.y;
  mouse_in_view_ = hovered && shown_ != nullptr;
  if (mouse_in_view_) {
    const Vec2 p = frame_to_world(camera_view_, px, py);
    mouse_world_[0] = p.x();
    mouse_world_[1] = p.y();
  }
  if (!shown_) return;
  if (hovered && io.MouseWheel != 0) {
    camera_.zoom(camera_view_, px, py, std::pow(1.25, io.MouseWheel));
    follow_ = false;
  }
  // A press that moves more than 3 px from where it went down is a drag (pan, any button);
  // a left press released before that is a click (pick).
  if (ImGui::IsItemActivated()) dragging_ = false;
  if (ImGui::IsItemActive() && !ImGui::IsItemActivated()) {
    for (int button = 0; button < 3; ++button) dragging_ = dragging_ || ImGui::IsMouseDragging(button, 3.0f);
    if (dragging_ && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
      camera_.pan(camera_view_, io.MouseDelta.x, io.MouseDelta.y);
      follow_ = false;
    }
  }
  if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && snapshot_) camera_.fit_initial(*snapshot_);
  if (ImGui::IsItemDeactivated() && !dragging_ && ImGui::IsMouseReleased(ImGuiMouseButton_Left)) pick(px, py);
}

// Selects what is under view pixel (px, py), in world coordinates against the snapshot on screen.
// Beams are drawn (and picked) in the ratio and plain modes; the middle of a beam wins over the
// polygon under it.
void GuiApp::pick(double px, double py) {
  const Snapshot& s = *shown_->request.snapshot;
  const Vec2 p = frame_to_world(camera_view_, px, py);
  int beam = -1;
  if (draw_.mode == ColourMode::kRatio || draw_.mode == ColourMode::kPlain)
    beam = pick_beam(s, p, 3.0 / camera_view_.scale, 0.2);
  if (beam >= 0) {
    selected_beam_ = beam;
    selected_polygon_ = -1;
  } else {
    selected_polygon_ = pick_polygon(s, p);
    selected_beam_ = -1;
  }
}

// A notice in the middle of the view while there is no picture (or the solid is being built).
void GuiApp::view_notice(const ImVec2& origin, int w, int h) {
  const char* text = status_->building || (status_->generation == 0 && have_pending_) ? "building the solid..."
                     : !have_pending_                                                 ? "no scene: pick one on the left"
                                                                                      : "drawing...";
  const ImVec2 size = ImGui::CalcTextSize(text);
  const ImVec2 at(origin.x + 0.5f * (w - size.x), origin.y + 0.5f * (h - size.y));
  ImDrawList* list = ImGui::GetWindowDrawList();
  list->AddRectFilled(ImVec2(at.x - 12, at.y - 8), ImVec2(at.x + size.x + 12, at.y + size.y + 8),
                      IM_COL32(30, 30, 36, 220), 6);
  list->AddText(at, IM_COL32(255, 255, 255, 255), text);
}

void GuiApp::draw_selection(const Snapshot& s, const ViewTransform& t, const float origin[2]) {
  const Model& m = *s.model;
  ImDrawList* list = ImGui::GetWindowDrawList();
  const auto screen = [&](const Vec2& p) { return ImVec2(origin[0] + t.x(p.x()), origin[1] + t.y(p.y())); };
  if (selected_polygon_ >= 0 && selected_polygon_ < m.polygon_count) {
    std::vector<Vec2> outline;
    snapshot_polygon(s, selected_polygon_, &outline);
    std::vector<ImVec2> points;
    for (const Vec2& p : outline) points.push_back(screen(p));
    list->AddPolyline(points.data(), static_cast<int>(points.size()), IM_COL32(255, 255, 255, 255), ImDrawFlags_Closed,
                      5.0f);
    list->AddPolyline(points.data(), static_cast<int>(points.size()), IM_COL32(0, 140, 255, 255), ImDrawFlags_Closed,
                      2.5f);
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

void GuiApp::draw_background(int width, int height) {
  // The view's area of the default framebuffer (GL rows bottom up): the picture, white around
  // it while the camera has moved away from where it was drawn. Panels cover the rest.
  const int x0 = static_cast<int>(view_origin_[0]), x1 = x0 + view_width_;
  const int y1 = height - static_cast<int>(view_origin_[1]), y0 = y1 - view_height_;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width, height);
  const int px0 = static_cast<int>(std::lround(picture_[0])), px1 = static_cast<int>(std::lround(picture_[2]));
  const int py0 = height - static_cast<int>(std::lround(picture_[3]));
  const int py1 = height - static_cast<int>(std::lround(picture_[1]));
  // Clipped to the view only while the camera has moved off the picture (unclipped and 1:1, the
  // blit is a plain copy).
  const bool exact = shown_ && px0 == x0 && py0 == y0 && px1 == x1 && py1 == y1;
  if (!exact) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(x0, y0, x1 - x0, y1 - y0);
  }
  if (!shown_ || px0 > x0 || px1 < x1 || py0 > y0 || py1 < y1) {
    const Rgba b = draw_.background;
    glClearColor(b.r / 255.0f, b.g / 255.0f, b.b / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  if (shown_) {
    if (!blit_fbo_) glGenFramebuffers(1, &blit_fbo_);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, blit_fbo_);
    ViewTarget& front = chunks_->front_target();
    glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, front.texture(), 0);
    const bool same_size = px1 - px0 == front.width() && py1 - py0 == front.height();
    glBlitFramebuffer(0, 0, front.width(), front.height(), px0, py0, px1, py1, GL_COLOR_BUFFER_BIT,
                      same_size ? GL_NEAREST : GL_LINEAR);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  }
  glDisable(GL_SCISSOR_TEST);
}

// ---------------------------------------------------------------------------------------------
// Output

PngText GuiApp::png_text() const {
  PngText text = {{"Software", build_identity("fragsim-gui")}};
  if (shown_) {
    text.push_back({"time_s", format_exact(shown_->request.snapshot->time)});
    text.push_back({"step", std::to_string(shown_->request.snapshot->step)});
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
    std::snprintf(name, sizeof name, "screenshot-%s-step%lld.png",
                  status_->scene ? status_->scene->name.c_str() : "none",
                  static_cast<long long>(shown_ ? shown_->request.snapshot->step : 0));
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

void GuiApp::export_vtk() {
  if (!snapshot_ || !status_->scene) return;
  try {
    const std::string dir = export_snapshot_vtk(*snapshot_, *status_->scene, output_dir_, vtk_compress_);
    post("VTK: " + dir + "/fragsim.pvd (step " + std::to_string(snapshot_->step) + ")", false);
  } catch (const std::exception& e) {
    post(std::string("cannot export VTK: ") + e.what(), true);
    if (automation_done_) exit_code_ = 1;
  }
}

void GuiApp::after_render(int width, int height) {
  if (screenshot_requested_) {
    screenshot_requested_ = false;
    take_screenshot_now(width, height);
    if (automation_done_ && (timed_out_ || (options_.exit && (options_.measure_seconds <= 0 || measure_done_))))
      exit_requested_ = true;
  }
  if (recorder_.recording() && view_drew_new_step_ && shown_) {
    try {
      const Snapshot& s = *shown_->request.snapshot;
      recorder_.add(record_view_only_ ? read_view_pixels(chunks_->front_target()) : read_window_pixels(width, height),
                    png_text(), s.step, s.time);
    } catch (const std::exception& e) {
      post(std::string("recording stopped: ") + e.what(), true);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Automation (the smoke test) and frame-rate measurement

// The command line's automation, a step a frame: the timeout; once the world is built, the
// selection, recording and run the options ask for; then, once the run has reached its step and
// the view shows it (and F(m) is done, and the layout has settled), the screenshot or the exit.
void GuiApp::automation() {
  const double now = now_seconds();
  if (check_timeout(now)) return;
  if (timed_out_) {
    exit_requested_ = !screenshot_requested_;
    return;
  }
  const SimStatus& st = *status_;
  if (!automation_started_ && st.generation > 0) {
    start_automation(st);
    return;
  }
  if (!automation_started_ || automation_done_) return;
  const bool wants_end = !options_.screenshot.empty() || options_.exit;
  if (!wants_end || options_.measure_seconds > 0) {
    // Measuring: done when the measurement is.
    if (measure_done_) finish_automation();
    return;
  }
  const bool reached = options_.run_steps < 0 || st.step >= options_.run_steps || st.finished;
  if (!reached || st.running || st.building || !view_shows_latest()) return;
  if (options_.analyse && !report_) {
    if (!analysing_) start_analysis();
    return;
  }
  // A few more frames so that the panels' layout (auto-sized on the first frames) has settled.
  if (++settle_frames_ == 1) settle_start_ = now;
  if (settle_frames_ < 4 || now - settle_start_ < options_.settle) return;
  finish_automation();
}

// --timeout passed this frame: status 3, and the screenshot of what the window shows (for the
// log) or the exit. Returns whether it fired.
bool GuiApp::check_timeout(double now) {
  if (!(options_.timeout > 0 && now - started_ > options_.timeout && !exit_requested_ && !timed_out_)) return false;
  std::fprintf(stderr, "fragsim-gui: --timeout %.0f s reached before the automation finished\n", options_.timeout);
  exit_code_ = 3;
  timed_out_ = true;
  if (!options_.screenshot.empty()) {  // what the window showed then, for the log
    automation_done_ = true;
    screenshot_requested_ = true;
  } else {
    exit_requested_ = true;
  }
  return true;
}

// The world is built: select what --select-* name, start --record, and run (--run-steps, --run).
void GuiApp::start_automation(const SimStatus& st) {
  automation_started_ = true;
  if (!select_from_options(st)) return;
  if (!options_.record.empty()) {
    record_view_only_ = options_.record_view;
    try {
      recorder_.start(options_.record);
    } catch (const std::exception& e) {
      post(std::string("cannot record: ") + e.what(), true);
      exit_code_ = 1;
    }
  }
  if (options_.run_steps >= 0) {
    paced_ = false;
    controller_->set_paced(false);
    controller_->run_until(options_.run_steps);
  } else if (options_.run) {
    controller_->run();
  }
}

// Selects --select-polygon or --select-beam. An id past the solid's is a parameter error, not an
// empty inspector: said, and with --exit the app quits with status 2 (returns false then).
bool GuiApp::select_from_options(const SimStatus& st) {
  if (options_.select_polygon >= st.polygons || options_.select_beam >= st.beams) {
    const bool polygon = options_.select_polygon >= st.polygons;
    post(std::string(polygon ? "--select-polygon " : "--select-beam ") +
             std::to_string(polygon ? options_.select_polygon : options_.select_beam) + ": the solid has " +
             std::to_string(polygon ? st.polygons : st.beams) + (polygon ? " polygons" : " beams") + " (ids from 0)",
         true);
    if (options_.exit) {  // automation: nothing to wait for
      exit_code_ = 2;
      exit_requested_ = true;
      return false;
    }
    return true;
  }
  if (options_.select_polygon >= 0) selected_polygon_ = options_.select_polygon;
  if (options_.select_beam >= 0) selected_beam_ = options_.select_beam, selected_polygon_ = -1;
  return true;
}

// Whether the picture on screen is of the newest snapshot, at the current step, with the last
// requested size, view and colouring.
bool GuiApp::view_shows_latest() const {
  return snapshot_ && shown_ && shown_->request.snapshot == snapshot_ && snapshot_->step == status_->step &&
         have_request_ && shown_->request.width == last_request_.width &&
         shown_->request.height == last_request_.height &&
         shown_->request.options.view.x0 == last_request_.options.view.x0 &&
         shown_->request.options.view.x1 == last_request_.options.view.x1 &&
         shown_->request.options.mode == last_request_.options.mode;
}

// The automation is done: the screenshot (after_render() then quits with --exit), or the exit.
void GuiApp::finish_automation() {
  automation_done_ = true;
  if (options_.export_vtk) export_vtk();
  if (!options_.screenshot.empty())
    screenshot_requested_ = true;
  else if (options_.exit)
    exit_requested_ = true;
}

void GuiApp::measure_frame_rate() {
  if (options_.measure_seconds <= 0 || measure_done_) return;
  const double now = now_seconds();
  const SimStatus& st = *status_;
  if (!measuring_) {
    // With --run, measure the running simulation; without, the idle UI.
    if (st.generation == 0 || (options_.run && (!st.running || st.step == 0))) return;
    measuring_ = true;
    measure_warmup_until_ = now + 1.0;  // the first second after the start is not counted
    return;
  }
  if (now < measure_warmup_until_) {
    measure_start_ = now;
    measure_view_draws_ = static_cast<long>(view_pictures_);
    measure_step_start_ = st.step;
    return;
  }
  if (!frame_ms_.empty())  // this frame's time, the newest in the ring
    measured_frame_s_.push_back(frame_ms_[(frame_ms_next_ + frame_ms_.size() - 1) % frame_ms_.size()] / 1e3);
  if (now - measure_start_ < options_.measure_seconds && (st.running || !options_.run)) return;
  measure_done_ = true;
  const double span = now - measure_start_;
  std::vector<double> sorted = measured_frame_s_;
  std::sort(sorted.begin(), sorted.end());
  const double p95 =
      sorted.empty() ? 0 : sorted[std::min(sorted.size() - 1, static_cast<size_t>(0.95 * sorted.size()))];
  const double worst = sorted.empty() ? 0 : sorted.back();
  std::printf(
      "fragsim-gui frame rate: %d polygons, %zu frames in %.1f s: %.1f UI fps (95 %% of frames under %.1f ms, "
      "worst %.1f ms); %ld view pictures (%.1f/s, %.1f ms to build each); simulation %.0f steps/s (%lld steps)%s; %s\n",
      st.polygons, measured_frame_s_.size(), span, span > 0 ? measured_frame_s_.size() / span : 0.0, p95 * 1e3,
      worst * 1e3, static_cast<long>(view_pictures_) - measure_view_draws_,
      span > 0 ? (static_cast<long>(view_pictures_) - measure_view_draws_) / span : 0.0,
      shown_ ? shown_->build_seconds * 1e3 : 0.0, span > 0 ? (st.step - measure_step_start_) / span : 0.0,
      static_cast<long long>(st.step - measure_step_start_),
      st.running || !options_.run ? "" : " (the run ended early)", gl_description().c_str());
  std::fflush(stdout);
}

}  // namespace fragsim
