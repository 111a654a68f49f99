// SPDX-License-Identifier: GPL-3.0-or-later
// Abstract visualisation (MuJoCo's mjv_ split): a Snapshot and DrawOptions become coloured
// triangles in pixel coordinates, in painter's order, plus text quads. No graphics library:
// GlRenderer (gl_renderer.h) only uploads and draws what is built here, in an offscreen
// framebuffer (OSMesa) or a window (GLFW); the tests check the layout without GL.
//
// What is drawn, back to front:
//   plate        (when the snapshot has one) the half-plane across the view region, down to the
//                view rectangle's deepest corner, filled grey, and its surface line
//   polygons     filled by the colour mode, outlined in a darker shade of their fill
//   beams        intact beams only, as bars between the two centroids (ratio, strain, plain
//                modes), sorted so that the most loaded beams are drawn last (on top)
//   overlays     time (top left), length scale in cm (bottom left), colour bar with its scale
//                and label, or the fragment count (bottom right)
#pragma once

#include <string>
#include <vector>

#include "render/colormap.h"
#include "sim/snapshot.h"

namespace fragsim {

class FontAtlas;

enum class ColourMode {
  kRatio,      // beams by breaking ratio (reversed inferno, black at 1); polygons plain
  kStrain,     // beams and polygons (mean strain of their intact beams) on a diverging map
  kFragments,  // polygons by fragment (distinct colours; single polygons grey); no beams
  kSpeed,      // polygons by speed (viridis); no beams
  kPlain,      // grey polygons, grey intact beams
};
const char* colour_mode_name(ColourMode mode);
// Accepts ratio | strain | fragments | speed | plain.
bool parse_colour_mode(const std::string& name, ColourMode* mode);

struct ViewRect {  // cm, world frame
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return !(x1 > x0 && y1 > y0); }
};
// Box around every polygon (centroid +- bounding radius), grown by `margin` times its size.
ViewRect snapshot_bounds(const Snapshot& snapshot, double margin);
ViewRect model_bounds(const Model& model, double margin);  // initial configuration
// Box around all but the outermost polygons: per axis, the centroids between the quantiles
// (1 - keep)/2 and (1 + keep)/2, +- the largest bounding radius, grown by `margin`. A few
// polygons flying far away do not shrink the picture.
ViewRect robust_bounds(const Snapshot& snapshot, double keep, double margin);
ViewRect union_of(const ViewRect& a, const ViewRect& b);
// `view` grown, when the snapshot has a plate, to hold the foot of the view's centre on the
// plate's surface and the point kPlateBandFraction of the view's larger side below it: the
// plate (infinite) shows as a band under the solid. Unchanged without a plate or if it holds both.
ViewRect with_plate(const ViewRect& view, const Snapshot& snapshot);
inline constexpr double kPlateBandFraction = 0.08;

struct DrawOptions {
  ColourMode mode = ColourMode::kRatio;
  ViewRect view;               // world region to show; empty: fit the snapshot (with its plate)
  double strain_scale = 0.03;  // |eps| at the ends of the strain colour bar
  double speed_scale = 0;      // cm/s at the top of the speed colour bar; <= 0: the snapshot's
                               // 99th percentile speed, rounded up
  bool show_time = true;
  bool show_colour_bar = true;  // colour bar (or the fragment count in fragments mode)
  bool show_scale_bar = true;
  std::string title;  // optional line under the time
  Rgba background{255, 255, 255, 255};
  double beam_width = 0;  // px; <= 0: from the lattice cell on screen
};

// World (cm, y up) to pixels (y down, origin at the top left corner of the frame).
struct ViewTransform {
  double scale = 1;                   // px per cm
  double origin_x = 0, origin_y = 0;  // px, where the world origin lands
  float x(double world_x) const { return static_cast<float>(origin_x + scale * world_x); }
  float y(double world_y) const { return static_cast<float>(origin_y - scale * world_y); }
};

// Sizes of the overlay text for a frame, px: [0] labels, [1] the time. Build the FontAtlas
// passed to build_frame with these.
std::vector<float> overlay_font_sizes(int width, int height);

// The view rectangle build_frame fits into the frame: options.view, or the snapshot's bounds
// (3 % margin) with its plate when that is empty; a unit box if both are.
ViewRect resolved_view(const Snapshot& snapshot, const DrawOptions& options);

// The transform build_frame uses: the view rectangle centred in the frame, above the band
// that holds the colour bar and length scale (when they are shown).
ViewTransform view_transform(const Snapshot& snapshot, const DrawOptions& options, int width, int height);

struct Vertex {
  float x, y;  // px, y down
  float u, v;  // font atlas coordinates (text only)
  Rgba colour;
};

struct FrameGeometry {
  int width = 0, height = 0;
  Rgba background;
  std::vector<Vertex> shapes;  // triangles, untextured, painter's order
  std::vector<Vertex> text;    // triangles textured by the font atlas, drawn after the shapes
  ViewTransform view;
  double speed_scale = 0;  // cm/s, the speed colour bar's top (resolved when automatic)
};

// `font` may be null: then no text is drawn (the bars still are).
FrameGeometry build_frame(const Snapshot& snapshot, const DrawOptions& options, const FontAtlas* font, int width,
                          int height);

// Fill colour of each polygon in the given mode (what build_frame uses); [polygon_count].
std::vector<Rgba> polygon_colours(const Snapshot& snapshot, const DrawOptions& options, double speed_scale);

// Smallest of 1, 2, 2.5, 5 times a power of ten that is >= v (v > 0).
double nice_ceiling(double v);

// Shared colours.
inline constexpr Rgba kPolygonGrey{224, 224, 224, 255};
inline constexpr Rgba kTextColour{25, 25, 25, 255};
inline constexpr Rgba kPlateGrey{150, 150, 150, 255};  // the plate's fill: darker than any polygon grey
inline constexpr Rgba kPlateLine{60, 60, 60, 255};     // its surface line

}  // namespace fragsim
