// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// gmsh as a client: a size field graded on a gmsh mesh, then given back to gmsh
// as its background mesh. The pipeline, with data/gmsh_layer.geo (the unit square):
//
//   1. gmsh gmsh_layer.geo -2 -format mesh -o background.mesh             (coarse mesh)
//   2. gmsh_background_field grade background.mesh .                        (this program)
//   3. gmsh gmsh_layer.geo -2 -setnumber view_only 1 -bgm graded_size.msh -format mesh -o graded.mesh
//
// The size field has a thin layer: 0.004 within 0.01 of a circle, 0.05
// elsewhere. The background mesh (size 0.01) samples it: its vertices in the
// layer carry 0.004, their neighbours 0.05, a jump within one edge. gmsh, which
// refines where its samples of the interpolated field ask for it, misses such a
// narrow dip and leaves the layer nearly empty. Graded, the small size spreads
// to the neighbours with a growth of ln(gamma0) per unit length, and gmsh follows
// it. Step 2 writes both fields (raw_size.msh and graded_size.msh) so that step
// 3 can be run with each; `check` then compares the two results.
//
// Usage:
//   gmsh_background_field grade <background.mesh> <output directory> [gamma0 = 1.5]
//   gmsh_background_field check <background.mesh> <remeshed with raw_size.msh>
//                               <remeshed with graded_size.msh> [gamma0 = 1.5]
// `check` exits with 1 if the graded field's mesh does not resolve the layer or
// does not follow the graded field (see the thresholds below).

#include <CGAL/Mesh_gradation.h>
#include <CGAL/Mesh_gradation/IO/Medit.h>
#include <CGAL/Mesh_gradation/IO/Medit_mesh.h>
#include <CGAL/Mesh_gradation/IO/write_gmsh_msh.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <exception>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
namespace MIO = CGAL::Mesh_gradation::IO;

// The layer: within `layer_half_width` of the circle of radius 0.3 around (0.5, 0.5).
const double layer_size = 0.004, coarse_size = 0.05, layer_half_width = 0.01;

double distance_to_circle(const std::array<double, 3>& p)
{
  return std::abs(std::hypot(p[0] - 0.5, p[1] - 0.5) - 0.3);
}

double raw_size(const std::array<double, 3>& p)
{
  return distance_to_circle(p) <= layer_half_width ? layer_size : coarse_size;
}

std::vector<double> raw_field(const MIO::Medit_mesh& background)
{
  std::vector<double> sizes;
  for(const auto& p : background.points)
    sizes.push_back(raw_size(p));
  return sizes;
}

std::vector<double> graded_field(const MIO::Medit_mesh& background, double gamma0)
{
  std::vector<double> sizes = raw_field(background);
  MG::grade_size_field(background, boost::make_iterator_property_map(sizes.begin(), boost::identity_property_map()),
                       MG::parameters::gradation_ratio(gamma0));
  return sizes;
}

// The field interpolated linearly in the background's triangles, as gmsh does with a
// background view; triangles are found through a uniform grid of buckets.
class Triangle_interpolation
{
public:
  Triangle_interpolation(const MIO::Medit_mesh& m, const std::vector<double>& values) : mesh_(m), values_(values)
  {
    for(const auto& p : m.points)
      for(int k = 0; k < 2; ++k) {
        lo_[k] = (std::min)(lo_[k], p[k]);
        hi_[k] = (std::max)(hi_[k], p[k]);
      }
    n_ = std::size_t(std::sqrt(double(m.triangles.size()))) + 1;
    buckets_.resize(n_ * n_);
    for(std::size_t t = 0; t < m.triangles.size(); ++t) {
      std::array<std::size_t, 2> a{n_, n_}, b{0, 0};
      for(std::size_t v : m.triangles[t].vertices)
        for(int k = 0; k < 2; ++k) {
          a[k] = (std::min)(a[k], cell(m.points[v][k], k));
          b[k] = (std::max)(b[k], cell(m.points[v][k], k));
        }
      for(std::size_t i = a[0]; i <= b[0]; ++i)
        for(std::size_t j = a[1]; j <= b[1]; ++j)
          buckets_[i * n_ + j].push_back(t);
    }
  }

  // The value at (x, y); a point just outside every triangle (rounding on the boundary)
  // takes the value of the triangle of its bucket it is least outside of.
  double operator()(double x, double y) const
  {
    double best_inside = -1e300, best_value = 0;
    for(std::size_t t : buckets_[cell(x, 0) * n_ + cell(y, 1)]) {
      const auto& v = mesh_.triangles[t].vertices;
      const auto &p = mesh_.points[v[0]], &q = mesh_.points[v[1]], &r = mesh_.points[v[2]];
      const double det = (q[0] - p[0]) * (r[1] - p[1]) - (r[0] - p[0]) * (q[1] - p[1]);
      const double b1 = ((x - p[0]) * (r[1] - p[1]) - (r[0] - p[0]) * (y - p[1])) / det;
      const double b2 = ((q[0] - p[0]) * (y - p[1]) - (x - p[0]) * (q[1] - p[1])) / det;
      const double b0 = 1 - b1 - b2, inside = (std::min)({b0, b1, b2});
      if(inside > best_inside) {
        best_inside = inside;
        best_value = b0 * values_[v[0]] + b1 * values_[v[1]] + b2 * values_[v[2]];
      }
      if(inside >= 0)
        break;
    }
    return best_value;
  }

private:
  std::size_t cell(double c, int k) const
  {
    const double s = (c - lo_[k]) / (hi_[k] - lo_[k]) * double(n_);
    return std::size_t((std::min)((std::max)(s, 0.), double(n_ - 1)));
  }

  const MIO::Medit_mesh& mesh_;
  const std::vector<double>& values_;
  std::array<double, 2> lo_{1e300, 1e300}, hi_{-1e300, -1e300};
  std::size_t n_ = 1;
  std::vector<std::vector<std::size_t> > buckets_;
};

std::size_t vertices_in_layer(const MIO::Medit_mesh& m)
{
  return std::size_t(std::count_if(m.points.begin(), m.points.end(), [](const std::array<double, 3>& p) {
    return distance_to_circle(p) <= layer_half_width;
  }));
}

// Each edge's length over the field at its midpoint, sorted.
std::vector<double> length_over_size(const MIO::Medit_mesh& m, const Triangle_interpolation& size)
{
  std::vector<double> ratios;
  for(const auto& e : MIO::unique_edges(m)) {
    const auto &p = m.points[e[0]], &q = m.points[e[1]];
    ratios.push_back(std::hypot(q[0] - p[0], q[1] - p[1]) / size((p[0] + q[0]) / 2, (p[1] + q[1]) / 2));
  }
  std::sort(ratios.begin(), ratios.end());
  return ratios;
}

double quantile(const std::vector<double>& sorted, double q)
{
  return sorted[std::size_t(q * double(sorted.size() - 1))];
}

double share_within(const std::vector<double>& sorted, double lo, double hi)
{
  const auto a = std::lower_bound(sorted.begin(), sorted.end(), lo);
  const auto b = std::upper_bound(sorted.begin(), sorted.end(), hi);
  return double(b - a) / double(sorted.size());
}

int grade(const std::string& background_file, const std::string& output_directory, double gamma0)
{
  MIO::Medit_mesh background;
  MIO::read_medit_mesh(background_file, background);
  const std::vector<double> raw = raw_field(background), graded = graded_field(background, gamma0);
  MIO::write_gmsh_msh(output_directory + "/raw_size.msh", background, raw, "raw size");
  MIO::write_gmsh_msh(output_directory + "/graded_size.msh", background, graded, "graded size");
  std::cout << "background: " << background.points.size() << " vertices, " << background.triangles.size()
            << " triangles, " << vertices_in_layer(background) << " vertices in the layer\n"
            << "wrote " << output_directory << "/raw_size.msh and " << output_directory
            << "/graded_size.msh (gamma0 = " << gamma0 << ")\n";
  return 0;
}

int check(const std::string& background_file, const std::string& raw_file, const std::string& graded_file,
          double gamma0)
{
  MIO::Medit_mesh background, raw_mesh, graded_mesh;
  MIO::read_medit_mesh(background_file, background);
  MIO::read_medit_mesh(raw_file, raw_mesh);
  MIO::read_medit_mesh(graded_file, graded_mesh);
  const std::vector<double> raw = raw_field(background), graded = graded_field(background, gamma0);

  // A mesh that resolves the layer has about area / (sqrt(3)/4 h^2) / 2 vertices in it
  // (equilateral triangles of side h, two triangles per vertex).
  const double layer_area = 2 * 3.14159265358979 * 0.3 * 2 * layer_half_width;
  const double resolved = layer_area / (std::sqrt(3.) / 2 * layer_size * layer_size);
  const std::size_t in_raw = vertices_in_layer(raw_mesh), in_graded = vertices_in_layer(graded_mesh);
  std::cout << "vertices in the layer: " << in_raw << " (raw field), " << in_graded << " (graded field), "
            << std::lround(resolved) << " (equilateral mesh of size " << layer_size << ")\n"
            << "vertices in all: " << raw_mesh.points.size() << " (raw field), " << graded_mesh.points.size()
            << " (graded field)\n";

  const Triangle_interpolation graded_size(background, graded), raw_size_at(background, raw);
  const std::vector<double> r = length_over_size(graded_mesh, graded_size);
  const std::vector<double> r_raw = length_over_size(raw_mesh, raw_size_at);
  std::cout << std::setprecision(3) << "edge length / size of its field at the midpoint:\n"
            << "  graded field: median " << quantile(r, 0.5) << ", 5% " << quantile(r, 0.05) << ", 95% "
            << quantile(r, 0.95) << ", within [0.5, 1.5]: " << 100 * share_within(r, 0.5, 1.5) << "% of "
            << r.size() << " edges\n"
            << "  raw field:    median " << quantile(r_raw, 0.5) << ", 5% " << quantile(r_raw, 0.05) << ", 95% "
            << quantile(r_raw, 0.95) << ", within [0.5, 1.5]: " << 100 * share_within(r_raw, 0.5, 1.5) << "% of "
            << r_raw.size() << " edges\n";

  // The thresholds: the graded field's mesh has at least three quarters of the vertices of
  // a resolved layer, and four times those of the raw field's; its edges follow the graded
  // field: median length within 20 % of the size, the 5 % and 95 % quantiles within
  // [0.6, 1.4], and 99 % of the edges within [0.5, 1.5].
  bool ok = true;
  auto require = [&ok](bool c, const char* what) {
    if(!c) {
      std::cerr << "gmsh_background_field check: " << what << '\n';
      ok = false;
    }
  };
  require(double(in_graded) >= 0.75 * resolved, "the graded field's mesh does not resolve the layer");
  require(in_graded >= 4 * in_raw, "the graded field's mesh has fewer than 4 times the raw field's layer vertices");
  require(std::abs(quantile(r, 0.5) - 1) <= 0.2, "the median edge length is not within 20 % of the graded size");
  require(quantile(r, 0.05) >= 0.6 && quantile(r, 0.95) <= 1.4,
          "the 5 % and 95 % quantiles of edge length / graded size are not within [0.6, 1.4]");
  require(share_within(r, 0.5, 1.5) >= 0.99,
          "fewer than 99 % of the edges are within [0.5, 1.5] of the graded size");
  std::cout << (ok ? "check passed\n" : "check FAILED\n");
  return ok ? 0 : 1;
}

int main(int argc, char** argv)
{
  const std::string usage = "Usage: gmsh_background_field grade <background.mesh> <output directory> [gamma0]\n"
                            "       gmsh_background_field check <background.mesh> <raw remesh.mesh> "
                            "<graded remesh.mesh> [gamma0]\n";
  const std::string command = argc > 1 ? argv[1] : "";
  const int gamma_at = command == "grade" ? 4 : 5;
  if((command != "grade" && command != "check") || argc < gamma_at || argc > gamma_at + 1) {
    std::cerr << usage;
    return 2;
  }
  char* end = nullptr;
  const double gamma0 = argc > gamma_at ? std::strtod(argv[gamma_at], &end) : 1.5;
  if(argc > gamma_at && (*end != '\0' || !(gamma0 > 1))) {
    std::cerr << "gmsh_background_field: gamma0 must be a number > 1, got " << argv[gamma_at] << '\n' << usage;
    return 2;
  }
  try {
    return command == "grade" ? grade(argv[2], argv[3], gamma0) : check(argv[2], argv[3], argv[4], gamma0);
  } catch(const std::exception& e) {
    std::cerr << "gmsh_background_field: " << e.what() << '\n';
    return 1;
  }
}
