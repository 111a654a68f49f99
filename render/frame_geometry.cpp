// SPDX-License-Identifier: GPL-3.0-or-later
// Sections: modes and bounds | layout | primitives | polygon colours | build_frame (scene,
// overlays).
#include "render/frame_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "render/font.h"

namespace fragsim {

// ---------------------------------------------------------------------------------------------
// Modes and bounds

const char* colour_mode_name(ColourMode mode) {
  switch (mode) {
    case ColourMode::kRatio:
      return "ratio";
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

bool parse_colour_mode(const std::string& name, ColourMode* mode) {
  for (ColourMode m :
       {ColourMode::kRatio, ColourMode::kStrain, ColourMode::kFragments, ColourMode::kSpeed, ColourMode::kPlain}) {
    if (name == colour_mode_name(m)) {
      *mode = m;
      return true;
    }
  }
  return false;
}

namespace {

ViewRect grow(ViewRect r, double margin) {
  const double dx = margin * (r.x1 - r.x0), dy = margin * (r.y1 - r.y0);
  return ViewRect{r.x0 - dx, r.y0 - dy, r.x1 + dx, r.y1 + dy};
}

template <class X, class Y>
ViewRect bounds(const Model& m, X x, Y y, double margin) {
  if (m.polygon_count == 0) return ViewRect{};
  ViewRect r{1e300, 1e300, -1e300, -1e300};
  for (int k = 0; k < m.polygon_count; ++k) {
    const double radius = m.bounding_radius[k];
    r.x0 = std::min(r.x0, x(k) - radius);
    r.y0 = std::min(r.y0, y(k) - radius);
    r.x1 = std::max(r.x1, x(k) + radius);
    r.y1 = std::max(r.y1, y(k) + radius);
  }
  return grow(r, margin);
}

}  // namespace

ViewRect snapshot_bounds(const Snapshot& s, double margin) {
  return bounds(
      *s.model, [&](int k) { return s.x[k]; }, [&](int k) { return s.y[k]; }, margin);
}

ViewRect model_bounds(const Model& m, double margin) {
  return bounds(
      m, [&](int k) { return m.initial_position[k].x(); }, [&](int k) { return m.initial_position[k].y(); }, margin);
}

ViewRect robust_bounds(const Snapshot& s, double keep, double margin) {
  const int n = s.model->polygon_count;
  if (n == 0) return ViewRect{};
  std::vector<double> x(s.x.begin(), s.x.begin() + n), y(s.y.begin(), s.y.begin() + n);
  std::sort(x.begin(), x.end());
  std::sort(y.begin(), y.end());
  const auto at = [&](const std::vector<double>& v, double q) {
    return v[static_cast<size_t>(std::clamp(q, 0.0, 1.0) * (n - 1) + 0.5)];
  };
  const double lo = 0.5 * (1 - keep), hi = 0.5 * (1 + keep);
  const double radius = *std::max_element(s.model->bounding_radius.begin(), s.model->bounding_radius.end());
  return grow(ViewRect{at(x, lo) - radius, at(y, lo) - radius, at(x, hi) + radius, at(y, hi) + radius}, margin);
}

ViewRect union_of(const ViewRect& a, const ViewRect& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return ViewRect{std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

ViewRect with_plate(const ViewRect& view, const Snapshot& s) {
  if (!s.plate || view.empty()) return view;
  const Plate& plate = *s.plate;
  const Vec2 centre(0.5 * (view.x0 + view.x1), 0.5 * (view.y0 + view.y1));
  const Vec2 foot = centre - plate.height(centre) * plate.normal;  // on the surface line
  const Vec2 below = foot - kPlateBandFraction * std::max(view.x1 - view.x0, view.y1 - view.y0) * plate.normal;
  ViewRect r = view;
  for (const Vec2& p : {foot, below}) {
    r.x0 = std::min(r.x0, p.x());
    r.y0 = std::min(r.y0, p.y());
    r.x1 = std::max(r.x1, p.x());
    r.y1 = std::max(r.y1, p.y());
  }
  return r;
}

double nice_ceiling(double v) {
  if (!(v > 0)) return 1;
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double f : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (f * p >= v * (1 - 1e-12)) return f * p;
  return 10 * p;
}

// ---------------------------------------------------------------------------------------------
// Layout: every length is a fraction of the frame's smaller side, so frames of any size look alike.

namespace {

struct Layout {
  float unit = 0;              // px, min(width, height)
  float margin = 0;            // px, around the view region
  float label = 0, large = 0;  // px, font sizes
  float band = 0;              // px, height of the bottom band (colour bar, length scale); 0 if none
  float top = 0;               // px, height of the top band (the time and caption box); 0 if none
  float region_x0 = 0, region_y0 = 0, region_x1 = 0, region_y1 = 0;  // view region
};

Layout make_layout(const DrawOptions& o, int width, int height) {
  Layout l;
  l.unit = static_cast<float>(std::min(width, height));
  const std::vector<float> sizes = overlay_font_sizes(width, height);
  l.label = sizes[0];
  l.large = sizes[1];
  l.margin = std::round(0.03f * l.unit);
  l.band = (o.show_colour_bar || o.show_scale_bar) ? std::round(3.4f * l.label) : 0.0f;
  // The time box has a band of its own above the view region, so that it never covers the fitted
  // view (it covered the paper's 4 ms panels, whose fragments fill the corners). Its height from
  // the font sizes: a line of the large size (stb_truetype scales a font so that ascent + descent
  // is the pixel size; 1.2 of it leaves a margin), the caption's line, the box's padding (0.4
  // label each side) and a gap of 0.4 label below it. Reserved even if no font could be loaded
  // (then no box is drawn).
  l.top = o.show_time ? std::round(1.2f * l.large + (o.title.empty() ? 0.0f : 1.3f * l.label) + 1.2f * l.label) : 0.0f;
  l.region_x0 = l.margin;
  l.region_y0 = l.margin + l.top;
  l.region_x1 = width - l.margin;
  l.region_y1 = height - l.margin - l.band;
  return l;
}

}  // namespace

std::vector<float> overlay_font_sizes(int width, int height) {
  const float unit = static_cast<float>(std::min(width, height));
  return {std::max(9.0f, std::round(0.024f * unit)), std::max(11.0f, std::round(0.034f * unit))};
}

ViewRect resolved_view(const Snapshot& snapshot, const DrawOptions& options) {
  const ViewRect v = options.view.empty() ? with_plate(snapshot_bounds(snapshot, 0.03), snapshot) : options.view;
  return v.empty() ? ViewRect{-1, -1, 1, 1} : v;
}

ViewTransform view_transform(const Snapshot& snapshot, const DrawOptions& options, int width, int height) {
  const Layout l = make_layout(options, width, height);
  const ViewRect v = resolved_view(snapshot, options);
  const double rw = std::max(1.0f, l.region_x1 - l.region_x0), rh = std::max(1.0f, l.region_y1 - l.region_y0);
  ViewTransform t;
  t.scale = std::min(rw / (v.x1 - v.x0), rh / (v.y1 - v.y0));
  const double cx = 0.5 * (v.x0 + v.x1), cy = 0.5 * (v.y0 + v.y1);
  t.origin_x = 0.5 * (l.region_x0 + l.region_x1) - t.scale * cx;
  t.origin_y = 0.5 * (l.region_y0 + l.region_y1) + t.scale * cy;
  return t;
}

// ---------------------------------------------------------------------------------------------
// Primitives

namespace {

struct Builder {
  std::vector<Vertex>* out;
  void triangle(float ax, float ay, float bx, float by, float cx, float cy, Rgba c) {
    out->push_back(Vertex{ax, ay, 0, 0, c});
    out->push_back(Vertex{bx, by, 0, 0, c});
    out->push_back(Vertex{cx, cy, 0, 0, c});
  }
  void rect(float x0, float y0, float x1, float y1, Rgba c) {
    triangle(x0, y0, x1, y0, x1, y1, c);
    triangle(x0, y0, x1, y1, x0, y1, c);
  }
  // Horizontal gradient: colours c0 at x0 and c1 at x1.
  void gradient(float x0, float y0, float x1, float y1, Rgba c0, Rgba c1) {
    out->push_back(Vertex{x0, y0, 0, 0, c0});
    out->push_back(Vertex{x1, y0, 0, 0, c1});
    out->push_back(Vertex{x1, y1, 0, 0, c1});
    out->push_back(Vertex{x0, y0, 0, 0, c0});
    out->push_back(Vertex{x1, y1, 0, 0, c1});
    out->push_back(Vertex{x0, y1, 0, 0, c0});
  }
  // A bar of the given width from a to b (no caps).
  void segment(float ax, float ay, float bx, float by, float width, Rgba c) {
    const float dx = bx - ax, dy = by - ay;
    const float length = std::sqrt(dx * dx + dy * dy);
    if (!(length > 0)) return;
    const float nx = -dy / length * 0.5f * width, ny = dx / length * 0.5f * width;
    triangle(ax + nx, ay + ny, bx + nx, by + ny, bx - nx, by - ny, c);
    triangle(ax + nx, ay + ny, bx - nx, by - ny, ax - nx, ay - ny, c);
  }
  // Outline of a rectangle, drawn inside it.
  void frame(float x0, float y0, float x1, float y1, float w, Rgba c) {
    rect(x0, y0, x1, y0 + w, c);
    rect(x0, y1 - w, x1, y1, c);
    rect(x0, y0 + w, x0 + w, y1 - w, c);
    rect(x1 - w, y0 + w, x1, y1 - w, c);
  }
};

enum class Align { kLeft, kCentre, kRight };

struct TextWriter {
  const FontAtlas* font;
  std::vector<Vertex>* out;
  std::vector<FontAtlas::Quad> quads;
  // Writes text with its baseline at y; returns the width (0 without a font).
  float write(int size, const std::string& s, float x, float y, Align align, Rgba c) {
    if (!font) return 0;
    const float w = font->text_width(size, s);
    if (align == Align::kCentre) x -= 0.5f * w;
    if (align == Align::kRight) x -= w;
    x = std::round(x);
    y = std::round(y);
    quads.clear();
    font->layout(size, s, x, y, &quads);
    for (const FontAtlas::Quad& q : quads) {
      out->push_back(Vertex{q.x0, q.y0, q.u0, q.v0, c});
      out->push_back(Vertex{q.x1, q.y0, q.u1, q.v0, c});
      out->push_back(Vertex{q.x1, q.y1, q.u1, q.v1, c});
      out->push_back(Vertex{q.x0, q.y0, q.u0, q.v0, c});
      out->push_back(Vertex{q.x1, q.y1, q.u1, q.v1, c});
      out->push_back(Vertex{q.x0, q.y1, q.u0, q.v1, c});
    }
    return w;
  }
  float width(int size, const std::string& s) const { return font ? font->text_width(size, s) : 0; }
};

// The convex polygon (x, y) with every side moved inwards by d (px), towards its centre (cx, cy);
// d is capped at a quarter of the smallest centre-to-side distance so tiny polygons keep a fill.
void inset_convex(const std::vector<float>& x, const std::vector<float>& y, float cx, float cy, float d,
                  std::vector<float>* ox, std::vector<float>* oy) {
  const int n = static_cast<int>(x.size());
  std::vector<float> nx(n), ny(n);  // inward unit normal of side v -> v+1
  for (int v = 0; v < n; ++v) {
    const int w = (v + 1) % n;
    const float ex = x[w] - x[v], ey = y[w] - y[v];
    const float length = std::sqrt(ex * ex + ey * ey);
    nx[v] = length > 0 ? -ey / length : 0;
    ny[v] = length > 0 ? ex / length : 0;
    const float distance = nx[v] * (cx - x[v]) + ny[v] * (cy - y[v]);
    if (distance < 0) nx[v] = -nx[v], ny[v] = -ny[v];
    d = std::min(d, 0.25f * std::abs(distance));
  }
  ox->resize(n);
  oy->resize(n);
  for (int v = 0; v < n; ++v) {
    const int u = (v + n - 1) % n;  // the side before vertex v
    const float sx = nx[u] + nx[v], sy = ny[u] + ny[v];
    const float f = d / std::max(0.25f, 1.0f + nx[u] * nx[v] + ny[u] * ny[v]);
    (*ox)[v] = x[v] + f * sx;
    (*oy)[v] = y[v] + f * sy;
  }
}

// Sutherland-Hodgman pass (px): keeps the part of the convex polygon (x, y) where f <= 0; f is
// affine in the pixel coordinates. Where the boundary crosses f = 0 is appended to (cx, cy).
template <class F>
void clip_polygon(std::vector<float>* x, std::vector<float>* y, F f, std::vector<float>* cx, std::vector<float>* cy) {
  std::vector<float> ox, oy;
  const size_t n = x->size();
  for (size_t v = 0; v < n; ++v) {
    const size_t w = (v + 1) % n;
    const double fv = f((*x)[v], (*y)[v]), fw = f((*x)[w], (*y)[w]);
    if (fv <= 0) ox.push_back((*x)[v]), oy.push_back((*y)[v]);
    if ((fv < 0) != (fw < 0) && fv != fw) {
      const float a = static_cast<float>(fv / (fv - fw));
      ox.push_back((*x)[v] + a * ((*x)[w] - (*x)[v]));
      oy.push_back((*y)[v] + a * ((*y)[w] - (*y)[v]));
      cx->push_back(ox.back());
      cy->push_back(oy.back());
    }
  }
  x->swap(ox);
  y->swap(oy);
}

// The plate as a band (px): the view region's rectangle [x0, x1] x [y0, y1] clipped by the
// half-plane and by the plate's depth at the view rectangle's deepest corner (so a wide view in a
// tall frame shows the band the view asked for, not a plate filling the frame's lower half),
// filled, and the surface line's chord across the region. Nothing when the plate misses it.
void draw_plate(const Plate& plate, const ViewTransform& t, const ViewRect& view, float x0, float y0, float x1,
                float y1, float line_width, Builder* shapes) {
  // Height above the surface (cm) of a pixel.
  const auto height = [&](float px, float py) {
    return plate.height(Vec2((px - t.origin_x) / t.scale, (t.origin_y - py) / t.scale));
  };
  double deepest = 0;  // cm, the least height of the view's corners (<= 0)
  for (double cx : {view.x0, view.x1})
    for (double cy : {view.y0, view.y1}) deepest = std::min(deepest, plate.height(Vec2(cx, cy)));
  std::vector<float> x = {x0, x1, x1, x0}, y = {y0, y0, y1, y1};
  std::vector<float> lx, ly, unused_x, unused_y;  // where the region's sides cross the surface
  clip_polygon(&x, &y, height, &lx, &ly);
  clip_polygon(
      &x, &y, [&](float px, float py) { return deepest - height(px, py); }, &unused_x, &unused_y);
  for (size_t v = 1; v + 1 < x.size(); ++v) shapes->triangle(x[0], y[0], x[v], y[v], x[v + 1], y[v + 1], kPlateGrey);
  if (lx.size() == 2) shapes->segment(lx[0], ly[0], lx[1], ly[1], line_width, kPlateLine);
}

Rgba darker(Rgba c, double f) {
  return Rgba{static_cast<uint8_t>(c.r * f), static_cast<uint8_t>(c.g * f), static_cast<uint8_t>(c.b * f), c.a};
}

std::string format_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  std::string s = buffer;
  if (!s.empty() && s[0] == '-') s = "\u2212" + s.substr(1);  // a real minus sign
  return s;
}

std::string format_time(double t) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "t = %.3f ms", t * 1e3);
  return buffer;
}

double speed(const Snapshot& s, int k) { return std::hypot(s.vx[k], s.vy[k]); }

// The 99th percentile of the polygon speeds, rounded up: one fast projectile does not turn
// everything else dark.
double automatic_speed_scale(const Snapshot& s) {
  const int n = s.model->polygon_count;
  if (n == 0) return 1;
  std::vector<double> v(n);
  for (int k = 0; k < n; ++k) v[k] = speed(s, k);
  const size_t at = static_cast<size_t>(0.99 * (n - 1));
  std::nth_element(v.begin(), v.begin() + at, v.end());
  return nice_ceiling(std::max(v[at], 1.0));
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Polygon colours

namespace {

// Fragments get distinct colours: each keeps a colour picked from its smallest polygon id (so a
// fragment that loses a piece keeps its colour from frame to frame), unless a neighbouring
// fragment already holds it; larger fragments choose first. Single polygons are grey.
std::vector<Rgba> fragment_colours(const Snapshot& s) {
  const Model& m = *s.model;
  const int n = m.polygon_count;
  const int count = s.fragment_count;
  std::vector<int> key(count, -1), size(count, 0);
  for (int k = 0; k < n; ++k) {
    const int f = s.fragment[k];
    if (key[f] < 0) key[f] = k;
    ++size[f];
  }
  std::vector<std::vector<int>> neighbours(count);
  for (int b = 0; b < m.beam_count; ++b) {
    const int fi = s.fragment[m.beam_i[b]], fj = s.fragment[m.beam_j[b]];
    if (fi != fj) {
      neighbours[fi].push_back(fj);
      neighbours[fj].push_back(fi);
    }
  }
  std::vector<int> order(count);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return size[a] != size[b] ? size[a] > size[b] : a < b; });
  std::vector<int> colour(count, -1);
  for (int f : order) {
    if (size[f] < 2) continue;
    const int preferred = static_cast<int>((static_cast<uint32_t>(key[f]) * 2654435761u >> 8) % kFragmentPaletteSize);
    for (int attempt = 0; attempt < kFragmentPaletteSize; ++attempt) {
      const int c = (preferred + attempt * 7) % kFragmentPaletteSize;  // 7 is prime to 18
      bool taken = false;
      for (int g : neighbours[f]) taken = taken || colour[g] == c;
      if (!taken || attempt == kFragmentPaletteSize - 1) {
        colour[f] = c;
        break;
      }
    }
  }
  std::vector<Rgba> out(n);
  for (int k = 0; k < n; ++k) {
    const int c = colour[s.fragment[k]];
    out[k] = c < 0 ? kSinglePolygonColour : fragment_palette(c);
  }
  return out;
}

}  // namespace

std::vector<Rgba> polygon_colours(const Snapshot& s, const DrawOptions& o, double speed_scale) {
  const Model& m = *s.model;
  const int n = m.polygon_count;
  switch (o.mode) {
    case ColourMode::kFragments:
      if (static_cast<int>(s.fragment.size()) == n && s.fragment_count > 0) return fragment_colours(s);
      break;
    case ColourMode::kSpeed: {
      std::vector<Rgba> out(n);
      for (int k = 0; k < n; ++k) out[k] = speed_colour(speed(s, k), speed_scale);
      return out;
    }
    case ColourMode::kStrain: {
      // Mean strain of the polygon's intact beams: the local dilatation, the wave's signature.
      std::vector<double> sum(n, 0.0);
      std::vector<int> count(n, 0);
      for (int b = 0; b < m.beam_count; ++b) {
        if (!s.beam_intact[b]) continue;
        for (int k : {m.beam_i[b], m.beam_j[b]}) {
          sum[k] += s.beam_strain[b];
          ++count[k];
        }
      }
      std::vector<Rgba> out(n, kPolygonGrey);
      for (int k = 0; k < n; ++k)
        if (count[k]) out[k] = strain_colour(sum[k] / count[k], o.strain_scale);
      return out;
    }
    case ColourMode::kRatio:
    case ColourMode::kPlain:
      break;
  }
  return std::vector<Rgba>(n, kPolygonGrey);
}

// ---------------------------------------------------------------------------------------------
// build_frame

FrameGeometry build_frame(const Snapshot& s, const DrawOptions& o, const FontAtlas* font, int width, int height) {
  FrameGeometry g;
  g.width = width;
  g.height = height;
  g.background = o.background;
  g.view = view_transform(s, o, width, height);
  const ViewTransform& t = g.view;
  const Layout l = make_layout(o, width, height);
  const Model& m = *s.model;
  const int n = m.polygon_count;
  g.speed_scale = o.mode == ColourMode::kSpeed ? (o.speed_scale > 0 ? o.speed_scale : automatic_speed_scale(s)) : 0;

  Builder shapes{&g.shapes};
  g.shapes.reserve(static_cast<size_t>(m.local_vertices.size()) * 9 + static_cast<size_t>(m.beam_count) * 6 + 2048);

  // --- the plate, behind the polygons (which reach into it by their contact overlaps)
  if (s.plate)
    draw_plate(*s.plate, t, resolved_view(s, o), l.region_x0, l.region_y0, l.region_x1, l.region_y1,
               std::max(2.0f, std::round(0.004f * l.unit)), &shapes);

  // --- polygons: each one a fan in its outline colour, then a fan of the polygon inset by half
  // the outline width in its fill colour (fewer and smaller triangles than edge bars, which
  // llvmpipe draws faster); neighbours' borders together make one outline.
  const std::vector<Rgba> fill = polygon_colours(s, o, g.speed_scale);
  const float cell_px = static_cast<float>(m.cell * t.scale);
  const float half_outline = 0.5f * std::max(1.0f, 0.05f * cell_px);
  std::vector<float> px, py, ix, iy;
  for (int k = 0; k < n; ++k) {
    const double c = std::cos(s.phi[k]), sn = std::sin(s.phi[k]);
    const int begin = m.vertex_begin[k], count = m.vertex_count(k);
    px.resize(count);
    py.resize(count);
    for (int v = 0; v < count; ++v) {
      const Vec2& p = m.local_vertices[begin + v];
      px[v] = t.x(s.x[k] + c * p.x() - sn * p.y());
      py[v] = t.y(s.y[k] + sn * p.x() + c * p.y());
    }
    const Rgba edge = darker(fill[k], 0.72);
    for (int v = 1; v + 1 < count; ++v) shapes.triangle(px[0], py[0], px[v], py[v], px[v + 1], py[v + 1], edge);
    inset_convex(px, py, t.x(s.x[k]), t.y(s.y[k]), half_outline, &ix, &iy);
    for (int v = 1; v + 1 < count; ++v) shapes.triangle(ix[0], iy[0], ix[v], iy[v], ix[v + 1], iy[v + 1], fill[k]);
  }

  // --- beams
  if (o.mode == ColourMode::kRatio || o.mode == ColourMode::kPlain) {
    const float beam_width = o.beam_width > 0 ? static_cast<float>(o.beam_width) : std::max(0.8f, 0.1f * cell_px);
    std::vector<int> beams;
    beams.reserve(m.beam_count);
    for (int b = 0; b < m.beam_count; ++b)
      if (s.beam_intact[b]) beams.push_back(b);
    const auto load = [&](int b) {
      return o.mode == ColourMode::kStrain  ? std::abs(s.beam_strain[b])
             : o.mode == ColourMode::kRatio ? s.beam_ratio[b]
                                            : 0.0;
    };
    std::stable_sort(beams.begin(), beams.end(), [&](int a, int b) { return load(a) < load(b); });
    for (int b : beams) {
      const int i = m.beam_i[b], j = m.beam_j[b];
      const Rgba c = o.mode == ColourMode::kRatio    ? ratio_colour(s.beam_ratio[b])
                     : o.mode == ColourMode::kStrain ? strain_colour(s.beam_strain[b], o.strain_scale)
                                                     : Rgba{120, 120, 120, 255};
      shapes.segment(t.x(s.x[i]), t.y(s.y[i]), t.x(s.x[j]), t.y(s.y[j]), beam_width, c);
    }
  }

  // --- overlays
  TextWriter text{font, &g.text, {}};
  const Rgba panel{255, 255, 255, 215};
  const float line = std::max(1.0f, std::round(0.0016f * l.unit));
  if (l.band > 0) shapes.rect(0, l.region_y1, static_cast<float>(width), static_cast<float>(height), o.background);

  if (o.show_time && font) {
    const std::string time = format_time(s.time);
    const float pad = 0.4f * l.label;
    const float w = std::max(text.width(1, time), o.title.empty() ? 0.0f : text.width(0, o.title));
    const float h = font->ascent(1) + font->descent(1) + (o.title.empty() ? 0.0f : 1.3f * l.label);
    const float x0 = l.region_x0, y0 = l.margin;  // in the top band, above the view region
    shapes.rect(x0, y0, x0 + w + 2 * pad, y0 + h + 2 * pad, panel);
    text.write(1, time, x0 + pad, y0 + pad + font->ascent(1), Align::kLeft, kTextColour);
    if (!o.title.empty())
      text.write(0, o.title, x0 + pad, y0 + pad + font->ascent(1) + font->descent(1) + 1.1f * l.label, Align::kLeft,
                 kTextColour);
  }

  const float band_y0 = l.region_y1;
  const float bar_y = band_y0 + 1.45f * l.label;  // top of the bar / scale line
  const float bar_h = std::round(0.75f * l.label);

  if (o.show_scale_bar) {
    // A round length near a fifth of the view region's width.
    const double target_cm = 0.2 * (l.region_x1 - l.region_x0) / t.scale;
    double length_cm = nice_ceiling(target_cm);
    if (length_cm > target_cm * 1.5) length_cm = nice_ceiling(target_cm / 2.5);
    const float length = static_cast<float>(length_cm * t.scale);
    const float x0 = l.region_x0, y = bar_y + 0.5f * bar_h;
    const float w = 2 * line;
    shapes.rect(x0, y - 0.5f * w, x0 + length, y + 0.5f * w, kTextColour);
    shapes.rect(x0, y - 0.5f * bar_h, x0 + w, y + 0.5f * bar_h, kTextColour);
    shapes.rect(x0 + length - w, y - 0.5f * bar_h, x0 + length, y + 0.5f * bar_h, kTextColour);
    text.write(0, format_number(length_cm) + " cm", x0 + 0.5f * length, bar_y - 0.35f * l.label, Align::kCentre,
               kTextColour);
  }

  if (o.show_colour_bar) {
    float x1 = l.region_x1, x0 = x1 - std::round(0.38f * (l.region_x1 - l.region_x0));
    const float label_y = bar_y - 0.35f * l.label;
    const float tick_y = bar_y + bar_h + 1.15f * l.label;
    std::string label, short_label;
    std::vector<std::pair<double, std::string>> ticks;  // position 0..1, text
    Rgba (*colour)(double, double) = nullptr;
    double lo = 0, hi = 1;
    switch (o.mode) {
      case ColourMode::kRatio:
        label = "beam breaking ratio (breaks at 1)";
        short_label = "breaking ratio";
        colour = [](double v, double) { return ratio_colour(v); };
        for (double v : {0.0, 0.25, 0.5, 0.75, 1.0}) ticks.push_back({v, format_number(v)});
        break;
      case ColourMode::kStrain: {
        label = "strain \u03b5 (\u2212 compression, + tension)";
        short_label = "strain \u03b5";
        lo = -o.strain_scale;
        hi = o.strain_scale;
        colour = [](double v, double scale) { return strain_colour(v, scale); };
        for (double f : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
          const double pct = f * o.strain_scale * 100;
          ticks.push_back({0.5 * (f + 1), (f > 0 ? "+" : "") + format_number(pct) + (f == 0 ? "" : " %")});
        }
        break;
      }
      case ColourMode::kSpeed: {
        label = short_label = "speed (m/s)";
        hi = g.speed_scale;
        colour = [](double v, double scale) { return speed_colour(v, scale); };
        const double top = g.speed_scale / 100;  // m/s
        for (double f : {0.0, 0.25, 0.5, 0.75, 1.0}) ticks.push_back({f, format_number(f * top)});
        break;
      }
      case ColourMode::kFragments: {
        int singles = 0, pieces = 0;
        std::vector<int> size(s.fragment_count, 0);
        for (int k = 0; k < n && k < static_cast<int>(s.fragment.size()); ++k) ++size[s.fragment[k]];
        for (int c : size) (c == 1 ? singles : pieces) += 1;
        char buffer[128];
        std::snprintf(buffer, sizeof buffer, "%d fragment%s of 2 or more polygons, %d single polygon%s", pieces,
                      pieces == 1 ? "" : "s", singles, singles == 1 ? "" : "s");
        text.write(0, buffer, x1, tick_y, Align::kRight, kTextColour);
        break;
      }
      case ColourMode::kPlain:
        break;
    }
    if (colour) {
      // Keep the end tick labels inside the frame.
      x1 -= 0.5f * text.width(0, ticks.back().second);
      x0 = std::min(x0, x1 - 0.2f * l.unit);
      const double scale = o.mode == ColourMode::kSpeed ? g.speed_scale : o.strain_scale;
      const int segments = 64;
      for (int i = 0; i < segments; ++i) {
        const double f0 = static_cast<double>(i) / segments, f1 = static_cast<double>(i + 1) / segments;
        shapes.gradient(x0 + static_cast<float>(f0) * (x1 - x0), bar_y, x0 + static_cast<float>(f1) * (x1 - x0),
                        bar_y + bar_h, colour(lo + f0 * (hi - lo), scale), colour(lo + f1 * (hi - lo), scale));
      }
      shapes.frame(x0 - line, bar_y - line, x1 + line, bar_y + bar_h + line, line, kTextColour);
      for (const auto& [f, tick] : ticks) {
        const float x = x0 + static_cast<float>(f) * (x1 - x0);
        shapes.rect(x - 0.5f * line, bar_y + bar_h, x + 0.5f * line, bar_y + bar_h + 0.3f * l.label, kTextColour);
        text.write(0, tick, x, tick_y, Align::kCentre, kTextColour);
      }
      // The label centred over the bar, moved left or shortened if it would leave the frame.
      if (text.width(0, label) > l.region_x1 - l.region_x0 - 0.45f * (l.region_x1 - l.region_x0)) label = short_label;
      const float centre = std::min(0.5f * (x0 + x1), l.region_x1 - 0.5f * text.width(0, label));
      text.write(0, label, centre, label_y, Align::kCentre, kTextColour);
    }
  }
  return g;
}

}  // namespace fragsim
