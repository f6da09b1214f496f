// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Eigen_metric_kernel against hand-worked values: spectral form, directional
// sizes, shape classes, anisotropy respect ratio (eq. 9), pairing (figure 8),
// spheroid completion (figure 9), blending (eq. 10), intersection, log-Euclidean
// interpolation, and the validity check.

#include "test_harness.h"
#include "tensor_helpers.h"
#include "fuzz/invariant_checks.h"

#include <CGAL/Mesh_gradation/Eigen_metric_kernel.h>

#include <cmath>
#include <random>

namespace MG = CGAL::Mesh_gradation;
typedef MG::Eigen_metric_kernel<double, 2> K2;
typedef MG::Eigen_metric_kernel<double, 3> K3;

namespace {

using tensor_helpers::pi;
using tensor_helpers::random_rotation;
using tensor_helpers::rotation_2;
using tensor_helpers::metric_from;


} // namespace

TEST_CASE("decompose and compose: sizes sorted decreasingly, round trip")
{
  const K3 k;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix3d M = R * Eigen::Vector3d(1 / 0.04, 1 / 1.0, 1 / 0.25).asDiagonal() * R.transpose();
  const K3::Spectral_form s = k.decompose(M);
  CHECK_CLOSE(s.sizes[0], 1.0, 1e-14);
  CHECK_CLOSE(s.sizes[1], 0.5, 1e-14);
  CHECK_CLOSE(s.sizes[2], 0.2, 1e-14);
  CHECK_CLOSE(std::abs(s.frame.col(0).dot(R.col(1))), 1.0, 1e-14); // size 1 is along R's second column
  CHECK((k.compose(s) - M).norm() < 1e-13 * M.norm());
  CHECK_CLOSE(s.aspect_ratio(), 5.0, 1e-14);
}

TEST_CASE("directional size (eq. 2)")
{
  const K2 k;
  Eigen::Matrix2d M;
  M << 1 / 4.0, 0, 0, 1; // size 2 along x, 1 along y
  CHECK_CLOSE(k.directional_size(M, Eigen::Vector2d(1, 0)), 2.0, 1e-15);
  CHECK_CLOSE(k.directional_size(M, Eigen::Vector2d(0, 1)), 1.0, 1e-15);
  // along the diagonal: 1 / sqrt((1/4 + 1) / 2) = 1.264911...
  const Eigen::Vector2d d = Eigen::Vector2d(1, 1).normalized();
  CHECK_CLOSE(k.directional_size(M, d), 1.2649110640673518, 1e-15);
  CHECK_CLOSE(k.directional_size(k.decompose(M), d), 1.2649110640673518, 1e-14);
}

TEST_CASE("shape classes with tolerance, and snapping to the smaller size")
{
  const K3 k;
  const double tau = 1e-6;
  auto classify = [&](double a, double b, double c) {
    return k.classify(k.decompose(Eigen::Vector3d(1 / (a * a), 1 / (b * b), 1 / (c * c)).asDiagonal()), tau);
  };
  auto iso = classify(1, 1 + 1e-7, 1 + 5e-7);
  CHECK(iso.shape == MG::Shape_class::isotropic);
  CHECK(iso.sizes[0] == iso.sizes[2]);
  CHECK_CLOSE(iso.sizes[0], 1.0, 1e-15); // the smallest size
  CHECK(iso.aspect_ratio() == 1.0);
  // (2, 1 + 1e-8, 1): the plane is {1, 1 + 1e-8}, snapped to 1, the axis has size 2.
  auto prolate = classify(1, 1 + 1e-8, 2);
  CHECK(prolate.shape == MG::Shape_class::spheroid);
  CHECK(prolate.axis == 0);
  CHECK_CLOSE(prolate.plane_size(), 1.0, 1e-15);
  CHECK(prolate.sizes[1] == prolate.sizes[2]);
  CHECK_CLOSE(std::abs(prolate.frame.col(prolate.axis)[2]), 1.0, 1e-15);
  // (3, 3 - 1e-6 * 3 / 2, 1): the plane is the two large sizes, the axis the small one.
  auto oblate = classify(3, 3 * (1 - 5e-7), 1);
  CHECK(oblate.shape == MG::Shape_class::spheroid);
  CHECK(oblate.axis == 2);
  CHECK_CLOSE(oblate.plane_size(), 3 * (1 - 5e-7), 1e-15);
  auto general = classify(1, 2, 3);
  CHECK(general.shape == MG::Shape_class::ellipsoid);
  CHECK(general.axis == -1);
  // In 2D every anisotropic metric is an "ellipsoid".
  const K2 k2;
  CHECK(k2.classify(k2.decompose(Eigen::Vector2d(1, 4).asDiagonal()), tau).shape == MG::Shape_class::ellipsoid);
}

TEST_CASE("anisotropy respect ratio (eq. 9)")
{
  const K3 k;
  CHECK_CLOSE(k.anisotropy_respect_ratio(10, 1.1), 0.1 * 10 / (9 * 1.1), 1e-15); // figure 6: 0.10101
  CHECK_CLOSE(k.anisotropy_respect_ratio(4, 2), 2.0 / 3.0, 1e-15);
  CHECK(k.anisotropy_respect_ratio(10, 1) == 0.0);
  CHECK(k.anisotropy_respect_ratio(7, 7) == 1.0);
}

TEST_CASE("pairing of figure 8: smallest largest angle, signs flipped")
{
  const K2 k;
  // Leader: the axes. Follower: rotated by 60 degrees. e_l1 is 60 deg from
  // e_f1 but 30 deg from e_f2, so the pairs are (e_l1, -e_f2), (e_l2, e_f1).
  const Eigen::Matrix2d L = Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d F = rotation_2(60);
  std::array<int, 2> perm;
  const Eigen::Matrix2d P = k.pair_directions(L, F, &perm);
  CHECK(perm[0] == 1 && perm[1] == 0);
  CHECK((P.col(0) - Eigen::Vector2d(std::sqrt(3.) / 2, -0.5)).norm() < 1e-15);
  CHECK((P.col(1) - Eigen::Vector2d(0.5, std::sqrt(3.) / 2)).norm() < 1e-15);
  // Rotated by 20 degrees: identity pairing, no flip; by 160: identity, both flipped.
  const Eigen::Matrix2d Q = k.pair_directions(L, rotation_2(160), &perm);
  CHECK(perm[0] == 0 && perm[1] == 1);
  CHECK(Q.col(0).dot(L.col(0)) > 0 && Q.col(1).dot(L.col(1)) > 0);
  // 3D: a permuted, sign-flipped frame is matched back exactly.
  const K3 k3;
  Eigen::Matrix3d G;
  G.col(0) = -Eigen::Vector3d::UnitY();
  G.col(1) = Eigen::Vector3d::UnitZ();
  G.col(2) = -Eigen::Vector3d::UnitX();
  CHECK((k3.pair_directions(Eigen::Matrix3d::Identity(), G) - Eigen::Matrix3d::Identity()).norm() == 0);
}

TEST_CASE("figure 9: spheroid completion by projection, closest orthonormal pair")
{
  const K3 k;
  // Ellipsoid frame: the axes turned by 10 degrees about z. The spheroid's
  // axis x pairs with the turned x; the turned y projects onto the y axis.
  const Eigen::Matrix3d E = Eigen::AngleAxisd(10 * pi / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  int axis_column = -1;
  const Eigen::Matrix3d C = k.complete_spheroid_frame(Eigen::Vector3d::UnitX(), E, &axis_column);
  CHECK(axis_column == 0);
  CHECK((C - Eigen::Matrix3d::Identity()).norm() < 1e-15);
  // A general case: the projections are not orthogonal; the result is
  // orthonormal, keeps the axis, lies in the plane, and is the polar factor of
  // the projections U (W^T U symmetric positive definite).
  std::mt19937 rng(5);
  for(int t = 0; t < 100; ++t) {
    const Eigen::Matrix3d F = random_rotation(rng);
    const Eigen::Vector3d a = random_rotation(rng).col(0);
    const Eigen::Matrix3d W = k.complete_spheroid_frame(a, F, &axis_column);
    CHECK((W.transpose() * W - Eigen::Matrix3d::Identity()).norm() < 1e-14);
    CHECK(std::abs(std::abs(W.col(axis_column).dot(a)) - 1) < 1e-15);
    Eigen::Matrix2d S;
    int r = 0;
    Eigen::Matrix<double, 3, 2> U, W2;
    for(int j = 0; j < 3; ++j)
      if(j != axis_column) {
        U.col(r) = F.col(j) - a.dot(F.col(j)) * a;
        W2.col(r++) = W.col(j);
      }
    S = W2.transpose() * U;
    CHECK(std::abs(S(0, 1) - S(1, 0)) < 1e-14);
    CHECK(S.determinant() > 0 && S.trace() > 0);
    CHECK(std::abs(W2.col(0).dot(a)) < 1e-15 && std::abs(W2.col(1).dot(a)) < 1e-15);
  }
}

TEST_CASE("two spheroids 45 degrees or more apart complete each other")
{
  const K3 k;
  const auto frames = k.complete_spheroid_pair(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ());
  // first: (x, projection of z on x's plane = z, x cross z = -y); second: (x, z, ...)
  CHECK((frames.first.col(0) - Eigen::Vector3d::UnitX()).norm() == 0);
  CHECK((frames.first.col(1) - Eigen::Vector3d::UnitZ()).norm() == 0);
  CHECK((frames.second.col(0) - Eigen::Vector3d::UnitX()).norm() == 0);
  CHECK((frames.second.col(1) - Eigen::Vector3d::UnitZ()).norm() == 0);
  CHECK(frames.first.col(2).dot(frames.second.col(2)) > 0.999999);
}

TEST_CASE("blending (eq. 10) gives orthonormal frames; figure 6 turns by 2.93 degrees")
{
  const K3 k;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for(int t = 0; t < 200; ++t) {
    const Eigen::Matrix3d L = random_rotation(rng);
    const Eigen::Matrix3d F = k.pair_directions(L, random_rotation(rng));
    const Eigen::Matrix3d B = k.blend_frames(L, F, u(rng));
    CHECK((B.transpose() * B - Eigen::Matrix3d::Identity()).norm() < 1e-14);
  }
  // Figure 6: leader aspect ratio 10, follower 1.1 turned by 30 degrees:
  // alpha = 1/9.9, and (1 - alpha) I + alpha R(30) is a multiple of the
  // rotation by atan(alpha sin 30 / (1 - alpha + alpha cos 30)) = 2.931 degrees.
  const K2 k2;
  const double alpha = k2.anisotropy_respect_ratio(10, 1.1);
  const Eigen::Matrix2d B = k2.blend_frames(Eigen::Matrix2d::Identity(), rotation_2(30), alpha);
  const double degrees = std::atan2(B(1, 0), B(0, 0)) * 180 / pi;
  CHECK_CLOSE(degrees, std::atan(alpha * 0.5 / (1 - alpha + alpha * std::sqrt(3.) / 2)) * 180 / pi, 1e-12);
  CHECK(std::abs(degrees - 2.93) < 0.005);
}

TEST_CASE("intersection: hand case, and >= both inputs over 6 and 12 orders of magnitude; is_finer_somewhere")
{
  const K2 k2;
  const Eigen::Matrix2d A = Eigen::Vector2d(1, 4).asDiagonal(), B = Eigen::Vector2d(4, 1).asDiagonal();
  CHECK((k2.intersect(A, B) - Eigen::Matrix2d(Eigen::Vector2d(4, 4).asDiagonal())).norm() < 1e-14);
  // Rotated: A = diag(1, 1/4) (sizes 1, 2), B the same turned by 90 degrees: the
  // intersection is the isotropic metric of the smaller size, 1.
  const Eigen::Matrix2d A2 = Eigen::Vector2d(1, 0.25).asDiagonal();
  const Eigen::Matrix2d R = rotation_2(90);
  CHECK((k2.intersect(A2, R * A2 * R.transpose()) - Eigen::Matrix2d::Identity()).norm() < 1e-14);
  // Random rotated pairs with eigenvalues spread over 6 and over 12 orders of
  // magnitude. The unit ball of the intersection must lie in both unit balls:
  // the smallest generalized eigenvalue of (I, M_i) is >= 1, measured in long
  // double from the stored matrices (precision about 5e-20 times the spread).
  // Before the two passes, the wide type and the margin, the single pass in
  // double fell short by 2.2e-10 and 2.4e-2.
  const K3 k;
  typedef Eigen::Matrix<long double, 3, 3> Wide;
  const auto shortfall = [](const Eigen::Matrix3d& I, const Eigen::Matrix3d& X) {
    Eigen::SelfAdjointEigenSolver<Wide> s(X.cast<long double>());
    const Wide root_inv = s.eigenvectors() * s.eigenvalues().cwiseSqrt().cwiseInverse().asDiagonal() *
                          s.eigenvectors().transpose();
    const Wide C = root_inv * I.cast<long double>() * root_inv;
    return double(1 - Eigen::SelfAdjointEigenSolver<Wide>((C + C.transpose()) / 2).eigenvalues()[0]);
  };
  std::mt19937 rng(3);
  for(double orders : {6., 12.}) {
    std::uniform_real_distribution<double> exponent(-orders / 2, orders / 2);
    double worst = 0;
    for(int t = 0; t < 2000; ++t) {
      Eigen::Matrix3d M[2];
      for(auto& X : M) {
        const Eigen::Matrix3d Q = random_rotation(rng);
        X = Q * Eigen::Vector3d(std::pow(10., exponent(rng)), std::pow(10., exponent(rng)),
                                std::pow(10., exponent(rng))).asDiagonal() * Q.transpose();
        X = (X + X.transpose()) / 2;
      }
      const Eigen::Matrix3d I = k.intersect(M[0], M[1]);
      worst = std::max({worst, shortfall(I, M[0]), shortfall(I, M[1])});
      // The test laws use agrees: neither input is finer than the result.
      CHECK(!k.is_finer_somewhere(k.decompose(M[0]), k.decompose(I), 1e-12));
      CHECK(!k.is_finer_somewhere(k.decompose(M[1]), k.decompose(I), 1e-12));
    }
    std::cout << "  " << orders << " orders: largest shortfall " << worst << "\n";
    CHECK(worst < (orders == 6 ? 1e-12 : 1e-7));
  }
  // is_finer_somewhere sees a real change: 1e-9 finer along one direction.
  const Eigen::Matrix3d Q = random_rotation(rng);
  const auto base = k.decompose(metric_from<3>(Q, Eigen::Vector3d(1, 0.1, 0.01)));
  CHECK(!k.is_finer_somewhere(base, base, 1e-12));
  CHECK(k.is_finer_somewhere(k.decompose(metric_from<3>(Q, Eigen::Vector3d(1, 0.1 * (1 - 1e-9), 0.01))), base, 1e-12));
  CHECK(!k.is_finer_somewhere(k.decompose(metric_from<3>(Q, Eigen::Vector3d(1, 0.1 * (1 - 1e-9), 0.01))), base, 1e-8));
}

TEST_CASE("intersection: an upper bound of both inputs exactly, aspect ratios to 1e8 and scales 1e140 apart")
{
  // The result minus either input, formed in exact rationals, is positive
  // semi-definite: no tolerance. Pairs of tensors of aspect ratio up to 1e6
  // (sizes s 1e-3 to s 1e3) and 1e8, along random frames, the scales s of the
  // two 10^k apart, k up to 140 (sizes 1e-76 to 1e76), and pairs where one
  // input is the other up to rounding (a leader rebuilt in its own frame).
  // Before the results were certified, about a third of the results at equal
  // scales were short of an input (264 of 800 at aspect 1e6, 263 at 1e8), and
  // the reduction refined a rebuilt tensor by up to 4e-9 (aspect 1e6) and
  // 3.6e-5 (aspect 1e8) against its own unreduced sizes; now a few units of
  // rounding (6e-15).
  const K3 k;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for(double aspect_orders : {6., 8.})
    for(double apart : {0., 10., 40., 140.}) {
      std::size_t short_of_input = 0, pairs = 0;
      double finest = 0; // the largest relative refinement of a dominating input (its shortcut)
      for(int t = 0; t < 400; ++t) {
        Eigen::Matrix3d M[2];
        for(int i = 0; i < 2; ++i) {
          const double s = std::pow(10., i == 0 ? -apart / 2 : apart / 2 - apart * u(rng) * 0.01);
          const double half = aspect_orders / 2;
          const Eigen::Vector3d h(s * std::pow(10., -half), s * std::pow(10., -half + aspect_orders * u(rng)),
                                  s * std::pow(10., half));
          M[i] = metric_from<3>(random_rotation(rng), h);
        }
        if(!k.check(M[0]).empty() || !k.check(M[1]).empty())
          continue; // not SPD in double: no valid input
        ++pairs;
        const Eigen::Matrix3d I = k.intersect(M[0], M[1]);
        short_of_input += !invariant_checks::is_exactly_not_coarser(M[0], I) +
                          !invariant_checks::is_exactly_not_coarser(M[1], I);
        // The same tensor rebuilt from its decomposition, one size reduced by 1 %.
        auto s = k.decompose(M[0]);
        s.sizes[0] *= 0.99;
        const Eigen::Matrix3d rebuilt = k.compose(s);
        const Eigen::Matrix3d J = k.intersect(rebuilt, M[0]);
        short_of_input += !invariant_checks::is_exactly_not_coarser(M[0], J) +
                          !invariant_checks::is_exactly_not_coarser(rebuilt, J);
        finest = (std::max)(finest, (J - rebuilt).norm() / rebuilt.norm());
      }
      std::cout << "  aspect 1e" << aspect_orders << ", scales 1e" << apart << " apart: " << pairs
                << " valid pairs, " << short_of_input << " results short of an input; rebuilt tensors raised by up to "
                << finest << " (relative)\n";
      CHECK(pairs > 300);
      CHECK(short_of_input == 0);
      CHECK(finest < 1e-13); // a few units of rounding, not a reduction
    }
  // Equal inputs: the input itself.
  const Eigen::Matrix3d X = metric_from<3>(random_rotation(rng), Eigen::Vector3d(1, 1e-3, 1e-6));
  CHECK(k.intersect(X, X) == X);
}

TEST_CASE("log-Euclidean interpolation: the midpoint of diagonal metrics is the geometric mean")
{
  const K3 k;
  const Eigen::Matrix3d A = Eigen::Vector3d(1, 4, 9).asDiagonal(), B = Eigen::Vector3d(4, 16, 1).asDiagonal();
  const Eigen::Matrix3d mid = k.interpolate(A, B, 0.5);
  CHECK((mid - Eigen::Matrix3d(Eigen::Vector3d(2, 8, 3).asDiagonal())).norm() < 1e-13);
  std::vector<std::pair<double, Eigen::Matrix3d> > weighted{{0.25, A}, {0.75, B}};
  const Eigen::Matrix3d q = k.interpolate(weighted);
  CHECK_CLOSE(q(0, 0), std::pow(1., 0.25) * std::pow(4., 0.75), 1e-13);
  CHECK_CLOSE(q(2, 2), std::pow(9., 0.25) * std::pow(1., 0.75), 1e-13);
  CHECK((k.interpolate(A, B, 0.) - A).norm() < 1e-13);
}

TEST_CASE("check: non-symmetric, non-positive, NaN and infinite metrics are named")
{
  const K3 k;
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  CHECK(k.check(M).empty());
  M(0, 1) = 0.1;
  CHECK(k.check(M) == "is not symmetric");
  M = Eigen::Vector3d(1, -1, 1).asDiagonal();
  CHECK(k.check(M).find("not positive definite") != std::string::npos);
  M = Eigen::Matrix3d::Identity();
  M(1, 1) = std::nan("");
  CHECK(k.check(M) == "has a non-finite entry");
  M(1, 1) = HUGE_VAL;
  CHECK(k.check(M) == "has a non-finite entry");
  M = Eigen::Vector3d(1, 0, 1).asDiagonal();
  CHECK(k.check(M).find("not positive definite") != std::string::npos);
}

TEST_MAIN()
