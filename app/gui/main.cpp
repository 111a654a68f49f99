// SPDX-License-Identifier: GPL-3.0-or-later
// fragsim-gui: the desktop app. GLFW window, OpenGL 3.3 core context (libGL, never OSMesa),
// Dear ImGui (Debian's libimgui-dev: its GLFW and OpenGL 3 backends). The UI is gui_app.*, the
// simulation thread sim_controller.*; this file parses the command line and runs the frame loop.
// Sections: style, font and keys | command line | window and ImGui | frame loop | main (the steps
// in order).
#include "render/gl.h"  // before GLFW: the GL 3.3 prototypes
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "imgui.h"
#include "imgui_impl_glfw.h"
#include "imgui_impl_opengl3.h"

#include "app/gui/gui_app.h"
#include "app/lib/build_info.h"
#include "app/lib/config.h"
#include "render/font.h"
#include "render/frame_geometry.h"

namespace {

// ---------------------------------------------------------------------------------------------
// Style, font and keys

// The panels' title bars: tests/gui_smoke.sh looks for this colour where the panels should be.
constexpr int kTitleRgb[3] = {41, 74, 122};

void set_style() {
  ImGui::StyleColorsDark();
  ImGuiStyle& s = ImGui::GetStyle();
  s.WindowRounding = 0;
  s.WindowBorderSize = 0;
  s.FrameRounding = 3;
  s.GrabRounding = 3;
  s.PopupRounding = 4;
  s.FramePadding = ImVec2(6, 3);
  s.ItemSpacing = ImVec2(7, 5);
  s.WindowPadding = ImVec2(10, 8);
  s.IndentSpacing = 14;
  ImVec4* c = s.Colors;
  const ImVec4 title(kTitleRgb[0] / 255.0f, kTitleRgb[1] / 255.0f, kTitleRgb[2] / 255.0f, 1.0f);
  c[ImGuiCol_TitleBg] = c[ImGuiCol_TitleBgActive] = c[ImGuiCol_TitleBgCollapsed] = title;
  c[ImGuiCol_WindowBg] = ImVec4(0.105f, 0.115f, 0.135f, 1.0f);
  c[ImGuiCol_PopupBg] = ImVec4(0.13f, 0.14f, 0.17f, 0.98f);
  c[ImGuiCol_FrameBg] = ImVec4(0.18f, 0.20f, 0.24f, 1.0f);
  c[ImGuiCol_FrameBgHovered] = ImVec4(0.24f, 0.28f, 0.34f, 1.0f);
  c[ImGuiCol_Header] = ImVec4(0.20f, 0.27f, 0.38f, 1.0f);
  c[ImGuiCol_HeaderHovered] = ImVec4(0.25f, 0.35f, 0.50f, 1.0f);
  c[ImGuiCol_Button] = ImVec4(0.22f, 0.32f, 0.47f, 1.0f);
  c[ImGuiCol_ButtonHovered] = ImVec4(0.28f, 0.42f, 0.62f, 1.0f);
  c[ImGuiCol_TableRowBgAlt] = ImVec4(1, 1, 1, 0.03f);
}

// DejaVu Sans (the overlays' font) with Greek and the math symbols the panels use; ImGui's
// built-in font if the file cannot be read.
void load_font() {
  ImGuiIO& io = ImGui::GetIO();
  static const ImWchar ranges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2010, 0x205E, 0x2190, 0x21FF, 0x2200, 0x22FF, 0};
  const std::string path = fragsim::default_font_path();
  if (std::ifstream(path).good() && io.Fonts->AddFontFromFileTTF(path.c_str(), 15.0f, nullptr, ranges)) return;
  std::fprintf(stderr, "fragsim-gui: cannot read the font %s; using ImGui's built-in font\n", path.c_str());
  io.Fonts->AddFontDefault();
}

// GLFW's errors, to stderr.
void glfw_error(int code, const char* text) { std::fprintf(stderr, "fragsim-gui: GLFW error %d: %s\n", code, text); }

// Shortcut keys pressed since the last frame (the key callback runs inside glfwPollEvents, on
// this thread); ImGui's backend calls this callback too, and keeps the keys' states for itself.
std::vector<fragsim::GuiApp::Shortcut> pressed_shortcuts;
void key_callback(GLFWwindow*, int key, int, int action, int mods) {
  if (action == GLFW_RELEASE || mods != 0) return;
  using S = fragsim::GuiApp::Shortcut;
  if (key == GLFW_KEY_SPACE && action == GLFW_PRESS) pressed_shortcuts.push_back(S::kRunPause);
  if (key == GLFW_KEY_RIGHT) pressed_shortcuts.push_back(S::kStep);  // repeats while held
  if (key == GLFW_KEY_HOME && action == GLFW_PRESS) pressed_shortcuts.push_back(S::kFit);
}

// ---------------------------------------------------------------------------------------------
// Command line

// What the command line gives beyond GuiOptions: the window's size and the UI's frame-rate cap.
struct WindowOptions {
  std::string size = "1600x900";   // WxH
  int width = 1600, height = 900;  // px, parsed from size
  double max_fps = 60;
};

// Declares every option of fragsim-gui on `cli`, writing into `options` and `window`.
void add_options(CLI::App& cli, fragsim::GuiOptions& options, WindowOptions& window) {
  cli.set_version_flag("--version", fragsim::build_identity("fragsim-gui"));
  cli.add_option("config", options.config, "scene config file, or a scene name from assets/scenes")
      ->capture_default_str();
  cli.add_option("--set", options.sets, "override a key of the config: section.key=value (repeatable)");
  cli.add_option("--threads", options.threads, "threads of the step (default 0: cores - 1, at least 1)");
  cli.add_option("--sim-nice", options.sim_nice, "nice increment of the simulation thread (0: the UI's priority)")
      ->capture_default_str();
  cli.add_option("--mode", options.mode, "colouring: ratio | strain | fragments | speed | plain");
  cli.add_option("--steps-per-frame", options.steps_per_frame, "simulation steps per UI frame")->capture_default_str();
  cli.add_flag("--unpaced", options.unpaced, "run the simulation flat out instead of steps per UI frame");
  cli.add_option("--samples", options.samples, "multisampling of the solid's view (0: none)")->capture_default_str();
  cli.add_flag("--follow", options.follow, "the camera follows the fragments as they fly apart");
  cli.add_option("--out", options.out_dir, "folder of screenshots, PNG sequences and saved configs")
      ->capture_default_str();
  cli.add_option("--size", window.size, "window size WxH")->capture_default_str();
  cli.add_option("--max-fps", window.max_fps, "frame-rate cap of the UI")->capture_default_str();
  cli.add_flag("--run", options.run, "start running at once");
  cli.add_option("--run-steps", options.run_steps, "automation: run (unpaced) to this step, then pause");
  cli.add_option("--screenshot", options.screenshot, "automation: save the window as PNG once --run-steps are done");
  cli.add_option("--record", options.record, "automation: record a PNG sequence into this folder from the start");
  cli.add_flag("--record-view", options.record_view, "automation: record the solid's view only, not the window");
  cli.add_option("--settle", options.settle, "automation: seconds to wait before the screenshot");
  cli.add_flag("--analyse", options.analyse, "automation: compute F(m) before the screenshot");
  cli.add_flag("--export-vtk", options.export_vtk,
               "automation: Export VTK (into --out) once --run-steps are done, before the screenshot");
  cli.add_option("--select-polygon", options.select_polygon, "automation: show this polygon in the inspector");
  cli.add_option("--select-beam", options.select_beam, "automation: show this beam in the inspector");
  cli.add_option("--measure-fps", options.measure_seconds,
                 "automation: once running, measure the UI frame rate for this many seconds and print it");
  cli.add_flag("--exit", options.exit, "automation: quit when the above are done");
  cli.add_option("--timeout", options.timeout, "automation: quit with status 3 after this many seconds");
}

// Checks the parsed values that CLI11 cannot (app/gui/README.md: parameter errors exit 2 before a
// window opens) and parses the window size; prints the first problem and returns false.
bool check_options(const CLI::App& cli, const fragsim::GuiOptions& options, WindowOptions* window) {
  const auto refuse = [](const std::string& what) {
    std::fprintf(stderr, "fragsim-gui: %s\n", what.c_str());
    return false;
  };
  fragsim::ColourMode mode{};
  if (!options.mode.empty() && !fragsim::parse_colour_mode(options.mode, &mode))
    return refuse("--mode " + options.mode + ": expected ratio, strain, fragments, speed or plain");
  if (cli.count("--run-steps") && options.run_steps < 0)
    return refuse("--run-steps " + std::to_string(options.run_steps) + ": expected a step number, 0 or more");
  if (cli.count("--select-polygon") && options.select_polygon < 0)
    return refuse("--select-polygon " + std::to_string(options.select_polygon) + ": expected a polygon id, 0 or more");
  if (cli.count("--select-beam") && options.select_beam < 0)
    return refuse("--select-beam " + std::to_string(options.select_beam) + ": expected a beam id, 0 or more");
  // Counts and times: in range and finite (tests/cli_gui_options.py).
  const auto in_range = [&](const char* name, double v, double low, double high, const char* what) {
    return !cli.count(name) || (v >= low && v <= high && std::isfinite(v))
               ? true
               : refuse(std::string(name) + " " + cli.get_option(name)->as<std::string>() + ": expected " + what);
  };
  if (!in_range("--threads", options.threads, 0, 4096, "0 (cores - 1) or a number of threads up to 4096") ||
      !in_range("--sim-nice", options.sim_nice, 0, 19, "a nice increment from 0 to 19") ||
      !in_range("--steps-per-frame", options.steps_per_frame, 1, 1e6, "a number of steps from 1 to 1000000") ||
      !in_range("--samples", options.samples, 0, 16, "0 (none) to 16 samples") ||
      !in_range("--max-fps", window->max_fps, 1, 1000, "a frame rate from 1 to 1000 per second") ||
      !in_range("--settle", options.settle, 0, 3600, "seconds from 0 to 3600") ||
      !in_range("--measure-fps", options.measure_seconds, 0, 3600, "seconds from 0 to 3600") ||
      !in_range("--timeout", options.timeout, 0, 1e6, "seconds, 0 (never) or more"))
    return false;
  for (const char* name : {"--out", "--screenshot", "--record"})
    if (cli.count(name) && cli.get_option(name)->as<std::string>().empty())
      return refuse(std::string(name) + ": expected a path, not an empty string");
  // The config and its --set overrides, as fragsim run checks them: a bad one is refused here,
  // before a window opens, with the same message.
  try {
    (void)fragsim::load_config(fragsim::scene_path_or_list(options.config), options.sets);
  } catch (const std::exception& e) {
    return refuse(e.what());
  }
  int& width = window->width;
  int& height = window->height;
  if (std::sscanf(window->size.c_str(), "%dx%d", &width, &height) != 2 || width < 640 || height < 480 || width > 8192 ||
      height > 8192)
    return refuse("--size " + window->size + ": give WxH, at least 640x480");
  return true;
}

// ---------------------------------------------------------------------------------------------
// Window and ImGui

// GLFW and a window with an OpenGL 3.3 core context, current on this thread; nullptr (with the
// reason printed, GLFW terminated) if there is no display or no such context.
GLFWwindow* open_window(const WindowOptions& window_options) {
  glfwSetErrorCallback(glfw_error);
  if (!glfwInit()) {
    std::fprintf(stderr, "fragsim-gui: cannot open a display (is DISPLAY set? headless: xvfb-run fragsim-gui ...)\n");
    return nullptr;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(window_options.width, window_options.height, "fragsim", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "fragsim-gui: cannot create an OpenGL 3.3 core window\n");
    glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(0);                       // the frame loop caps the rate (a virtual display has no vertical sync)
  glfwSetKeyCallback(window, key_callback);  // before ImGui's backend, which chains to it
  return window;
}

// Dear ImGui on the window: context, style, font, the GLFW and OpenGL 3 backends.
void start_imgui(GLFWwindow* window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; nothing to remember
  set_style();
  load_font();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  // Text is drawn at whole pixels, so the font atlas needs no bilinear filtering, which a software
  // rasteriser pays for at every pixel of every panel; lines then antialias by geometry.
  ImGui_ImplOpenGL3_CreateDeviceObjects();
  ImGui::GetStyle().AntiAliasedLinesUseTex = false;
  if (const auto atlas = static_cast<GLuint>(reinterpret_cast<intptr_t>(ImGui::GetIO().Fonts->TexID))) {
    glBindTexture(GL_TEXTURE_2D, atlas);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
  }
}

// ---------------------------------------------------------------------------------------------
// Frame loop

// One UI frame of w x h px: shortcuts, the app's panels, the solid's picture, ImGui's drawing,
// screenshots and recording, the swap.
void draw_frame(GLFWwindow* window, fragsim::GuiApp& gui, int w, int h) {
  for (fragsim::GuiApp::Shortcut key : pressed_shortcuts) gui.shortcut(key);
  pressed_shortcuts.clear();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  gui.frame(w, h);
  ImGui::Render();
  gui.draw_background(w, h);  // no clear: the view and the panels cover the window
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  gui.after_render(w, h);
  glfwSwapBuffers(window);
}

// Makes the app and runs its frames, at most max_fps a second, until the window closes or the
// app asks to exit; returns the exit status. The app's GL objects go before it returns.
int run_app(GLFWwindow* window, const fragsim::GuiOptions& options, double max_fps) {
  std::unique_ptr<fragsim::GuiApp> gui;
  try {
    gui = std::make_unique<fragsim::GuiApp>(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fragsim-gui: %s\n", e.what());
    return 1;
  }
  using Clock = std::chrono::steady_clock;
  const auto frame_time =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / std::max(1.0, max_fps)));
  auto next = Clock::now();
  while (!glfwWindowShouldClose(window) && !gui->should_exit()) {
    glfwPollEvents();
    int w = 0, h = 0;
    glfwGetFramebufferSize(window, &w, &h);
    if (w <= 0 || h <= 0) {  // minimised
      glfwWaitEventsTimeout(0.1);
      continue;
    }
    draw_frame(window, *gui, w, h);
    next += frame_time;
    const auto now = Clock::now();
    if (next > now)
      std::this_thread::sleep_until(next);
    else
      next = now;  // late: no catching up
  }
  return gui->exit_code();
}

// ImGui's backends and context, then the window and GLFW.
void close_window(GLFWwindow* window) {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// main

// The command line, the window, ImGui, the app's frame loop, and back.
int main(int argc, char** argv) {
  fragsim::GuiOptions options;
  WindowOptions window_options;
  CLI::App cli{
      "fragsim-gui: watch a brittle solid break (Kun & Herrmann 1996), stop it, inspect a beam, change "
      "a threshold and run again"};
  add_options(cli, options, window_options);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return cli.exit(e);  // --help, --version
    std::fprintf(stderr, "fragsim-gui: %s (fragsim-gui --help lists the options)\n", e.what());
    return 2;
  }
  if (!check_options(cli, options, &window_options)) return 2;
  GLFWwindow* window = open_window(window_options);
  if (!window) return 1;
  start_imgui(window);
  const int status = run_app(window, options, window_options.max_fps);
  close_window(window);
  return status;
}
