// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Which symmetric 3x3 eigensolver for the metric kernel: Eigen's
// SelfAdjointEigenSolver::compute (tridiagonalisation + implicit QR, what the
// package uses), SelfAdjointEigenSolver::computeDirect (closed form via the
// characteristic polynomial) and a cyclic Jacobi solver (a candidate measured
// against, defined below; not library code).
//
// Input: SPD metrics M = R diag(1/h^2) R^T with a random rotation R
// (normalised Gaussian quaternion) and sizes h = (1, 10^(-a u), 10^(-a)) for
// aspect ratios up to 10^a, a = 0, 2, 4, 6, 8; one matrix in ten has two
// nearly equal eigenvalues (h1 = h2 (1 + 1e-14 u)). Reported: ns per
// decomposition (eigenvalues and eigenvectors; the error check is not timed)
// and the worst relative error of the sizes 1/sqrt(lambda) against h.
//
// Usage: bench_eigensolver [--count N = 100000] [--seed S = 1]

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

/// Cyclic Jacobi for a symmetric D x D matrix: sweeps of plane rotations over
/// every off-diagonal pair until each entry is negligible relative to its
/// diagonal, |a_pq| <= eps sqrt(|a_pp a_qq|) (the criterion that gives small
/// eigenvalues of graded SPD matrices to high relative accuracy). Eigenvalues
/// ascending, as Eigen's, with the eigenvectors as columns.
template <int D>
void jacobi_eigen(const Eigen::Matrix<double, D, D>& M, Eigen::Matrix<double, D, 1>& values,
                  Eigen::Matrix<double, D, D>& vectors)
{
  Eigen::Matrix<double, D, D> A = M;
  Eigen::Matrix<double, D, D> V = Eigen::Matrix<double, D, D>::Identity();
  const double eps = std::numeric_limits<double>::epsilon();
  for(int sweep = 0; sweep < 50; ++sweep) {
    bool rotated = false;
    for(int p = 0; p < D; ++p)
      for(int q = p + 1; q < D; ++q) {
        const double apq = A(p, q);
        if(apq == 0)
          continue;
        if(std::abs(apq) <= eps * std::sqrt(std::abs(A(p, p) * A(q, q)))) {
          A(p, q) = A(q, p) = 0;
          continue;
        }
        rotated = true;
        // The rotation that annihilates A(p, q): t = tan(phi), the smaller root.
        const double theta = (A(q, q) - A(p, p)) / (2 * apq);
        const double t = std::abs(theta) > 1e150
                           ? 1 / (2 * theta)
                           : (theta >= 0 ? 1 : -1) / (std::abs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        A(p, p) -= t * apq;
        A(q, q) += t * apq;
        A(p, q) = A(q, p) = 0;
        for(int r = 0; r < D; ++r) {
          if(r != p && r != q) {
            const double arp = A(r, p), arq = A(r, q);
            A(r, p) = A(p, r) = c * arp - s * arq;
            A(r, q) = A(q, r) = s * arp + c * arq;
          }
          const double vrp = V(r, p), vrq = V(r, q);
          V(r, p) = c * vrp - s * vrq;
          V(r, q) = s * vrp + c * vrq;
        }
      }
    if(!rotated)
      break;
  }
  // Sort ascending (selection sort: D is tiny).
  for(int i = 0; i < D; ++i)
    values[i] = A(i, i);
  vectors = V;
  for(int i = 0; i < D; ++i) {
    int k = i;
    for(int j = i + 1; j < D; ++j)
      if(values[j] < values[k])
        k = j;
    if(k != i) {
      std::swap(values[i], values[k]);
      vectors.col(i).swap(vectors.col(k));
    }
  }
}

int main(int argc, char** argv)
{
  int count = 100000;
  unsigned seed = 1;
  for(int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if(a == "--count")
      count = std::atoi(argv[i + 1]);
    else if(a == "--seed")
      seed = unsigned(std::atol(argv[i + 1]));
    else
      argc = 0;
  }
  if(argc % 2 == 0 || count < 1) {
    std::fprintf(stderr, "usage: %s [--count N = 100000] [--seed S = 1]\n", argv[0]);
    return 2;
  }

  std::mt19937 rng(seed);
  std::normal_distribution<double> gaussian;
  std::uniform_real_distribution<double> uniform(0, 1);
  const char* names[3] = {"Eigen compute (QR)", "Eigen computeDirect", "cyclic Jacobi"};
  std::printf("%d matrices per aspect ratio; ns per decomposition / worst relative error of the sizes\n\n",
              count);
  std::printf("| aspect ratio up to | %s | %s | %s |\n|---|---|---|---|\n", names[0], names[1], names[2]);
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

    double ns[3], error[3];
    std::vector<V3> values(count);
    for(int method = 0; method < 3; ++method) {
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
        } else {
          jacobi_eigen<3>(metrics[i], values[i], vectors);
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
    std::printf("| 1e%.0f | %.0f ns / %.2e | %.0f ns / %.2e | %.0f ns / %.2e |\n", log_ratio, ns[0], error[0],
                ns[1], error[1], ns[2], error[2]);
  }
  return EXIT_SUCCESS;
}
