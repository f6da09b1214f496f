// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An adaptive sample of a box for a size function: an octree on a grid,
// refined where the function varies, so that a Delaunay background resolves it
// where it matters and stays coarse elsewhere.

#ifndef CGAL_MESH_GRADATION_INTERNAL_ADAPTIVE_BOX_SAMPLE_H
#define CGAL_MESH_GRADATION_INTERNAL_ADAPTIVE_BOX_SAMPLE_H

#include <CGAL/Mesh_gradation/Invalid_input_error.h>

#include <CGAL/Bbox_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace internal {

/// The corners of the leaves of the octree, with the value of `f` there: `cells_per_side` cells per side,
/// a cell split in 8 while `f` (called as f(x, y, z)) varies by more than
/// `relative_variation` over its 3 x 3 x 3 samples, its longest side is more
/// than `cell_to_size_ratio` times the smallest of them, and it is less than
/// `maximum_depth` splits deep. Every value of `f` is computed once. More
/// than `maximum_samples` corners is an error, raised while the octree grows
/// (a steep function sampled finely would otherwise take gigabytes unannounced).
template <class Function>
std::vector<std::pair<std::array<double, 3>, double> > adaptive_box_sample(const CGAL::Bbox_3& box, const Function& f,
                                                       int cells_per_side, double relative_variation,
                                                       double cell_to_size_ratio, int maximum_depth,
                                                       std::size_t maximum_samples)
{
  const char* function_name = "CGAL::Mesh_gradation::make_graded_sizing_field_3";
  if(cells_per_side < 1 || maximum_depth < 0 || maximum_depth > 10 || !(relative_variation > 0) ||
     !(cell_to_size_ratio >= 0) || maximum_samples < 8)
    throw Invalid_input_error(std::string(function_name) +
                                ": Adaptive_sampling needs cells_per_side >= 1, 0 <= maximum_depth <= 10, "
                                "relative_variation > 0, cell_to_size_ratio >= 0 and maximum_samples >= 8",
                              "sampling");
  if(!(box.xmax() > box.xmin() && box.ymax() > box.ymin() && box.zmax() > box.zmin()))
    throw Invalid_input_error(std::string(function_name) + ": the box is empty or flat", "box");

  // Lattice of the finest level: N + 1 points per side.
  const std::uint64_t top = std::uint64_t(1) << maximum_depth;
  const std::uint64_t N = std::uint64_t(cells_per_side) * top;
  const auto key = [N](std::uint64_t i, std::uint64_t j, std::uint64_t k) { return i + (N + 1) * (j + (N + 1) * k); };
  // Lattice points are moved by a deterministic offset of at most 1 % of the
  // finest spacing: an exact lattice is the worst case for Delaunay (8
  // cospherical points per cell, every predicate decided in exact
  // arithmetic); `f` is evaluated where the sample is.
  const auto jitter = [](std::uint64_t k, int axis) {
    std::uint64_t z = k * 3 + std::uint64_t(axis) + 0x9E3779B97F4A7C15ull; // splitmix64
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return 0.01 * (double(z >> 11) / double(std::uint64_t(1) << 53) - 0.5);
  };
  const auto lattice_coordinate = [&](std::uint64_t k, std::uint64_t i, int axis, double lo, double hi) {
    return lo + (hi - lo) * (double(i) + jitter(k, axis)) / double(N);
  };
  const double longest_finest_side =
    (std::max)({box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin()}) / double(N);
  std::unordered_map<std::uint64_t, double> value;
  const auto f_at = [&](std::uint64_t i, std::uint64_t j, std::uint64_t k) {
    const auto found = value.find(key(i, j, k));
    if(found != value.end())
      return found->second;
    const std::uint64_t c = key(i, j, k);
    const double v = f(lattice_coordinate(c, i, 0, box.xmin(), box.xmax()),
                       lattice_coordinate(c, j, 1, box.ymin(), box.ymax()),
                       lattice_coordinate(c, k, 2, box.zmin(), box.zmax()));
    value.emplace(c, v);
    return v;
  };

  // The corners, with repeats (a corner is shared by up to 8 leaves) until
  // they are sorted out, which happens whenever their number doubles, to
  // check the count as the octree grows.
  std::vector<std::uint64_t> corners;
  std::size_t distinct = 0;
  const auto count_corners = [&] {
    std::sort(corners.begin(), corners.end());
    corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
    distinct = corners.size();
    if(distinct > maximum_samples)
      throw Invalid_input_error(std::string(function_name) + ": the adaptive sample of the box exceeds " +
                                  std::to_string(maximum_samples) +
                                  " samples (Adaptive_sampling::maximum_samples): the size function is too steep "
                                  "for this sampling; raise cell_to_size_ratio, lower maximum_depth or "
                                  "cells_per_side, or raise maximum_samples",
                                "sampling");
  };
  struct Cell
  {
    std::uint64_t i, j, k, size;
  };
  std::vector<Cell> stack;
  for(std::uint64_t k = 0; k < N; k += top)
    for(std::uint64_t j = 0; j < N; j += top)
      for(std::uint64_t i = 0; i < N; i += top)
        stack.push_back(Cell{i, j, k, top});
  while(!stack.empty()) {
    const Cell c = stack.back();
    stack.pop_back();
    bool split = false;
    if(c.size > 1) {
      const std::uint64_t h = c.size / 2;
      double smallest = f_at(c.i, c.j, c.k), largest = smallest;
      for(std::uint64_t dk = 0; dk <= c.size; dk += h)
        for(std::uint64_t dj = 0; dj <= c.size; dj += h)
          for(std::uint64_t di = 0; di <= c.size; di += h) {
            const double v = f_at(c.i + di, c.j + dj, c.k + dk);
            smallest = (std::min)(smallest, v);
            largest = (std::max)(largest, v);
          }
      // Not finite or not positive: leave it to the gradation's check, which names the vertex.
      // Once a cell is no larger than the sizes in it, a finer sample would
      // resolve what the mesher cannot see (and a steep layer would cost
      // millions of samples).
      split = smallest > 0 && std::isfinite(largest) && largest / smallest - 1 > relative_variation &&
              longest_finest_side * double(c.size) > cell_to_size_ratio * smallest;
      if(split)
        for(int child = 0; child < 8; ++child)
          stack.push_back(Cell{c.i + (child & 1) * h, c.j + ((child >> 1) & 1) * h, c.k + ((child >> 2) & 1) * h, h});
    }
    if(!split) {
      for(int corner = 0; corner < 8; ++corner)
        corners.push_back(key(c.i + (corner & 1) * c.size, c.j + ((corner >> 1) & 1) * c.size,
                              c.k + ((corner >> 2) & 1) * c.size));
      if(corners.size() > 2 * distinct + 4096)
        count_corners();
    }
  }
  count_corners();
  std::vector<std::pair<std::array<double, 3>, double> > samples;
  samples.reserve(corners.size());
  for(const std::uint64_t c : corners) {
    const std::uint64_t i = c % (N + 1), j = (c / (N + 1)) % (N + 1), k = c / ((N + 1) * (N + 1));
    const std::array<double, 3> x{lattice_coordinate(c, i, 0, box.xmin(), box.xmax()),
                                  lattice_coordinate(c, j, 1, box.ymin(), box.ymax()),
                                  lattice_coordinate(c, k, 2, box.zmin(), box.zmax())};
    samples.emplace_back(x, f_at(i, j, k));
  }
  return samples;
}

} // namespace internal
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_INTERNAL_ADAPTIVE_BOX_SAMPLE_H
