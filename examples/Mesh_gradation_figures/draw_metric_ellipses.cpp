// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Pictures of 2D metric fields before and after grade_metric_field() (the seed
// law, default mode), as standalone SVG files written by hand:
//
//   metric_arc_field.svg       the seed's figure 2 situation: a boundary-layer-like
//                              metric along a circular arc in a coarse isotropic field
//   metric_figure_6.svg        the two-vertex pair of the seed's figure 6
//   metric_figure_7.svg        the two-vertex pair of the seed's figure 7
//   metric_random_field.svg    random rotated ellipses on a Delaunay triangulation
//   gamma_histogram_arc.svg    the gradation measure per edge, before and after,
//   gamma_histogram_random.svg   for the arc field and for the random field
//
// Each vertex carries a metric M; the picture shows its unit ball
// { x : x^T M x = 1 }, the ellipse whose semi-axes are the sizes h_i along the
// principal directions, multiplied by a factor stated in each picture's legend
// (the same factor before and after), centred at the vertex.
//
// The histograms show the seed's directional gradation measure
// gamma(v) = exp(|h_p(v) - h_q(v)| / L), h_M(v) = 1 / sqrt(v^T M v) (paper
// eq. 1 and 2; the manual, section MGDirectional), per edge, in two ways. The package
// exposes no function for it, so it is computed here:
//  - top: the measure the seed law bounds by gamma0 (the manual, section MGSeedLaw,
//    steps 1-5): exp(|h_l,k - h_f,k| / L), largest over the d pairs of
//    directions it compares, the leader's principal directions with its own
//    sizes, the follower's directions turned toward them by alpha with the
//    follower's sizes along them; rebuilt below with the metric kernel's own
//    steps (classify, pair_directions, blend_frames, directional_size);
//  - bottom: the largest gamma(v) over all directions v (360 of them, every
//    half degree, with the edge's direction and both ends' principal
//    directions), on which the law claims no bound (user manual, "The measure
//    along a direction"): the size along an oblique direction of a thin
//    ellipse changes faster than its principal sizes.
//
// When rsvg-convert (Debian package librsvg2-bin) or ImageMagick's convert is
// found on the PATH, each SVG is also converted to PNG; otherwise only the SVG
// files are written. Returns EXIT_FAILURE if a gradation does not converge, if
// a graded tensor is not symmetric positive definite, or if a file cannot be
// written.
//
// Usage: draw_metric_ellipses [output directory = .]

#include <CGAL/Mesh_gradation.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/boost/graph/graph_traits_Delaunay_triangulation_2.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/property_map/property_map.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point;
typedef CGAL::Delaunay_triangulation_2<K> Triangulation;
typedef Eigen::Matrix2d Metric;
typedef Eigen::Vector2d Vector;
typedef MG::Eigen_metric_kernel<double, 2> Metric_kernel;

namespace {

const double pi = 3.14159265358979323846;
const Metric_kernel kernel;

// Colours (Okabe-Ito, readable for colour-blind readers): before, after.
const char* const before_colour = "#0072B2";
const char* const after_colour = "#D55E00";
const char* const mesh_colour = "#c4c4c4";

// ---------------------------------------------------------------- tensors

Metric rotation(double degrees)
{
  const double t = degrees * pi / 180;
  Metric R;
  R << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
  return R;
}

// R diag(1 / h_i^2) R^T.
Metric metric_from(const Metric& R, double h0, double h1)
{
  return kernel.compose(R, Vector(h0, h1));
}

// Angle in degrees, in [0, 180), of the direction of the larger size.
double direction_degrees(const Metric& M)
{
  const auto s = kernel.decompose(M);
  double degrees = std::atan2(s.frame(1, 0), s.frame(0, 0)) * 180 / pi;
  while(degrees < 0)
    degrees += 180;
  while(degrees >= 180)
    degrees -= 180;
  return degrees;
}

// The angle between the larger-size direction and the x axis, in [0, 90].
double angle_to_x_axis(const Metric& M)
{
  const double d = direction_degrees(M);
  return d > 90 ? 180 - d : d;
}

// ln gamma along the unit vector v (paper eq. 1): |h_p(v) - h_q(v)| / L.
double log_gamma(const Metric& Mp, const Metric& Mq, const Vector& v, double L)
{
  return std::abs(kernel.directional_size(Mp, v) - kernel.directional_size(Mq, v)) / L;
}

// ln of the largest directional gamma of the edge pq (see the header comment).
double largest_log_gamma(const Metric& Mp, const Metric& Mq, const Vector& p, const Vector& q)
{
  const Vector e = q - p;
  const double L = e.norm();
  double largest = log_gamma(Mp, Mq, e / L, L);
  for(int i = 0; i < 360; ++i) {
    const double t = i * pi / 360;
    largest = (std::max)(largest, log_gamma(Mp, Mq, Vector(std::cos(t), std::sin(t)), L));
  }
  for(const Metric* M : {&Mp, &Mq}) {
    const auto s = kernel.decompose(*M);
    for(int k = 0; k < 2; ++k)
      largest = (std::max)(largest, log_gamma(Mp, Mq, s.frame.col(k), L));
  }
  return largest;
}

// ln of the measure the seed law bounds on the edge pq (see the header
// comment), in 2D: there are no spheroids. `p_first`: p has the smaller vertex
// number (it leads on an exact tie of aspect ratios).
double law_log_gamma(const Metric& Mp, const Metric& Mq, bool p_first, double L)
{
  const double tau = 1e-6; // the default isotropy_tolerance
  const auto sp = kernel.classify(kernel.decompose(Mp), tau), sq = kernel.classify(kernel.decompose(Mq), tau);
  if(sp.shape == MG::Shape_class::isotropic && sq.shape == MG::Shape_class::isotropic)
    return std::abs(sp.sizes[0] - sq.sizes[0]) / L;
  const double rp = sp.aspect_ratio(), rq = sq.aspect_ratio();
  const bool p_leads = rp > rq || (rp == rq && p_first);
  const auto& leader = p_leads ? sp : sq;
  const auto& follower = p_leads ? sq : sp;
  Vector hf;
  if(follower.shape == MG::Shape_class::isotropic)
    hf.setConstant(follower.sizes[0]);
  else {
    const double alpha = kernel.anisotropy_respect_ratio(leader.aspect_ratio(), follower.aspect_ratio());
    const Metric F = kernel.blend_frames(leader.frame, kernel.pair_directions(leader.frame, follower.frame), alpha);
    for(int k = 0; k < 2; ++k)
      hf[k] = kernel.directional_size(follower, Vector(F.col(k)));
  }
  return (leader.sizes - hf).cwiseAbs().maxCoeff() / L;
}

// ---------------------------------------------------------------- fields on meshes

struct Field
{
  std::vector<Vector> points;
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  std::vector<Metric> before, after;
  MG::Gradation_report report;
};

// Builds the Delaunay triangulation of `points`, puts metric_of(p) on its
// vertices and grades it in place with the seed law, default mode.
template <class MetricFunction>
Field grade_on_delaunay(const std::vector<Point>& points, MetricFunction metric_of, double gamma0)
{
  const Triangulation tr(points.begin(), points.end());
  std::map<Triangulation::Vertex_handle, Metric> metric;
  std::map<Triangulation::Vertex_handle, std::size_t> index;
  Field f;
  for(Triangulation::Vertex_handle v : tr.finite_vertex_handles()) {
    index[v] = f.points.size();
    f.points.emplace_back(v->point().x(), v->point().y());
    metric[v] = metric_of(v->point());
    f.before.push_back(metric[v]);
  }
  for(const auto& e : tr.finite_edges())
    f.edges.emplace_back(index[e.first->vertex(tr.cw(e.second))], index[e.first->vertex(tr.ccw(e.second))]);

  f.report = MG::grade_metric_field(tr, boost::make_assoc_property_map(metric), MG::parameters::gradation_ratio(gamma0));

  f.after.resize(f.before.size());
  for(Triangulation::Vertex_handle v : tr.finite_vertex_handles())
    f.after[index[v]] = metric[v];
  return f;
}

// The seed's figure 2 situation: a circular arc of radius 0.6 around (0, 0)
// carries a boundary-layer metric (0.004 across the arc, 0.15 along it,
// aspect ratio 37.5) within 0.01 of it; elsewhere the size is 0.2, isotropic.
Metric arc_metric(const Point& p)
{
  const Vector x(p.x(), p.y());
  const double r = x.norm();
  if(std::abs(r - 0.6) > 0.01)
    return kernel.isotropic(0.2);
  const Vector n = x / r;
  Metric frame;
  frame << n[0], -n[1], n[1], n[0]; // columns: normal, tangent
  return metric_from(frame, 0.004, 0.15);
}

// Background mesh of the arc field: a jittered 21 x 21 grid of the unit square
// with the points within 0.045 of the arc removed, points on the arc every
// 0.025 and one row 0.025 from it on either side every 0.03 (about 530 vertices).
std::vector<Point> arc_background()
{
  CGAL::Random random(7);
  std::vector<Point> points;
  const int n = 21;
  const double spacing = 1.0 / (n - 1);
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j) {
      double x = i * spacing, y = j * spacing; // the border stays straight
      if(i > 0 && j > 0 && i < n - 1 && j < n - 1) {
        x += random.get_double(-0.3 * spacing, 0.3 * spacing);
        y += random.get_double(-0.3 * spacing, 0.3 * spacing);
      }
      if(std::abs(std::hypot(x, y) - 0.6) > 0.045)
        points.emplace_back(x, y);
    }
  auto ring = [&](double r, double step) {
    const int m = int(std::ceil(r * pi / 2 / step));
    for(int k = 0; k <= m; ++k) {
      const double t = k * (pi / 2) / m;
      points.emplace_back(r * std::cos(t), r * std::sin(t));
    }
  };
  ring(0.6, 0.025);
  ring(0.575, 0.03);
  ring(0.625, 0.03);
  return points;
}

// Random rotated ellipses: the larger size log-uniform in [0.005, 0.5], the
// aspect ratio log-uniform in [1, 10], the smaller size at least 0.005 (sizes
// over two orders of magnitude), directions uniform.
Field random_field(double gamma0)
{
  CGAL::Random random(11);
  std::vector<Point> points;
  for(int i = 0; i < 300; ++i)
    points.emplace_back(random.get_double(0, 1), random.get_double(0, 1));
  std::map<Point, Metric> field;
  for(const Point& p : points) {
    const double h0 = 0.005 * std::pow(100., random.get_double(0, 1));
    const double h1 = (std::max)(0.005, h0 / std::pow(10., random.get_double(0, 1)));
    field[p] = metric_from(rotation(random.get_double(0, 180)), h0, h1);
  }
  return grade_on_delaunay(points, [&](const Point& p) { return field.at(p); }, gamma0);
}

// ---------------------------------------------------------------- SVG

std::string fmt(double x, int digits = 2)
{
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, x);
  return buffer;
}

class Svg
{
public:
  Svg(double width, double height) : width_(width), height_(height) {}

  void raw(const std::string& s) { body_ << s << '\n'; }

  void line(double x1, double y1, double x2, double y2, const std::string& colour, double width,
            const std::string& dash = "")
  {
    body_ << "<line x1=\"" << fmt(x1) << "\" y1=\"" << fmt(y1) << "\" x2=\"" << fmt(x2) << "\" y2=\"" << fmt(y2)
          << "\" stroke=\"" << colour << "\" stroke-width=\"" << fmt(width) << "\"";
    if(!dash.empty())
      body_ << " stroke-dasharray=\"" << dash << "\"";
    body_ << "/>\n";
  }

  void rect(double x, double y, double w, double h, const std::string& fill, const std::string& stroke = "none",
            double stroke_width = 0, const std::string& extra = "")
  {
    body_ << "<rect x=\"" << fmt(x) << "\" y=\"" << fmt(y) << "\" width=\"" << fmt(w) << "\" height=\"" << fmt(h)
          << "\" fill=\"" << fill << "\" stroke=\"" << stroke << "\" stroke-width=\"" << fmt(stroke_width) << "\""
          << extra << "/>\n";
  }

  // An ellipse of semi-axes rx, ry centred at (cx, cy), turned by `degrees` (screen, clockwise).
  void ellipse(double cx, double cy, double rx, double ry, double degrees, const std::string& stroke, double width,
               const std::string& fill, double fill_opacity, const std::string& dash = "")
  {
    body_ << "<ellipse cx=\"" << fmt(cx) << "\" cy=\"" << fmt(cy) << "\" rx=\"" << fmt(rx, 3) << "\" ry=\""
          << fmt(ry, 3) << "\" transform=\"rotate(" << fmt(degrees, 3) << ' ' << fmt(cx) << ' ' << fmt(cy)
          << ")\" stroke=\"" << stroke << "\" stroke-width=\"" << fmt(width) << "\" fill=\"" << fill << "\"";
    if(fill != "none")
      body_ << " fill-opacity=\"" << fmt(fill_opacity) << "\"";
    if(!dash.empty())
      body_ << " stroke-dasharray=\"" << dash << "\"";
    body_ << "/>\n";
  }

  // `s` may hold XML entities (&#947; for gamma) and <tspan> elements.
  void text(double x, double y, const std::string& s, double size, const std::string& anchor = "start",
            const std::string& weight = "normal", const std::string& colour = "#000000", bool halo = false)
  {
    body_ << "<text x=\"" << fmt(x) << "\" y=\"" << fmt(y) << "\" font-size=\"" << fmt(size, 1)
          << "\" text-anchor=\"" << anchor << "\" font-weight=\"" << weight << "\" fill=\"" << colour << "\"";
    if(halo) // a white outline under the glyphs, legible over the drawing
      body_ << " stroke=\"#ffffff\" stroke-width=\"4\" stroke-linejoin=\"round\" paint-order=\"stroke\"";
    body_ << ">" << s << "</text>\n";
  }

  bool save(const std::string& path) const
  {
    std::ofstream out(path);
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << fmt(width_, 0) << "\" height=\""
        << fmt(height_, 0) << "\" viewBox=\"0 0 " << fmt(width_, 0) << ' ' << fmt(height_, 0)
        << "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n"
        << "<rect x=\"0\" y=\"0\" width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n"
        << body_.str() << "</svg>\n";
    out.close();
    return bool(out);
  }

private:
  double width_, height_;
  std::ostringstream body_;
};

// World coordinates to pixels, same scale on both axes, y up.
struct Panel
{
  double left, top, width, height; // pixels
  double xmin, ymax;               // world coordinates of the top left corner
  double pixels_per_unit;
  double X(double x) const { return left + (x - xmin) * pixels_per_unit; }
  double Y(double y) const { return top + (ymax - y) * pixels_per_unit; }
};

void draw_mesh(Svg& svg, const Panel& panel, const Field& f)
{
  std::ostringstream d;
  for(const auto& [p, q] : f.edges)
    d << 'M' << fmt(panel.X(f.points[p][0]), 1) << ' ' << fmt(panel.Y(f.points[p][1]), 1) << 'L'
      << fmt(panel.X(f.points[q][0]), 1) << ' ' << fmt(panel.Y(f.points[q][1]), 1);
  svg.raw("<path d=\"" + d.str() + "\" stroke=\"" + mesh_colour + "\" stroke-width=\"0.6\" fill=\"none\"/>");
}

// The unit ball of M at c, its semi-axes multiplied by `factor`.
void draw_metric(Svg& svg, const Panel& panel, const Vector& c, const Metric& M, double factor,
                 const std::string& colour, double width, double fill_opacity, const std::string& dash = "")
{
  const auto s = kernel.decompose(M);
  const double degrees = std::atan2(s.frame(1, 0), s.frame(0, 0)) * 180 / pi;
  svg.ellipse(panel.X(c[0]), panel.Y(c[1]), factor * s.sizes[0] * panel.pixels_per_unit,
              factor * s.sizes[1] * panel.pixels_per_unit, -degrees, colour, width, colour, fill_opacity, dash);
}

// The principal axes of M at c (the paper's local coordinate systems), as the
// ellipse's two diameters.
void draw_axes(Svg& svg, const Panel& panel, const Vector& c, const Metric& M, double factor,
               const std::string& colour, const std::string& dash = "")
{
  const auto s = kernel.decompose(M);
  for(int k = 0; k < 2; ++k) {
    const Vector a = c - factor * s.sizes[k] * s.frame.col(k), b = c + factor * s.sizes[k] * s.frame.col(k);
    svg.line(panel.X(a[0]), panel.Y(a[1]), panel.X(b[0]), panel.Y(b[1]), colour, 1.0, dash);
  }
}

void legend_swatch(Svg& svg, double x, double y, const std::string& colour, const std::string& label,
                   double fill_opacity = 0.15, const std::string& dash = "")
{
  svg.ellipse(x + 12, y - 5, 11, 5, 0, colour, 1.4, colour, fill_opacity, dash);
  svg.text(x + 30, y, label, 13);
}

// A field before (left) and after (right), side by side, on the unit square.
bool draw_field(const std::string& path, const Field& f, double factor, double gamma0, const std::string& title,
                const std::string& subtitle, const std::vector<std::string>& notes)
{
  const double size = 600, margin = 30, gap = 40, top = 84;
  const double width = 2 * size + gap + 2 * margin;
  const double height = top + size + 52 + 20 * double(notes.size()) + 16;
  Svg svg(width, height);
  svg.text(width / 2, 28, title, 19, "middle", "bold");
  svg.text(width / 2, 50, subtitle, 14, "middle");
  for(int side = 0; side < 2; ++side) {
    const Panel panel{margin + side * (size + gap), top, size, size, 0., 1., size};
    const std::string id = "clip" + std::to_string(side);
    svg.raw("<clipPath id=\"" + id + "\"><rect x=\"" + fmt(panel.left) + "\" y=\"" + fmt(panel.top) + "\" width=\"" +
            fmt(size) + "\" height=\"" + fmt(size) + "\"/></clipPath>");
    svg.raw("<g clip-path=\"url(#" + id + ")\">");
    draw_mesh(svg, panel, f);
    const std::vector<Metric>& metrics = side == 0 ? f.before : f.after;
    const char* colour = side == 0 ? before_colour : after_colour;
    for(std::size_t v = 0; v < f.points.size(); ++v)
      draw_metric(svg, panel, f.points[v], metrics[v], factor, colour, 0.9, 0.15);
    svg.raw("</g>");
    svg.rect(panel.left, panel.top, size, size, "none", "#808080", 0.8);
    svg.text(panel.left + size / 2, top - 9,
             side == 0 ? "before: the input field"
                       : "after: grade_metric_field, &#947;&#8320; = " + fmt(gamma0, 2) + " (seed law, default mode)",
             15, "middle", "bold", colour);
  }
  double y = top + size + 26;
  legend_swatch(svg, margin, y, before_colour, "input metric");
  legend_swatch(svg, margin + 150, y, after_colour, "graded metric");
  svg.line(margin + 310, y - 5, margin + 340, y - 5, mesh_colour, 1.2);
  svg.text(margin + 348, y, "background mesh (Delaunay_triangulation_2)", 13);
  svg.text(width - margin, y,
           "at each vertex, the ellipse { x : x&#7488; M x = 1 } drawn at " + fmt(factor, 2) +
             " &#215; its size (semi-axes " + fmt(factor, 2) + " h&#7522;)",
           13, "end");
  y += 6;
  for(const std::string& note : notes) {
    y += 20;
    svg.text(margin, y, note, 13);
  }
  return svg.save(path);
}

// ---------------------------------------------------------------- figures 6 and 7

typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS> Graph;

struct Pair_run
{
  Metric P, Q;
  MG::Gradation_report report;
};

// P at (0, 0), Q at (1, 0), one edge, L ln(gamma0) = 0.1 as in the seed.
template <class NamedParameters>
Pair_run grade_pair(const Metric& P, const Metric& Q, const NamedParameters& np)
{
  Graph g(2);
  boost::add_edge(0, 1, g);
  const std::vector<Point> points{Point(0, 0), Point(1, 0)};
  std::vector<Metric> M{P, Q};
  Pair_run run;
  run.report = MG::grade_metric_field(
    g, boost::make_iterator_property_map(M.begin(), get(boost::vertex_index, g)),
    np.vertex_point_map(boost::make_iterator_property_map(points.begin(), get(boost::vertex_index, g)))
      .gradation_ratio(std::exp(0.1)));
  run.P = M[0];
  run.Q = M[1];
  return run;
}

std::string sizes_of(const Metric& M, int digits = 3)
{
  const auto s = kernel.decompose(M);
  return fmt(s.sizes[0], digits) + " &#215; " + fmt(s.sizes[1], digits);
}

// An arc of radius r (world) around c from the +x direction to the line of
// direction `degrees` (the nearer way, within 90 degrees), with a label at its end.
void angle_arc(Svg& svg, const Panel& panel, const Vector& c, double r, double degrees, const std::string& colour,
               const std::string& label)
{
  const double t = (degrees > 90 ? degrees - 180 : degrees) * pi / 180;
  svg.raw("<path d=\"M" + fmt(panel.X(c[0] + r)) + ' ' + fmt(panel.Y(c[1])) + " A" + fmt(r * panel.pixels_per_unit) +
          ' ' + fmt(r * panel.pixels_per_unit) + (t >= 0 ? " 0 0 0 " : " 0 0 1 ") + fmt(panel.X(c[0] + r * std::cos(t))) + ' ' +
          fmt(panel.Y(c[1] + r * std::sin(t))) + "\" stroke=\"" + colour + "\" stroke-width=\"1.6\" fill=\"none\"/>");
  svg.line(panel.X(c[0]), panel.Y(c[1]), panel.X(c[0] + r * std::cos(t)), panel.Y(c[1] + r * std::sin(t)), colour, 0.8);
  svg.text(panel.X(c[0] + (r + 0.015) * std::cos(t)) + 2, panel.Y(c[1] + (r + 0.015) * std::sin(t)) - 3, label, 14,
           "start", "bold", colour, true);
}

bool draw_pair(const std::string& path, const std::string& title, const std::string& subtitle, const Metric& P0,
               const Metric& Q0, const Pair_run& graded, double factor, bool angle_arcs,
               const std::vector<std::string>& notes)
{
  const double ppu = 400, margin = 30, top = 70;
  const Panel panel{margin, top, 2.25 * ppu, 0.94 * ppu, -0.55, 0.47, ppu};
  const double width = panel.width + 2 * margin;
  const double height = top + panel.height + 34 + 20 * double(notes.size()) + 16;
  Svg svg(width, height);
  svg.text(width / 2, 28, title, 19, "middle", "bold");
  svg.text(width / 2, 50, subtitle, 13.5, "middle");
  svg.rect(panel.left, panel.top, panel.width, panel.height, "none", "#808080", 0.8);
  const Vector p(0, 0), q(1, 0);
  // The edge PQ, and its extension beyond Q as the reference of the angles.
  if(angle_arcs)
    svg.line(panel.X(1), panel.Y(0), panel.X(1.6), panel.Y(0), "#909090", 1, "3 3");
  svg.line(panel.X(0), panel.Y(0), panel.X(1), panel.Y(0), "#505050", 2.4);
  draw_metric(svg, panel, p, P0, factor, before_colour, 1.6, 0.08, "7 4");
  draw_metric(svg, panel, q, Q0, factor, before_colour, 1.6, 0.08, "7 4");
  draw_axes(svg, panel, p, P0, factor, before_colour, "4 3");
  draw_axes(svg, panel, q, Q0, factor, before_colour, "4 3");
  draw_metric(svg, panel, p, graded.P, factor, after_colour, 2.0, 0.15);
  draw_metric(svg, panel, q, graded.Q, factor, after_colour, 2.0, 0.15);
  draw_axes(svg, panel, p, graded.P, factor, after_colour);
  draw_axes(svg, panel, q, graded.Q, factor, after_colour);
  if(angle_arcs) {
    angle_arc(svg, panel, q, 0.44, direction_degrees(Q0), before_colour, fmt(angle_to_x_axis(Q0), 2) + "&#176;");
    angle_arc(svg, panel, q, 0.5, direction_degrees(graded.Q), after_colour,
              fmt(angle_to_x_axis(graded.Q), 2) + "&#176;");
  }
  for(const auto& [c, name] : {std::make_pair(p, "P"), std::make_pair(q, "Q")}) {
    svg.raw("<circle cx=\"" + fmt(panel.X(c[0])) + "\" cy=\"" + fmt(panel.Y(c[1])) + "\" r=\"3.5\" fill=\"#000\"/>");
    svg.text(panel.X(c[0]) - 7, panel.Y(c[1]) + 22, name, 17, "end", "bold", "#000000", true);
  }
  double y = top + panel.height + 26;
  svg.ellipse(margin + 12, y - 5, 11, 5, 0, before_colour, 1.6, before_colour, 0.08, "7 4");
  svg.text(margin + 30, y, "input metrics (principal axes dashed)", 13);
  svg.ellipse(margin + 300, y - 5, 11, 5, 0, after_colour, 2.0, after_colour, 0.15);
  svg.text(margin + 318, y, "graded, default mode, converged", 13);
  svg.text(width - margin, y, "{ x : x&#7488; M x = 1 } drawn at " + fmt(factor, 2) + " &#215; its size; |PQ| = 1", 13,
           "end");
  for(const std::string& note : notes) {
    y += 20;
    svg.text(margin, y, note, 13);
  }
  return svg.save(path);
}

// ---------------------------------------------------------------- histograms of gamma

struct Gamma_summary
{
  // ln gamma per edge, before and after: the law's measure, the largest over all directions.
  std::vector<double> law_before, law_after, all_before, all_after;
};

Gamma_summary gammas(const Field& f)
{
  Gamma_summary s;
  for(const auto& [p, q] : f.edges) {
    const double L = (f.points[q] - f.points[p]).norm();
    s.law_before.push_back(law_log_gamma(f.before[p], f.before[q], p < q, L));
    s.law_after.push_back(law_log_gamma(f.after[p], f.after[q], p < q, L));
    s.all_before.push_back(largest_log_gamma(f.before[p], f.before[q], f.points[p], f.points[q]));
    s.all_after.push_back(largest_log_gamma(f.after[p], f.after[q], f.points[p], f.points[q]));
  }
  return s;
}

std::size_t count_above(const std::vector<double>& log_gamma, double gamma)
{
  return std::size_t(std::count_if(log_gamma.begin(), log_gamma.end(),
                                   [&](double g) { return g > std::log(gamma); }));
}

double largest(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

// gamma as a number, or as exp(x) when it would not be readable.
std::string gamma_text(double log_gamma)
{
  return log_gamma < std::log(1000.) ? fmt(std::exp(log_gamma), 3) : "exp(" + fmt(log_gamma, 1) + ")";
}

std::string above_text(const std::vector<double>& log_gamma, double gamma0)
{
  return std::to_string(count_above(log_gamma, gamma0 * (1 + 1e-9))) + " edges above &#947;&#8320; (+1e-9), " +
         std::to_string(count_above(log_gamma, gamma0 * 1.05)) + " above 1.05 &#947;&#8320;";
}

// One bar chart: bars of width 0.05 over [1, 3] and one bar for gamma > 3;
// counts on a log scale; before on the left half of each bin, after on the right.
void histogram_panel(Svg& svg, double left, double top, double plot_w, double plot_h, const std::string& heading,
                     const std::string& x_label, const std::vector<double>& log_before,
                     const std::vector<double>& log_after, double gamma0)
{
  const double gamma_top = 3, bin = 0.05;
  const int bins = int(std::lround((gamma_top - 1) / bin)) + 1; // the last one: gamma > 3
  auto bin_of = [&](double log_gamma) {
    const double g = std::exp((std::min)(log_gamma, 50.));
    // Bins (1 + i bin, 1 + (i + 1) bin], so that gamma = gamma0 (to rounding) is counted at or below gamma0.
    return g > gamma_top * (1 + 1e-9) ? bins - 1
                                       : (std::max)(0, (std::min)(bins - 2, int(std::ceil((g - 1) / bin - 1e-6)) - 1));
  };
  std::vector<std::size_t> before(bins, 0), after(bins, 0);
  for(double g : log_before)
    ++before[bin_of(g)];
  for(double g : log_after)
    ++after[bin_of(g)];
  const std::size_t most = (std::max)(*std::max_element(before.begin(), before.end()),
                                      *std::max_element(after.begin(), after.end()));
  const double decades = (std::max)(1.0, 1.08 * std::log10(double(most) + 1)); // the top of the y axis
  const double bin_w = plot_w / (bins + 1.5); // the overflow bar stands apart
  auto bar_x = [&](int b) { return left + (b + (b == bins - 1 ? 1.5 : 0.0)) * bin_w; };
  auto y_of = [&](double count) { return top + plot_h - plot_h * std::log10(count + 1) / decades; };

  svg.text(left, top - 14, heading, 14, "start", "bold");
  // Grid lines and the y axis: 0, 1, 10, 100, ... edges (the axis is log(1 + count)).
  for(int d = 0; std::log10(std::pow(10., d) + 1) <= decades; ++d) {
    const double y = y_of(std::pow(10., d));
    svg.line(left, y, left + plot_w, y, "#e4e4e4", 0.8);
    svg.line(left - 5, y, left, y, "#000", 1);
    svg.text(left - 8, y + 4, std::to_string(static_cast<long long>(std::pow(10., d))), 12, "end");
  }
  svg.line(left - 5, top + plot_h, left, top + plot_h, "#000", 1);
  svg.text(left - 8, top + plot_h + 4, "0", 12, "end");
  for(int b = 0; b < bins; ++b) {
    const double x = bar_x(b);
    if(before[b] > 0)
      svg.rect(x + 0.5, y_of(double(before[b])), bin_w / 2 - 0.5, top + plot_h - y_of(double(before[b])),
               before_colour);
    if(after[b] > 0)
      svg.rect(x + bin_w / 2, y_of(double(after[b])), bin_w / 2 - 0.5, top + plot_h - y_of(double(after[b])),
               after_colour);
  }
  // Axes, x ticks, the overflow bin.
  svg.line(left, top, left, top + plot_h, "#000", 1.2);
  svg.line(left, top + plot_h, left + plot_w, top + plot_h, "#000", 1.2);
  for(int i = 0; i <= 8; ++i) {
    const double g = 1 + 0.25 * i, x = left + (g - 1) / bin * bin_w;
    svg.line(x, top + plot_h, x, top + plot_h + 5, "#000", 1);
    svg.text(x, top + plot_h + 19, fmt(g, 2), 12, "middle");
  }
  svg.line(bar_x(bins - 1) + bin_w / 2, top + plot_h, bar_x(bins - 1) + bin_w / 2, top + plot_h + 5, "#000", 1);
  svg.text(bar_x(bins - 1) + bin_w / 2, top + plot_h + 19, "&gt; 3", 12, "middle");
  svg.text(left + plot_w / 2, top + plot_h + 38, x_label, 13, "middle");
  svg.raw("<text transform=\"translate(" + fmt(left - 44) + ' ' + fmt(top + plot_h / 2) +
          ") rotate(-90)\" font-size=\"12\" text-anchor=\"middle\">edges (log scale)</text>");
  const double x0 = left + (gamma0 - 1) / bin * bin_w;
  svg.line(x0, top - 4, x0, top + plot_h, "#000", 1.4, "6 4");
  svg.text(x0 + 6, top + 8, "&#947;&#8320; = " + fmt(gamma0, 2), 13, "start", "bold");
  // The figures.
  double y = top + plot_h + 60;
  svg.rect(left, y - 11, 22, 12, before_colour);
  svg.text(left + 30, y, "before: largest &#947; " + gamma_text(largest(log_before)) + "; " +
                           above_text(log_before, gamma0), 13);
  y += 20;
  svg.rect(left, y - 11, 22, 12, after_colour);
  svg.text(left + 30, y, "after: largest &#947; " + gamma_text(largest(log_after)) + "; " +
                           above_text(log_after, gamma0), 13);
}

bool draw_histogram(const std::string& path, const std::string& title, const std::string& subtitle,
                    const Gamma_summary& s, double gamma0)
{
  const double left = 80, plot_w = 840, plot_h = 230, width = left + plot_w + 40, first = 110;
  const double second = first + plot_h + 150, height = second + plot_h + 150;
  Svg svg(width, height);
  svg.text(width / 2, 28, title, 19, "middle", "bold");
  svg.text(width / 2, 50, subtitle, 13.5, "middle");
  histogram_panel(svg, left, first, plot_w, plot_h,
                  "The measure the seed law bounds: along the pairs of directions it compares on the edge",
                  "max over k of exp(|h<tspan baseline-shift=\"sub\" font-size=\"10\">l,k</tspan> &#8722; "
                  "h<tspan baseline-shift=\"sub\" font-size=\"10\">f,k</tspan>| / L): leader's principal "
                  "directions, follower's directions turned by &#945;",
                  s.law_before, s.law_after, gamma0);
  histogram_panel(svg, left, second, plot_w, plot_h,
                  "The largest directional measure over all directions (no bound claimed)",
                  "max over v of &#947;(v) = exp(|h<tspan baseline-shift=\"sub\" font-size=\"10\">p</tspan>(v) "
                  "&#8722; h<tspan baseline-shift=\"sub\" font-size=\"10\">q</tspan>(v)| / L), "
                  "h(v) = 1 / &#8730;(v&#7488; M v)",
                  s.all_before, s.all_after, gamma0);
  svg.text(left, height - 34,
           "Bins (a, a + 0.05], so that &#947; = &#947;&#8320; falls in (1.45, 1.5]; the last bar collects &#947; "
           "&gt; 3. The y axis is log(1 + number of edges).",
           12, "start", "normal", "#404040");
  svg.text(left, height - 16,
           "&#947;: the seed's eq. 1 and 2 (user manual, the measure along a direction), "
           "computed by examples/Mesh_gradation_figures/draw_metric_ellipses.cpp.",
           12, "start", "normal", "#404040");
  return svg.save(path);
}

// ---------------------------------------------------------------- checks, output

// Every graded tensor symmetric positive definite; the run converged.
bool check(const char* name, const MG::Gradation_report& report, const std::vector<Metric>& after)
{
  bool ok = report.converged;
  if(!report.converged)
    std::cerr << name << ": the gradation did not converge\n";
  for(std::size_t v = 0; v < after.size(); ++v) {
    const std::string problem = kernel.check(after[v]);
    if(!problem.empty()) {
      std::cerr << name << ": the graded metric of vertex " << v << ' ' << problem << "\n";
      ok = false;
    }
  }
  return ok;
}

std::string shell_quoted(const std::string& s)
{
  std::string q = "'";
  for(char c : s)
    q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// An SVG to PNG converter on the PATH, or an empty string.
std::string png_converter()
{
  if(std::system("command -v rsvg-convert > /dev/null 2>&1") == 0)
    return "rsvg-convert";
  if(std::system("command -v convert > /dev/null 2>&1") == 0)
    return "convert";
  return {};
}

void write_png(const std::string& converter, const std::string& svg_path)
{
  const std::string png_path = svg_path.substr(0, svg_path.size() - 4) + ".png";
  const std::string command =
    converter == "rsvg-convert"
      ? "rsvg-convert -b white -o " + shell_quoted(png_path) + ' ' + shell_quoted(svg_path) + " > /dev/null 2>&1"
      : "convert -background white -density 96 " + shell_quoted(svg_path) + ' ' + shell_quoted(png_path) +
          " > /dev/null 2>&1";
  if(std::system(command.c_str()) != 0)
    std::cout << "  (" << converter << " could not convert " << svg_path << "; the SVG is there)\n";
}

} // namespace

int main(int argc, char** argv)
{
  const std::string directory = argc > 1 ? argv[1] : ".";
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if(error) {
    std::cerr << "cannot create " << directory << ": " << error.message() << "\n";
    return EXIT_FAILURE;
  }
  auto out = [&](const char* name) { return (std::filesystem::path(directory) / name).string(); };
  bool ok = true;
  std::vector<std::string> written;
  auto saved = [&](bool success, const std::string& path) {
    if(success)
      written.push_back(path);
    else {
      std::cerr << "cannot write " << path << "\n";
      ok = false;
    }
  };
  const double gamma0 = 1.5;

  // (a) The seed's figure 2 situation.
  const Field arc = grade_on_delaunay(arc_background(), arc_metric, gamma0);
  ok = check("arc field", arc.report, arc.after) && ok;
  const Gamma_summary arc_gamma = gammas(arc);
  {
    std::size_t on_arc = 0, on_arc_changed = 0;
    for(std::size_t v = 0; v < arc.points.size(); ++v)
      if(kernel.decompose(arc.before[v]).aspect_ratio() > 1.5) {
        ++on_arc;
        on_arc_changed += arc.before[v] != arc.after[v];
      }
    saved(draw_field(out("metric_arc_field.svg"), arc, 0.1, gamma0,
                     "The seed's figure 2 situation: a boundary-layer metric along an arc",
                     "sizes 0.004 across and 0.15 along the arc r = 0.6 (within 0.01 of it), 0.2 elsewhere; " +
                       std::to_string(arc.points.size()) + " vertices, " + std::to_string(arc.edges.size()) +
                       " edges",
                     {"Graded, the size across the arc grows by at most L ln &#947;&#8320; along an edge of length L, "
                      "so the ellipses widen step by step away from it and keep its direction:",
                      "the " + std::to_string(on_arc) + " vertices on the arc lead (aspect ratio 37.5) and " +
                        (on_arc_changed == 0 ? std::string("none of them changes")
                                             : std::to_string(on_arc_changed) + " of them change") +
                        ". Modified " + std::to_string(arc.report.modified_vertices) + " of " +
                        std::to_string(arc.points.size()) + " vertices, " +
                        fmt(double(arc.report.edge_visits) / double(arc.report.number_of_edges), 2) +
                        " edge visits per edge."}),
          out("metric_arc_field.svg"));
  }

  // (b) Figures 6 and 7: two vertices, one edge of length 1, L ln(gamma0) = 0.1.
  {
    const Metric P = metric_from(Metric::Identity(), 1.0, 0.1);
    const Metric Q = metric_from(rotation(30), 0.88, 0.8);
    const Pair_run graded = grade_pair(P, Q, MG::parameters::never_coarser(true));
    ok = check("figure 6", graded.report, {graded.P, graded.Q}) && ok;
    // For the annotation only: one visit of the literal law (capped, so not
    // converged by design), and the literal law to convergence.
    const Pair_run one_visit = grade_pair(P, Q, MG::parameters::never_coarser(false).maximum_edge_visits(1));
    const Pair_run literal = grade_pair(P, Q, MG::parameters::never_coarser(false));
    ok = check("figure 6, literal mode", literal.report, {literal.P, literal.Q}) && ok;
    const double alpha = kernel.anisotropy_respect_ratio(10., 1.1);
    saved(draw_pair(out("metric_figure_6.svg"), "The seed's figure 6: the direction and the sizes of Q adjusted",
                    "P: sizes 1.0 along x, 0.1 along y (aspect ratio 10); Q: 0.88 &#215; 0.8 (aspect ratio 1.1) "
                    "turned by 30&#176;; |PQ| = 1, ln &#947;&#8320; = 0.1",
                    P, Q, graded, 0.4, true,
                    {"P leads (the larger aspect ratio) and keeps its directions; Q follows with &#945; = " +
                       fmt(alpha, 5) + " and turns toward P's axes.",
                     "Q's larger-size direction: 30.00&#176; from PQ before, " + fmt(angle_to_x_axis(graded.Q), 2) +
                       "&#176; graded (" + std::to_string(graded.report.edge_visits) + " edge visits). One visit of "
                       "the literal law sets it at " + fmt(angle_to_x_axis(one_visit.Q), 2) + "&#176;,",
                     "the literal law graded to convergence at " + fmt(angle_to_x_axis(literal.Q), 2) +
                       "&#176; (never_coarser(false), " + std::to_string(literal.report.edge_visits) +
                       " edge visits). P stays at " + fmt(angle_to_x_axis(graded.P), 2) + "&#176;.",
                     "Sizes (larger &#215; smaller): P " + sizes_of(P) + " &#8594; " + sizes_of(graded.P) + ", Q " +
                       sizes_of(Q) + " &#8594; " + sizes_of(graded.Q) + " (default mode)."}),
          out("metric_figure_6.svg"));
    std::cout << "figure 6: Q turns from 30 to " << angle_to_x_axis(graded.Q) << " degrees (one literal visit: "
              << angle_to_x_axis(one_visit.Q) << ", literal graded: " << angle_to_x_axis(literal.Q) << ")\n";
  }
  {
    const Metric P = metric_from(Metric::Identity(), 1.0, 0.1);
    const Metric Q = metric_from(Metric::Identity(), 0.1, 1.0);
    const Pair_run graded = grade_pair(P, Q, MG::parameters::never_coarser(true));
    ok = check("figure 7", graded.report, {graded.P, graded.Q}) && ok;
    saved(draw_pair(out("metric_figure_7.svg"), "The seed's figure 7: directions kept, larger sizes reduced",
                    "P: sizes 1.0 along x, 0.1 along y; Q: 0.1 along x, 1.0 along y (equal aspect ratios, "
                    "perpendicular); |PQ| = 1, ln &#947;&#8320; = 0.1",
                    P, Q, graded, 0.4, false,
                    {"Equal aspect ratios: &#945; = " + fmt(kernel.anisotropy_respect_ratio(10., 10.), 2) +
                       ", nothing turns: P's larger size stays at " + fmt(angle_to_x_axis(graded.P), 2) +
                       "&#176; from PQ, Q's at " + fmt(angle_to_x_axis(graded.Q), 2) + "&#176;.",
                     "P's size along x and Q's along y, 1.0, are reduced to 0.1 + L ln &#947;&#8320; = 0.2 (" +
                       std::to_string(graded.report.edge_visits) + " edge visits):",
                     "P " + sizes_of(P) + " &#8594; " + sizes_of(graded.P) + ", Q " + sizes_of(Q) + " &#8594; " +
                       sizes_of(graded.Q) + " (larger &#215; smaller)."}),
          out("metric_figure_7.svg"));
  }

  // (c) Random rotated ellipses on a Delaunay triangulation of 300 points.
  const double random_gamma0 = gamma0;
  const Field random = random_field(random_gamma0);
  ok = check("random field", random.report, random.after) && ok;
  const Gamma_summary random_gamma = gammas(random);
  {
    double smallest_before = 1e300, largest_before = 0, smallest_after = 1e300, largest_after = 0;
    double ratio_before = 0, ratio_after = 0;
    for(std::size_t v = 0; v < random.points.size(); ++v) {
      const auto a = kernel.decompose(random.before[v]), b = kernel.decompose(random.after[v]);
      smallest_before = (std::min)(smallest_before, a.sizes[1]);
      largest_before = (std::max)(largest_before, a.sizes[0]);
      smallest_after = (std::min)(smallest_after, b.sizes[1]);
      largest_after = (std::max)(largest_after, b.sizes[0]);
      ratio_before += a.aspect_ratio() / double(random.points.size());
      ratio_after += b.aspect_ratio() / double(random.points.size());
    }
    saved(draw_field(out("metric_random_field.svg"), random, 0.3, random_gamma0,
                     "Random anisotropic metrics on a Delaunay triangulation",
                     std::to_string(random.points.size()) + " random points in the unit square; at each, sizes in "
                     "[0.005, 0.5], aspect ratio 1 to 10, in a random direction",
                     {"Sizes before: " + fmt(smallest_before, 4) + " to " + fmt(largest_before, 3) + "; after: " +
                        fmt(smallest_after, 4) + " to " + fmt(largest_after, 3) + ". Mean aspect ratio " +
                        fmt(ratio_before, 2) + " before, " + fmt(ratio_after, 2) + " after.",
                      "No size grows (default mode) and the small sizes spread to the neighbours; the intersection that "
                      "ensures it may go slightly below the smallest input size.",
                      "Modified " + std::to_string(random.report.modified_vertices) + " of " +
                        std::to_string(random.points.size()) + " vertices, " +
                        fmt(double(random.report.edge_visits) / double(random.report.number_of_edges), 2) +
                        " edge visits per edge. Ellipses that cross the frame are clipped."}),
          out("metric_random_field.svg"));
  }

  // (d) Histograms of gamma per edge.
  saved(draw_histogram(out("gamma_histogram_arc.svg"), "Gradation measure per edge: the arc field (figure 2 situation)",
                       std::to_string(arc.edges.size()) + " edges; before: the input field; after: graded with "
                       "&#947;&#8320; = " + fmt(gamma0, 2) + " (seed law, default mode)",
                       arc_gamma, gamma0),
        out("gamma_histogram_arc.svg"));
  saved(draw_histogram(out("gamma_histogram_random.svg"), "Gradation measure per edge: the random field",
                       std::to_string(random.edges.size()) + " edges; before: the input field; after: graded with "
                       "&#947;&#8320; = " + fmt(random_gamma0, 2) + " (seed law, default mode)",
                       random_gamma, random_gamma0),
        out("gamma_histogram_random.svg"));

  for(const auto& [name, s] : {std::make_pair("arc", &arc_gamma), std::make_pair("random", &random_gamma)})
    std::cout << name << " field: law's measure: largest before " << gamma_text(largest(s->law_before)) << ", after "
              << gamma_text(largest(s->law_after)) << "; over all directions: largest before "
              << gamma_text(largest(s->all_before)) << ", after " << gamma_text(largest(s->all_after)) << "\n";

  const std::string converter = png_converter();
  for(const std::string& path : written) {
    std::cout << "  wrote " << path << "\n";
    if(!converter.empty())
      write_png(converter, path);
  }
  if(converter.empty())
    std::cout << "  (neither rsvg-convert nor convert found: SVG files only)\n";
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
