// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The symmetric 3x3 eigensolvers of the metric kernel, and one it does not use:
// Eigen's SelfAdjointEigenSolver::compute (tridiagonalisation + implicit QR,
// the kernel's first try), SelfAdjointEigenSolver::computeDirect (closed form
// via the characteristic polynomial, not used), the library's cyclic Jacobi
// solver in long double (internal::Wide_jacobi_eigen, the kernel's fallback
// beyond aspect ratios of about 1e6), and the kernel's whole decompose()
// (QR, then Jacobi where QR loses the small eigenvalues).
//
// Input: SPD metrics M = R diag(1/h^2) R^T with a random rotation R
// (normalised Gaussian quaternion) and sizes h = (1, 10^(-a u), 10^(-a)) for
// aspect ratios up to 10^a, a = 0, 2, 4, 6, 8; one matrix in ten has two
// nearly equal eigenvalues (h1 = h2 (1 + 1e-14 u)). Reported: ns per
// decomposition (eigenvalues and eigenvectors; the error check is not timed)
// and the worst relative error of the sizes 1/sqrt(lambda) against h.
//
// Usage: bench_eigensolver [--count N = 100000] [--seed S = 1]

#include "command_line.h"

#include <CGAL/Mesh_gradation/Eigen_metric_kernel.h>

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

typedef Eigen::Matrix3d M3;
typedef Eigen::Vector3d V3;

int main(int argc, char** argv)
{
  int count = 100000;
  unsigned seed = 1;
  measurement::Command_line(argc, argv, "[--count N = 100000] [--seed S = 1]")
    .option("--count", count)
    .option("--seed", seed)
    .parse()
    .require(count >= 1, "--count must be at least 1");

  std::mt19937 rng(seed);
  std::normal_distribution<double> gaussian;
  std::uniform_real_distribution<double> uniform(0, 1);
  const int methods = 4;
  const char* names[methods] = {"Eigen compute (QR)", "Eigen computeDirect", "library Jacobi (long double)",
                                "Eigen_metric_kernel::decompose"};
  const CGAL::Mesh_gradation::Eigen_metric_kernel<double, 3> kernel;
  std::printf("%d matrices per aspect ratio; ns per decomposition / worst relative error of the sizes\n\n",
              count);
  std::printf("| aspect ratio up to | %s | %s | %s | %s |\n|---|---|---|---|---|\n", names[0], names[1], names[2],
              names[3]);
  for(double log_ratio : {0.0, 2.0, 4.0, 6.0, 8.0}) {
    std::vector<M3> metrics;
    std::vector<V3> sizes; // sorted decreasing: the order of 1/sqrt(ascending eigenvalues)
    metrics.reserve(count);
    sizes.reserve(count);
    for(int i = 0; i < count; ++i) {
      const double qw = gaussian(rng), qx = gaussian(rng), qy = gaussian(rng), qz = gaussian(rng);
      const M3 R = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
      V3 h(1, std::pow(10., -log_ratio * uniform(rng)), std::pow(10., -log_ratio));
      if(i % 10 == 0)
        h[1] = h[2] * (1 + 1e-14 * uniform(rng));
      const M3 M = R * h.cwiseProduct(h).cwiseInverse().asDiagonal() * R.transpose();
      metrics.push_back(0.5 * (M + M.transpose()));
      std::sort(h.data(), h.data() + 3, std::greater<double>());
      sizes.push_back(h);
    }

    double ns[methods], error[methods];
    std::vector<V3> values(count);
    for(int method = 0; method < methods; ++method) {
      double sink = 0; // keeps the eigenvectors alive
      const auto start = std::chrono::steady_clock::now();
      for(int i = 0; i < count; ++i) {
        M3 vectors;
        if(method == 0) {
          Eigen::SelfAdjointEigenSolver<M3> solver(metrics[i]);
          values[i] = solver.eigenvalues();
          vectors = solver.eigenvectors();
        } else if(method == 1) {
          Eigen::SelfAdjointEigenSolver<M3> solver;
          solver.computeDirect(metrics[i]);
          values[i] = solver.eigenvalues();
          vectors = solver.eigenvectors();
        } else if(method == 2) {
          const CGAL::Mesh_gradation::internal::Wide_jacobi_eigen<M3> solver(metrics[i]);
          values[i] = solver.eigenvalues;
          vectors = solver.eigenvectors;
        } else {
          // Sizes, decreasing: as eigenvalues, increasing, 1 / h^2.
          const auto spectral = kernel.decompose(metrics[i]);
          values[i] = spectral.sizes.cwiseProduct(spectral.sizes).cwiseInverse();
          vectors = spectral.frame;
        }
        sink += vectors(0, 0);
      }
      ns[method] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / count * 1e9;
      if(sink == 42.4242)
        std::printf(" ");
      error[method] = 0;
      for(int i = 0; i < count; ++i)
        for(int k = 0; k < 3; ++k) {
          const double hk = values[i][k] > 0 ? 1 / std::sqrt(values[i][k]) : 0; // 0: error 1
          error[method] = (std::max)(error[method], std::abs(hk - sizes[i][k]) / sizes[i][k]);
        }
    }
    std::printf("| 1e%.0f |", log_ratio);
    for(int method = 0; method < methods; ++method)
      std::printf(" %.0f ns / %.2e |", ns[method], error[method]);
    std::printf("\n");
  }
  return EXIT_SUCCESS;
}
