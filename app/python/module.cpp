// SPDX-License-Identifier: GPL-3.0-or-later
// The Python module `fragsim` (docs/python.md): configs, worlds stepped from Python with their
// state as numpy arrays, whole runs, the power-law fit and offscreen frames. Everything is a call
// into the libraries the CLI links (fragsim_app, fragsim_frames); nothing is computed here.
//
// Sections: helpers | Config | World | functions (run, fit_power_law, analyse_fragments, render,
// read_png, keys) | the module.
//
// Threads and the GIL: World construction, World.step/run, fragsim.run and fragsim.render
// release the GIL while they work. Each World has a mutex held while it steps and while an
// accessor copies its state; a thread that waits for it releases the GIL first, so a Python
// thread stepping a World never blocks the others. World.time and World.steps are atomics,
// readable while another thread steps. Ctrl-C is checked about every 0.1 s on the main thread.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "app/frames/frame_sequence.h"
#include "app/lib/build_info.h"
#include "app/lib/config.h"
#include "app/lib/run.h"
#include "app/lib/run_outputs.h"
#include "app/lib/run_rules.h"
#include "app/lib/statistics.h"
#include "render/offscreen_renderer.h"
#include "render/png_io.h"
#include "sim/fragments.h"
#include "sim/scene.h"
#include "sim/snapshot.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace fragsim {
namespace {

using Clock = std::chrono::steady_clock;

// ---------------------------------------------------------------------------------- helpers

std::thread::id g_main_thread;  // the thread that imported the module: where Ctrl-C arrives

// Polls for Ctrl-C (KeyboardInterrupt) from code running without the GIL, at most every 0.1 s
// and only on the main thread. Returns the pending Python error, if one was raised.
class InterruptPoll {
 public:
  InterruptPoll() : active_(std::this_thread::get_id() == g_main_thread), last_(Clock::now()) {}
  bool poll() {
    if (!active_ || error_) return static_cast<bool>(error_);
    const auto now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(100)) return false;
    last_ = now;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) error_.emplace();  // fetches the error
    return static_cast<bool>(error_);
  }
  // Raises the pending error (call with the GIL held).
  void rethrow() {
    if (error_) throw *error_;
  }

 private:
  bool active_;
  Clock::time_point last_;
  std::optional<py::error_already_set> error_;
};

std::string path_text(const py::object& path) {
  return py::module_::import("os").attr("fspath")(path).cast<std::string>();
}

py::object to_python(const ConfigValue& v) {
  if (auto b = std::get_if<bool>(&v)) return py::bool_(*b);
  if (auto i = std::get_if<int64_t>(&v)) return py::int_(*i);
  if (auto d = std::get_if<double>(&v)) return py::float_(*d);
  return py::str(std::get<std::string>(v));
}

// Overrides in --set syntax from a dict {"key": value} or a list of "key=value" strings.
// Values as a user types them after --set: true/false, integers, floats (repr: 1e-06, inf),
// strings as they are.
std::vector<std::string> set_strings(const py::object& set) {
  std::vector<std::string> out;
  if (set.is_none()) return out;
  if (py::isinstance<py::dict>(set)) {
    const py::object numpy_bool = py::module_::import("numpy").attr("bool_");
    for (const auto& [key, value] : set.cast<py::dict>()) {
      const std::string name = py::str(key);
      std::string text;
      if (py::isinstance<py::bool_>(value) || py::isinstance(value, numpy_bool))
        text = py::bool_(py::reinterpret_borrow<py::object>(value)) ? "true" : "false";
      else if (PyIndex_Check(value.ptr()))
        text = py::str(py::int_(py::reinterpret_borrow<py::object>(value)));
      else if (PyFloat_Check(value.ptr()) || py::hasattr(value, "__float__"))
        text = py::repr(py::float_(py::reinterpret_borrow<py::object>(value)));
      else if (py::isinstance<py::str>(value))
        text = value.cast<std::string>();
      else
        throw py::type_error("set: the value of '" + name + "' must be a bool, int, float or str, not " +
                             std::string(py::str(value.get_type().attr("__name__"))));
      out.push_back(name + "=" + text);
    }
    return out;
  }
  if (py::isinstance<py::str>(set))
    throw py::type_error("set: expected a dict {key: value} or a list of \"key=value\"");
  for (const auto& item : set) out.push_back(py::cast<std::string>(item));
  return out;
}

// A new array of the given shape holding a copy of `count` values.
template <class T>
py::array_t<T> copy_array(const T* data, std::vector<py::ssize_t> shape) {
  py::array_t<T> a(shape);
  if (a.size() > 0) std::memcpy(a.mutable_data(), data, sizeof(T) * static_cast<size_t>(a.size()));
  return a;
}
template <class T>
py::array_t<T> copy_vector(const std::vector<T>& v) {
  return copy_array(v.data(), {static_cast<py::ssize_t>(v.size())});
}

py::array read_only(py::array a) {
  a.attr("setflags")("write"_a = false);
  return a;
}

// A read-only view of a constant model array, keeping the model alive.
template <class T>
py::array model_view(const std::shared_ptr<const Model>& model, const std::vector<T>& v) {
  auto* keep = new std::shared_ptr<const Model>(model);
  py::capsule base(keep, [](void* p) { delete static_cast<std::shared_ptr<const Model>*>(p); });
  return read_only(
      py::array_t<T>({static_cast<py::ssize_t>(v.size())}, {static_cast<py::ssize_t>(sizeof(T))}, v.data(), base));
}

// An (n, 2) array of Vec2s (copied).
py::array_t<double> vec2_array(const std::vector<Vec2>& v) {
  py::array_t<double> a({static_cast<py::ssize_t>(v.size()), py::ssize_t{2}});
  auto m = a.mutable_unchecked<2>();
  for (size_t k = 0; k < v.size(); ++k) m(k, 0) = v[k].x(), m(k, 1) = v[k].y();
  return a;
}

py::object json_to_python(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

// ----------------------------------------------------------------------------------- Config

// A loaded config and how it was made, so that with_set can redo it with more overrides.
struct ModuleConfig {
  Config config;
  std::string text;               // the TOML it was parsed from
  std::string path;               // its file, or the name given to from_toml
  std::vector<std::string> sets;  // the overrides applied, in order

  static ModuleConfig load(const py::object& scene_or_path, const py::object& set) {
    ModuleConfig c;
    c.path = resolve_scene_path(path_text(scene_or_path));
    c.sets = set_strings(set);
    c.config = load_config(c.path, c.sets);
    std::ifstream in(c.path, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    c.text = buffer.str();
    return c;
  }
  static ModuleConfig from_toml(const std::string& text, const py::object& set, const std::string& name) {
    ModuleConfig c;
    c.path = name;
    c.text = text;
    c.sets = set_strings(set);
    c.config = parse_config(c.text, c.path, c.sets);
    return c;
  }
  ModuleConfig with_set(const py::object& set) const {
    ModuleConfig c = *this;
    for (std::string& s : set_strings(set)) c.sets.push_back(std::move(s));
    c.config = parse_config(c.text, c.path, c.sets);
    return c;
  }
  ConfigValue value(const std::string& key) const { return config_value(config, key); }
};

std::vector<std::string> key_names() {
  std::vector<std::string> names;
  for (const KeyDoc& k : config_keys()) names.push_back(k.name);
  return names;
}

// ------------------------------------------------------------------------------------ World

class ModuleWorld {
 public:
  ModuleWorld(const ModuleConfig& config, int threads, bool allow_unstable_dt) : config_(config) {
    {
      py::gil_scoped_release release;
      scene_ = build_scene(config_.config.scene, threads);
    }
    if (!allow_unstable_dt) check_stability(*scene_.world, config_.config.source);
    // The run rules: `fragsim run`'s stop rule and blow-up guard.
    stop_rule_.emplace(config_.config.run, config_.config.scene);
    series_every_ = config_.config.run.series_every;
    energy_limit_ = blow_up_energy_limit(scene_, config_.config.scene.kind == SceneKind::kUniaxial);
    const Model& m = model();
    std::vector<int> ends(2 * static_cast<size_t>(m.beam_count));
    for (int b = 0; b < m.beam_count; ++b) ends[2 * b] = m.beam_i[b], ends[2 * b + 1] = m.beam_j[b];
    beam_ends_ = read_only(copy_array(ends.data(), {m.beam_count, 2}));
    initial_positions_ = read_only(vec2_array(m.initial_position));
  }

  // Steps n times (until_stop: until the stop rule or run.t_max instead).
  void advance(int64_t n, bool until_stop) {
    if (n < 0) throw py::value_error("step: n = " + std::to_string(n) + " must be >= 0");
    auto lock = lock_world();
    check_alive();
    if (until_stop && !stop_reason_.empty()) return;
    InterruptPoll interrupt;
    {
      py::gil_scoped_release release;
      for (int64_t k = 0; until_stop || k < n; ++k) {
        scene_.world->step();
        if (!after_step()) break;
        if (until_stop && !stop_reason_.empty()) break;
        if (interrupt.poll()) break;
      }
    }
    interrupt.rethrow();
    check_alive();
  }

  // Holds the world's mutex; waits for it without the GIL.
  std::unique_lock<std::mutex> lock_world() const {
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) {
      py::gil_scoped_release release;
      lock.lock();
    }
    return lock;
  }
  // A world that blew up answers every call with BlowUpError naming the step.
  void check_alive() const {
    if (!failure_.empty()) throw BlowUpError(failure_);
  }
  // The world's state, locked and checked: what every accessor of the state goes through.
  template <class F>
  auto read(F f) const {
    auto lock = lock_world();
    check_alive();
    return f(*scene_.world);
  }

  const World& world() const { return *scene_.world; }
  const Model& model() const { return scene_.world->model(); }
  const ModuleConfig& config() const { return config_; }
  const Scene& scene() const { return scene_; }
  int64_t steps() const { return steps_.load(); }
  double time() const { return time_.load(); }
  int64_t max_steps() const { return stop_rule_->max_steps(); }
  py::object stop_reason() const {
    auto lock = lock_world();
    return stop_reason_.empty() ? py::none() : py::object(py::str(stop_reason_));
  }
  py::object failure() const {
    auto lock = lock_world();
    return failure_.empty() ? py::none() : py::object(py::str(failure_));
  }
  const std::vector<BreakEvent>& breaks() const { return breaks_; }
  py::array beam_ends() const { return beam_ends_; }
  py::array initial_positions() const { return initial_positions_; }

 private:
  // The run loop's bookkeeping after one step (run_rules.h), in run_headless's order; false
  // once the world blew up.
  bool after_step() {
    const World& w = *scene_.world;
    const State& st = w.state();
    steps_.store(st.step);
    time_.store(st.time);
    std::string what = non_finite_state(w);
    breaks_.insert(breaks_.end(), w.last_breaks().begin(), w.last_breaks().end());
    if (what.empty() && st.step % series_every_ == 0)
      what = energy_blow_up(w, w.energies(), energy_limit_, scene_.input_energy);
    if (!what.empty()) {
      std::ostringstream m;
      m << config_.config.source << ": the world blew up at step " << st.step << " (t = " << st.time << " s): " << what
        << " (try a smaller run.dt)";
      failure_ = m.str();
      return false;
    }
    const std::optional<StopReason> reason = stop_rule_->after_step(w);
    if (stop_reason_.empty() && reason) stop_reason_ = stop_reason_name(*reason);
    return true;
  }

  ModuleConfig config_;
  Scene scene_;
  std::optional<StopRule> stop_rule_;        // run.quiet_time (or run.quiet_steps) and run.t_max
  int64_t series_every_ = 1;                 // run.series_every: where the energy guard looks
  double energy_limit_ = 0;                  // erg, the blow-up guard's
  std::string stop_reason_;                  // "" until the stop rule or run.t_max is reached
  std::string failure_;                      // the blow-up message, once it blew up
  std::vector<BreakEvent> breaks_;           // every break so far
  py::array beam_ends_, initial_positions_;  // constant: (M, 2) int32, (N, 2) float64, read-only
  mutable std::mutex mutex_;
  std::atomic<int64_t> steps_{0};
  std::atomic<double> time_{0};
};

py::dict fragments_of(const World& w) {
  const Model& m = w.model();
  std::vector<int> label;
  const int count = label_fragments(m.polygon_count, m.beam_i, m.beam_j, w.state().beam_intact, &label);
  const std::vector<Fragment> fragments = measure_fragments(w, label, count);
  const size_t n = fragments.size();
  py::array_t<int64_t> id(n), polygons(n);
  std::vector<py::array_t<double>> columns;
  for (int c = 0; c < 10; ++c) columns.emplace_back(n);
  for (size_t k = 0; k < n; ++k) {
    const Fragment& f = fragments[k];
    id.mutable_at(k) = static_cast<int64_t>(k);
    polygons.mutable_at(k) = f.polygons;
    const double values[10] = {f.mass,
                               f.centre.x(),
                               f.centre.y(),
                               f.velocity.x(),
                               f.velocity.y(),
                               f.velocity.norm(),
                               f.translational_ke,
                               f.rotational_ke,
                               f.initial_centre.x(),
                               f.initial_centre.y()};
    for (int c = 0; c < 10; ++c) columns[c].mutable_at(k) = values[c];
  }
  static const char* names[10] = {"mass_g",
                                  "x_cm",
                                  "y_cm",
                                  "vx_cm_per_s",
                                  "vy_cm_per_s",
                                  "speed_cm_per_s",
                                  "translational_ke_erg",
                                  "rotational_ke_erg",
                                  "initial_x_cm",
                                  "initial_y_cm"};
  py::dict d;
  d["id"] = id;
  d["polygons"] = polygons;
  for (int c = 0; c < 10; ++c) d[names[c]] = columns[c];
  return d;
}

py::dict breaks_of(const ModuleWorld& pw) {
  const std::vector<BreakEvent>& b = pw.breaks();
  const Model& m = pw.model();
  const size_t n = b.size();
  py::array_t<int64_t> step(n), beam(n), i(n), j(n);
  std::vector<py::array_t<double>> columns;
  for (int c = 0; c < 8; ++c) columns.emplace_back(n);
  for (size_t k = 0; k < n; ++k) {
    step.mutable_at(k) = b[k].step;
    beam.mutable_at(k) = b[k].beam;
    i.mutable_at(k) = m.beam_i[b[k].beam];
    j.mutable_at(k) = m.beam_j[b[k].beam];
    const double values[8] = {b[k].time,         b[k].strain,    b[k].theta_i,      b[k].theta_j,
                              b[k].stretch_term, b[k].bend_term, b[k].position.x(), b[k].position.y()};
    for (int c = 0; c < 8; ++c) columns[c].mutable_at(k) = values[c];
  }
  py::dict d;
  d["step"] = step;
  d["time_s"] = columns[0];
  d["beam"] = beam;
  d["i"] = i;
  d["j"] = j;
  const char* names[7] = {"strain", "theta_i_rad", "theta_j_rad", "stretch_term", "bend_term", "x_cm", "y_cm"};
  for (int c = 0; c < 7; ++c) d[names[c]] = columns[c + 1];
  return d;
}

py::dict energies_of(const World& w) {
  const Energies e = w.energies();
  return py::dict("kinetic_erg"_a = e.kinetic(), "translational_erg"_a = e.translational,
                  "rotational_erg"_a = e.rotational, "beam_erg"_a = e.beam, "contact_work_erg"_a = e.contact_work,
                  "broken_erg"_a = e.broken, "total_erg"_a = e.total());
}

// -------------------------------------------------------------------------------- functions

py::object run(const ModuleConfig& config, const py::object& out, int threads, int bootstrap, bool progress,
               double checkpoint_every) {
  RunOptions options;
  options.out_dir = path_text(out);
  options.threads = threads;
  options.bootstrap = bootstrap;
  options.progress = progress;
  options.checkpoint_every = checkpoint_every;
  volatile std::sig_atomic_t interrupted = 0;
  options.interrupt = &interrupted;
  InterruptPoll interrupt;
  RunHooks hooks;  // only to poll for Ctrl-C: the run then ends as `fragsim run` does on SIGINT
  hooks.every = 16;
  hooks.on_frame = [&](const World&) {
    if (interrupt.poll()) interrupted = 1;
  };
  {
    py::gil_scoped_release release;
    run_headless(config.config, options, hooks);
  }
  interrupt.rethrow();
  std::ifstream in(options.out_dir + "/summary.json", std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return json_to_python(text.str());
}

py::dict power_law_dict(const PowerLawFit& f) {
  return py::dict("valid"_a = f.valid, "beta"_a = f.beta, "beta_err"_a = f.beta_err, "beta_half68"_a = f.beta_half68,
                  "xmin"_a = f.xmin, "ks"_a = f.ks, "tail"_a = f.tail, "bootstrap"_a = f.bootstrap,
                  "candidates"_a = f.candidates, "scanned"_a = f.scanned, "exp_lambda"_a = f.exp_lambda,
                  "llr"_a = f.llr, "llr_p"_a = f.llr_p, "llr_full"_a = f.llr_full, "llr_full_p"_a = f.llr_full_p);
}

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
std::vector<double> to_vector(const DoubleArray& a) { return std::vector<double>(a.data(), a.data() + a.size()); }

// One OffscreenRenderer per thread (an OSMesa context belongs to the thread that made it).
OffscreenRenderer& renderer_for(int width, int height) {
  thread_local std::unique_ptr<OffscreenRenderer> renderer;
  if (!renderer)
    renderer = std::make_unique<OffscreenRenderer>(width, height);
  else
    renderer->resize(width, height);
  return *renderer;
}

py::array_t<uint8_t> image_array(Image&& image) {
  auto* rgb = new std::vector<uint8_t>(std::move(image.rgb));
  py::capsule base(rgb, [](void* p) { delete static_cast<std::vector<uint8_t>*>(p); });
  return py::array_t<uint8_t>({image.height, image.width, 3}, rgb->data(), base);
}

py::array_t<uint8_t> render(const ModuleWorld& pw, const std::string& mode, std::pair<int, int> size,
                            const py::object& view, double strain_scale, double speed_scale) {
  DrawOptions draw;
  if (mode == "auto")
    draw.mode = std::get<bool>(pw.config().value("breaking.enabled")) ? ColourMode::kRatio : ColourMode::kStrain;
  else if (!parse_colour_mode(mode, &draw.mode))
    throw py::value_error("mode '" + mode + "': expected auto, ratio, strain, fragments, speed or plain");
  std::string view_text;
  if (py::isinstance<py::str>(view)) {
    view_text = view.cast<std::string>();
  } else {
    const auto r = view.cast<std::vector<double>>();
    if (r.size() != 4) throw py::value_error("view: expected \"initial\", \"fit\" or (x0, y0, x1, y1) in cm");
    std::ostringstream s;
    s.precision(17);
    s << r[0] << ',' << r[1] << ',' << r[2] << ',' << r[3];
    view_text = s.str();
  }
  const ViewChoice choice = parse_view(view_text);
  // As render_sequence resolves it for the first frame.
  const std::shared_ptr<const Snapshot> snapshot = pw.read([](const World& w) { return make_snapshot(w); });
  if (choice.kind == ViewChoice::kInitial) draw.view = with_plate(model_bounds(pw.model(), 0.06), *snapshot);
  if (choice.kind == ViewChoice::kFixed) draw.view = choice.rect;
  if (!(strain_scale >= 0 && std::isfinite(strain_scale)) || !(speed_scale >= 0 && std::isfinite(speed_scale)))
    throw py::value_error("strain_scale and speed_scale: expected a positive number (0: automatic)");
  draw.strain_scale = strain_scale > 0 ? strain_scale : default_strain_scale(pw.config().config.scene);
  draw.speed_scale = speed_scale * 100;  // m/s -> cm/s
  Image image;
  {
    py::gil_scoped_release release;
    renderer_for(size.first, size.second).render(*snapshot, draw, &image);
  }
  return image_array(std::move(image));
}

}  // namespace
}  // namespace fragsim

// ------------------------------------------------------------------------------- the module

namespace fragsim {
namespace {

void bind_exceptions(py::module_& m) {
  py::register_exception<ConfigError>(m, "ConfigError", PyExc_ValueError).doc() =
      "A bad config key or value; the message is the one-line error `fragsim` prints (after 'error: ').";
  py::register_exception<StabilityError>(m, "StabilityError", PyExc_ValueError).doc() =
      "run.dt is clearly unstable for this solid; the message gives the estimate and a stable run.dt.";
  py::register_exception<BlowUpError>(m, "BlowUpError", PyExc_RuntimeError).doc() =
      "The simulation blew up (a non-finite state, or energy far above its input); the message names the step.";
}

// Config: a binding table, one .def per method or property with its docstring.
void bind_config(py::module_& m) {
  py::class_<ModuleConfig>(m, "Config", R"(A scene config: every key of `fragsim keys` with its resolved value.

Made by Config.load (a scene name or a TOML file) or Config.from_toml; immutable: with_set
returns a changed copy. Bad keys and values raise fragsim.ConfigError with the CLI's message.

    cfg = fragsim.Config.load("explosion", set={"solid.seed": 3, "breaking.mode": "all"})
    cfg["run.t_max"]                       # 0.02
    cfg2 = cfg.with_set({"breaking.t_eps": 0.05})
    print(cfg2.to_toml()))")
      .def_static("load", &ModuleConfig::load, "scene_or_path"_a, "set"_a = py::none(),
                  R"(Loads a scene by name ("explosion", "impact", "uniaxial": assets/scenes/NAME.toml) or a
TOML file, then applies the overrides in order, as `fragsim run FILE --set key=value ...` does.

set: a dict {"section.key": value} (bool, int, float or str values) or a list of
"section.key=value" strings. Raises ConfigError for an unknown key, a bad value or an unreadable file.)")
      .def_static("from_toml", &ModuleConfig::from_toml, "text"_a, "set"_a = py::none(), "name"_a = "config",
                  R"(Parses a config from TOML text (for example an edited to_toml()), then applies the
overrides. `name` is the scene's name and what error messages cite as the file.)")
      .def("with_set", &ModuleConfig::with_set, "set"_a,
           R"(A copy with more overrides applied after this config's own (dict or list, as in load).
Raises ConfigError, naming the override, for a bad key or value.)")
      .def(
          "to_toml", [](const ModuleConfig& c) { return resolved_config_toml(c.config); },
          "The resolved config as TOML, every key with its value: the run's config.toml; Config.from_toml reads it "
          "back.")
      .def(
          "__getitem__", [](const ModuleConfig& c, const std::string& key) { return to_python(c.value(key)); }, "key"_a,
          "The resolved value of a key (\"run.t_max\"): bool, int, float or str. ConfigError for an unknown key.")
      .def(
          "__contains__",
          [](const ModuleConfig&, const std::string& key) {
            for (const KeyDoc& k : config_keys())
              if (k.name == key) return true;
            return false;
          },
          "key"_a, "Whether `key` is a config key.")
      .def(
          "keys", [](const ModuleConfig&) { return key_names(); }, "Every key name, in `fragsim keys` order.")
      .def(
          "__iter__", [](const ModuleConfig&) { return py::iter(py::cast(key_names())); }, "The key names.")
      .def(
          "__len__", [](const ModuleConfig&) { return config_keys().size(); }, "The number of keys.")
      .def(
          "to_dict",
          [](const ModuleConfig& c) {
            py::dict d;
            for (const std::string& k : key_names()) d[py::str(k)] = to_python(c.value(k));
            return d;
          },
          "Every key with its resolved value, as a dict.")
      .def_property_readonly(
          "name", [](const ModuleConfig& c) { return c.config.name; },
          "The scene's name (the file's stem), as summary.json's \"scene\".")
      .def_property_readonly(
          "source", [](const ModuleConfig& c) { return c.config.source; },
          "The file and the overrides, as error messages cite them.")
      .def_property_readonly(
          "overrides", [](const ModuleConfig& c) { return c.sets; },
          "The overrides applied, in order, as \"key=value\" strings.")
      .def_property_readonly(
          "hash", [](const ModuleConfig& c) { return config_hash(c.config); },
          "summary.json's config_hash: 16 hex digits of the resolved config.")
      .def(
          "__repr__", [](const ModuleConfig& c) { return "<fragsim.Config " + c.config.source + ">"; },
          "The file and the overrides.");
}

// World: a binding table, one .def per method or array with its docstring (long, but a list).
void bind_world(py::module_& m) {
  py::class_<ModuleWorld>(m, "World", R"(A solid built from a Config, stepped from Python.

    w = fragsim.World(cfg, threads=1)
    w.step(1000)                 # 1000 steps, the GIL released
    w.run()                      # on to the stop rule or run.t_max, as `fragsim run`
    w.time, w.steps, w.stop_reason
    w.positions, w.velocities    # (N, 2) numpy arrays (copies), cm and cm/s
    w.energies(), w.fragments()

Arrays of the state (positions, angles, velocities, angular velocities, vertices, beam flags,
strains and ratios) are copies taken when read; arrays of the constant model (masses, areas,
inertias, initial_positions, vertex_offsets, beam_ends, beam_lengths, beam_sections) are
read-only views. N polygons, M beams. Units: cm, g, s, rad, erg.

Stepping follows `fragsim run`'s rules: the blow-up guard after every step, the stop rule
(no break for run.quiet_time, or run.quiet_steps steps where set, after the first break) and run.t_max. A world that blew
up raises BlowUpError, naming the step, from every call but time, steps, stop_reason and error.
step() and run() release the GIL: another Python thread can step a World while the main thread
runs on (reading time and steps meanwhile; other calls wait for the step to end).)")
      .def(py::init<const ModuleConfig&, int, bool>(), "config"_a, "threads"_a = 1, "allow_unstable_dt"_a = false,
           R"(Builds the scene of the config: the lattice, the initial velocities, the initial forces.

threads: worker threads of the step (<= 0: all cores); results are bit-identical for any count.
Raises StabilityError if run.dt is clearly unstable, as `fragsim run` refuses it
(allow_unstable_dt=True builds it anyway, to watch it blow up).)")
      .def(
          "step", [](ModuleWorld& w, int64_t n) { w.advance(n, false); }, "n"_a = 1,
          R"(Advances n steps (whatever the stop rule says), releasing the GIL.

Sets stop_reason when the stop rule or run.t_max is first reached, and keeps stepping. Raises
BlowUpError at the step the state blows up, and KeyboardInterrupt on Ctrl-C (after a whole step).)")
      .def(
          "run", [](ModuleWorld& w) { w.advance(0, true); },
          R"(Steps to the stop rule or run.t_max, as `fragsim run` does, releasing the GIL; returns at
once if stop_reason is set already. Afterwards fragments() equals the run's fragments.csv.)")
      .def_property_readonly("time", &ModuleWorld::time, "Simulated time, s (readable while another thread steps).")
      .def_property_readonly("steps", &ModuleWorld::steps, "Steps taken (readable while another thread steps).")
      .def_property_readonly("stop_reason", &ModuleWorld::stop_reason,
                             "None, or what ended the run first: \"quiet_steps\" (the stop rule) or \"t_max\".")
      .def_property_readonly("error", &ModuleWorld::failure, "None, or the blow-up message once the world blew up.")
      .def_property_readonly("max_steps", &ModuleWorld::max_steps, "Steps to run.t_max.")
      .def_property_readonly(
          "dt", [](const ModuleWorld& w) { return w.world().physics().dt; }, "The time step, s.")
      .def_property_readonly("config", &ModuleWorld::config, "The Config the world was built from.")
      .def_property_readonly(
          "polygon_count", [](const ModuleWorld& w) { return w.model().polygon_count; }, "N.")
      .def_property_readonly(
          "beam_count", [](const ModuleWorld& w) { return w.model().beam_count; }, "M.")
      .def_property_readonly(
          "input_energy", [](const ModuleWorld& w) { return w.scene().input_energy; },
          "Kinetic energy put in at t = 0 (explosion or impact), erg.")
      .def_property_readonly(
          "source",
          [](const ModuleWorld& w) {
            const Vec2 s = w.scene().source;
            return copy_array(s.data(), {2});
          },
          "The explosion centre or impact point, cm, (2,).")
      .def_property_readonly(
          "positions",
          [](const ModuleWorld& pw) {
            return pw.read([](const World& w) {
              py::array_t<double> a({w.model().polygon_count, 2});
              auto m = a.mutable_unchecked<2>();
              for (int k = 0; k < w.model().polygon_count; ++k)
                m(k, 0) = w.state().x[0][k], m(k, 1) = w.state().y[0][k];
              return a;
            });
          },
          "Centroids, cm, (N, 2) float64 (a copy).")
      .def_property_readonly(
          "angles",
          [](const ModuleWorld& pw) { return pw.read([](const World& w) { return copy_vector(w.state().phi[0]); }); },
          "Angles from the initial orientation, rad, (N,) float64 (a copy).")
      .def_property_readonly(
          "velocities",
          [](const ModuleWorld& pw) {
            return pw.read([](const World& w) {
              py::array_t<double> a({w.model().polygon_count, 2});
              auto m = a.mutable_unchecked<2>();
              for (int k = 0; k < w.model().polygon_count; ++k) {
                const Vec2 v = w.velocity(k);
                m(k, 0) = v.x(), m(k, 1) = v.y();
              }
              return a;
            });
          },
          "Centroid velocities, cm/s, (N, 2) float64 (a copy).")
      .def_property_readonly(
          "angular_velocities",
          [](const ModuleWorld& pw) {
            return pw.read([](const World& w) {
              py::array_t<double> a(w.model().polygon_count);
              for (int k = 0; k < w.model().polygon_count; ++k) a.mutable_at(k) = w.angular_velocity(k);
              return a;
            });
          },
          "Angular velocities, rad/s, (N,) float64 (a copy).")
      .def_property_readonly(
          "masses", [](const ModuleWorld& w) { return model_view(w.world().shared_model(), w.model().mass); },
          "Polygon masses, g, (N,) float64 (a read-only view).")
      .def_property_readonly(
          "areas", [](const ModuleWorld& w) { return model_view(w.world().shared_model(), w.model().area); },
          "Polygon areas, cm^2, (N,) float64 (a read-only view).")
      .def_property_readonly(
          "inertias", [](const ModuleWorld& w) { return model_view(w.world().shared_model(), w.model().inertia); },
          "Moments of inertia about the centroids, g cm^2, (N,) float64 (a read-only view).")
      .def_property_readonly("initial_positions", &ModuleWorld::initial_positions,
                             "Centroids at t = 0, cm, (N, 2) float64 (read-only).")
      .def(
          "vertices",
          [](const ModuleWorld& pw) {
            return pw.read([](const World& w) {
              const Model& m = w.model();
              std::vector<Vec2> v(m.local_vertices.size());
              for (int k = 0; k < m.polygon_count; ++k) w.world_vertices(k, &v[m.vertex_begin[k]]);
              return vec2_array(v);
            });
          },
          R"(Every polygon's vertices at the current positions, cm, (V, 2) float64 (a copy), counter-
clockwise; polygon k's are rows vertex_offsets[k]:vertex_offsets[k+1].)")
      .def_property_readonly(
          "vertex_offsets",
          [](const ModuleWorld& w) { return model_view(w.world().shared_model(), w.model().vertex_begin); },
          "Where each polygon's rows of vertices() begin, (N+1,) int32 (a read-only view).")
      .def_property_readonly("beam_ends", &ModuleWorld::beam_ends,
                             "The polygons each beam joins, i < j, (M, 2) int32 (read-only).")
      .def_property_readonly(
          "beam_lengths",
          [](const ModuleWorld& w) { return model_view(w.world().shared_model(), w.model().beam_length); },
          "Beam rest lengths l0, cm, (M,) float64 (a read-only view).")
      .def_property_readonly(
          "beam_sections",
          [](const ModuleWorld& w) { return model_view(w.world().shared_model(), w.model().beam_section); },
          "Beam sections S (the common side's length), cm, (M,) float64 (a read-only view).")
      .def_property_readonly(
          "beam_intact",
          [](const ModuleWorld& pw) {
            return pw.read([](const World& w) {
              const auto& v = w.state().beam_intact;
              py::array_t<bool> a(static_cast<py::ssize_t>(v.size()));
              for (size_t b = 0; b < v.size(); ++b) a.mutable_at(b) = v[b] != 0;
              return a;
            });
          },
          "Whether each beam is intact, (M,) bool (a copy).")
      .def_property_readonly(
          "beam_strain",
          [](const ModuleWorld& pw) { return pw.read([](const World& w) { return copy_vector(w.beam_strain()); }); },
          "Beam strains eps at the last force evaluation, (M,) float64 (a copy).")
      .def_property_readonly(
          "beam_breaking_ratio",
          [](const ModuleWorld& pw) { return pw.read([](const World& w) { return copy_vector(w.beam_ratio()); }); },
          R"(Each beam's breaking ratio at the last force evaluation (it breaks at 1), as it counts
under breaking.mode (0 for compressed beams in mode "stretch"), (M,) float64 (a copy).)")
      .def_property_readonly(
          "intact_beam_count",
          [](const ModuleWorld& pw) { return pw.read([](const World& w) { return w.intact_beam_count(); }); },
          "Intact beams.")
      .def_property_readonly(
          "contact_count",
          [](const ModuleWorld& pw) { return pw.read([](const World& w) { return w.contact_count(); }); },
          "Overlapping pairs at the last step.")
      .def(
          "energies", [](const ModuleWorld& pw) { return pw.read([](const World& w) { return energies_of(w); }); },
          R"(The energies now, erg, under series.csv's names: kinetic_erg, translational_erg,
rotational_erg, beam_erg, contact_work_erg, broken_erg, total_erg.)")
      .def(
          "fragments", [](const ModuleWorld& pw) { return pw.read([](const World& w) { return fragments_of(w); }); },
          R"(The fragments now (polygons connected by intact beams), as fragments.csv: a dict of (F,)
arrays id, polygons (int64), mass_g, x_cm, y_cm, vx_cm_per_s, vy_cm_per_s, speed_cm_per_s,
translational_ke_erg, rotational_ke_erg, initial_x_cm, initial_y_cm (float64); new arrays.)")
      .def(
          "fragment_labels",
          [](const ModuleWorld& pw) {
            return pw.read([](const World& w) {
              const Model& m = w.model();
              std::vector<int> label;
              label_fragments(m.polygon_count, m.beam_i, m.beam_j, w.state().beam_intact, &label);
              return copy_vector(label);
            });
          },
          "Each polygon's fragment id (fragments()'s id), (N,) int32 (a new array).")
      .def(
          "breaks", [](const ModuleWorld& pw) { return pw.read([&pw](const World&) { return breaks_of(pw); }); },
          R"(Every beam broken so far, as breaks.csv: a dict of arrays step, beam, i, j (int64), time_s,
strain, theta_i_rad, theta_j_rad, stretch_term, bend_term, x_cm, y_cm (float64); new arrays.)")
      .def(
          "__repr__",
          [](const ModuleWorld& w) {
            std::ostringstream s;
            s << "<fragsim.World '" << w.config().config.name << "': " << w.model().polygon_count << " polygons, "
              << w.model().beam_count << " beams, step " << w.steps() << ", t = " << w.time() << " s>";
            return s.str();
          },
          "The scene, its size and where it is.");
}

// The module's functions: run, fits, render, PNG reading, the key list.
void bind_functions(py::module_& m) {
  m.def("run", &run, "config"_a, "out"_a, "threads"_a = 0, "bootstrap"_a = 200, "progress"_a = false,
        "checkpoint_every"_a = 0.0,
        R"(Runs the config headless into the folder `out` as `fragsim run CONFIG --out OUT` does (the
same run loop, the same files: summary.json, series.csv, breaks.csv, fragments.csv, ...) and
returns summary.json as a dict. Releases the GIL.

threads: as the CLI's --threads (0: all cores; results do not depend on it); bootstrap: resamples
of the power-law fit; checkpoint_every: s of simulated time between checkpoints (0: none).
Raises StabilityError, BlowUpError (the last good state is in out/checkpoint.bin), and on
Ctrl-C ends the run as the CLI does on SIGINT (outputs marked "complete": false) and raises
KeyboardInterrupt.)");
  m.def(
      "fit_power_law",
      [](const DoubleArray& masses, int min_tail, int bootstrap, uint64_t seed) {
        std::vector<double> data = to_vector(masses);
        PowerLawFit fit;
        {
          py::gil_scoped_release release;
          fit = fit_power_law(std::move(data), min_tail, bootstrap, seed);
        }
        return power_law_dict(fit);
      },
      "masses"_a, "min_tail"_a = 10, "bootstrap"_a = 200, "seed"_a = 1,
      R"(The maximum-likelihood power law fitted to the data (masses, g), with x_min chosen by the
Kolmogorov-Smirnov distance and a bootstrap, as summary.json's "fragments" block does (on the
masses of fragments of 2+ polygons; docs/model.md#statistics). Returns a dict:
valid, beta (summary: beta_mle), beta_err (beta_mle_err), beta_half68 (beta_mle_half68),
xmin (xmin, g), ks (ks_distance), tail, bootstrap, candidates (xmin_candidates),
scanned (xmin_candidates_scanned), exp_lambda (exp_lambda_per_g), llr (llr_powerlaw_vs_exp),
llr_p (llr_p_value), llr_full (llr_full_range), llr_full_p (llr_full_range_p_value).
Data <= 0 or not finite are left out; fewer than min_tail points give valid = False.)");
  m.def(
      "analyse_fragments",
      [](const DoubleArray& masses, const std::vector<int>& polygons, int bootstrap) {
        if (static_cast<size_t>(masses.size()) != polygons.size())
          throw py::value_error("analyse_fragments: masses and polygons differ in length");
        const std::vector<double> data = to_vector(masses);
        std::string text;
        {
          py::gil_scoped_release release;
          text = fragment_json(analyse_fragments(data, polygons, bootstrap)).dump();
        }
        return json_to_python(text);
      },
      "masses"_a, "polygons"_a, "bootstrap"_a = 200,
      R"(summary.json's "fragments" block (count, singles, beta_large, beta_mle, xmin, beta_slope, ...) for these
fragments: their masses (g) and polygon counts, e.g. of World.fragments(). The fits leave out
fragments of one polygon.)");
  m.def("render", &render, "world"_a, "mode"_a = "ratio", "size"_a = std::pair<int, int>(800, 800),
        "view"_a = "initial", "strain_scale"_a = 0.0, "speed_scale"_a = 0.0,
        R"(Draws the world now with the offscreen renderer (OSMesa), the picture `fragsim render`
writes as a frame at this step with the same options; returns (H, W, 3) uint8 RGB, top row first
(a new array). Releases the GIL while drawing.

mode: "ratio", "strain", "fragments", "speed", "plain" or "auto" (strain when breaking is off);
size: (width, height) px, as --size WxH; view: "initial" (the solid at t = 0 with a margin),
"fit" or (x0, y0, x1, y1) in cm; strain_scale: |eps| at the colour bar's ends (0: breaking.t_eps);
speed_scale: m/s at the colour bar's top (0: the frame's 99th percentile).)");
  m.def(
      "read_png",
      [](const py::object& path) {
        const DecodedPng png = read_png_file(path_text(path));
        py::dict text;
        for (const auto& [k, v] : png.text) text[py::str(k)] = v;
        return py::make_tuple(image_array(Image(png.image)), text);
      },
      "path"_a,
      R"(Reads a PNG (for example a `fragsim render` frame) with fragsim's reader: returns (image, text),
an (H, W, 3) uint8 RGB array and a dict of its text chunks (time_s, step, config_hash, ...).)");
  m.def(
      "keys",
      [] {
        py::list out;
        for (const KeyDoc& k : config_keys())
          out.append(py::dict("name"_a = k.name, "type"_a = k.type, "unit"_a = k.unit, "default"_a = k.default_value,
                              "description"_a = k.description));
        return out;
      },
      "Every config key as `fragsim keys` lists it: dicts of name, type, unit, default (text), description.");
  m.def("scene_path", &resolve_scene_path, "name"_a,
        "The file a scene name stands for (assets/scenes/NAME.toml); a path is returned as it is.");
}

}  // namespace
}  // namespace fragsim

PYBIND11_MODULE(fragsim, m) {
  using namespace fragsim;
  g_main_thread = std::this_thread::get_id();
  m.doc() = R"(fragsim: the discrete element fragmentation model of Kun & Herrmann (1996), from Python.

Load a config (a scene name or a TOML file, with --set style overrides), build a World from it,
step it and read its state as numpy arrays; or run it whole as `fragsim run` does. Units are CGS
(cm, g, s, dyn, erg) as everywhere in fragsim. docs/python.md has the whole API with examples.

    import fragsim
    cfg = fragsim.Config.load("explosion", set={"solid.diameter": 16})
    w = fragsim.World(cfg)
    w.run()                        # to the stop rule or run.t_max
    frags = w.fragments()          # dict of arrays, fragments.csv's columns
    fit = fragsim.fit_power_law(frags["mass_g"][frags["polygons"] > 1])
)";
  m.attr("__version__") = FRAGSIM_VERSION;
  m.attr("build") = build_identity();
  bind_exceptions(m);
  bind_config(m);
  bind_world(m);
  bind_functions(m);
}
