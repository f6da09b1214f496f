// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The random tensor field the tensor benchmarks share, so that their figures
// are of the same field.

#ifndef MESH_GRADATION_BENCHMARK_RANDOM_FIELDS_H
#define MESH_GRADATION_BENCHMARK_RANDOM_FIELDS_H

#include <Eigen/Dense>

#include <cstddef>
#include <random>
#include <vector>

/// n randomly rotated ellipsoids: sizes h, h (1 + 4a), h (1 + 20b), h uniform in
/// [0.01, 0.11], a and b uniform in [0, 1), along a random rotation
/// (normalised Gaussian quaternion), by vertex number.
inline std::vector<Eigen::Matrix3d> ellipsoid_field(std::size_t n, unsigned seed)
{
  typedef Eigen::Matrix3d Metric;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0, 1);
  std::normal_distribution<double> gaussian;
  std::vector<Metric> M(n);
  for(std::size_t i = 0; i < n; ++i) {
    const double h = 0.01 + 0.1 * uniform(rng);
    const double a = uniform(rng), b = uniform(rng);
    const Eigen::Vector3d size(h, h * (1 + 4 * a), h * (1 + 20 * b));
    const double qw = gaussian(rng), qx = gaussian(rng), qy = gaussian(rng), qz = gaussian(rng);
    const Metric R = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
    const Metric S = R * size.cwiseProduct(size).cwiseInverse().asDiagonal() * R.transpose();
    M[i] = 0.5 * (S + S.transpose());
  }
  return M;
}

#endif // MESH_GRADATION_BENCHMARK_RANDOM_FIELDS_H
