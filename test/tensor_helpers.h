// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Small tensor constructions shared by the tests.

#ifndef MESH_GRADATION_TEST_TENSOR_HELPERS_H
#define MESH_GRADATION_TEST_TENSOR_HELPERS_H

#include <Eigen/Dense>

#include <cmath>
#include <random>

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
