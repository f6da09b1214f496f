// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Small tensor constructions shared by the tests.

#ifndef MESH_GRADATION_TEST_TENSOR_HELPERS_H
#define MESH_GRADATION_TEST_TENSOR_HELPERS_H

#include <Eigen/Dense>

#include <cmath>
#include <random>
#include <vector>

namespace tensor_helpers {

const double pi = 3.14159265358979323846;

inline Eigen::Matrix2d rotation_2(double degrees)
{
  const double t = degrees * pi / 180;
  Eigen::Matrix2d R;
  R << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
  return R;
}

/// A uniformly random rotation (normalised Gaussian quaternion).
inline Eigen::Matrix3d random_rotation(std::mt19937& rng)
{
  std::normal_distribution<double> g;
  return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
}

/// R diag(1 / h_i^2) R^T, symmetrised.
template <int D>
Eigen::Matrix<double, D, D> metric_from(const Eigen::Matrix<double, D, D>& R, const Eigen::Matrix<double, D, 1>& h)
{
  Eigen::Matrix<double, D, D> M = R * h.cwiseProduct(h).cwiseInverse().asDiagonal() * R.transpose();
  return (M + M.transpose()) / 2;
}

/// n random ellipsoids: smallest size h = smallest + range u, the others
/// h (1 + 4 u') and h (1 + 20 u''), along a random rotation (u, u', u'' uniform in [0, 1)).
inline std::vector<Eigen::Matrix3d> random_ellipsoid_field(std::size_t n, std::mt19937& rng, double smallest,
                                                           double range)
{
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Eigen::Matrix3d> M;
  for(std::size_t i = 0; i < n; ++i) {
    const double h = smallest + range * u(rng);
    M.push_back(metric_from<3>(random_rotation(rng), Eigen::Vector3d(h, h * (1 + 4 * u(rng)), h * (1 + 20 * u(rng)))));
  }
  return M;
}

/// Random axis-aligned sizes: mostly coarse, a few small sources.
inline Eigen::Vector3d random_sizes(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(0, 1);
  Eigen::Vector3d h;
  for(int i = 0; i < 3; ++i)
    h[i] = u(rng) < 0.08 ? 0.003 + 0.01 * u(rng) : 0.1 + 0.4 * u(rng);
  return h;
}

} // namespace tensor_helpers

#endif // MESH_GRADATION_TEST_TENSOR_HELPERS_H
