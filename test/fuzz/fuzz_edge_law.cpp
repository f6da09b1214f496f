// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target: the per-edge seed law, through grade_metric_field on a
// graph of two vertices and one edge, on tensors and edge vectors decoded from
// the input. Checked after the edge is processed (to the law's fixed point):
//  - the result is finite, SPD (decided exactly) and read back by the kernel
//    with finite positive sizes (both modes);
//  - default mode: converged, or honestly not (stalled edges, the cap), never coarser
//    (M_out - M_in positive semi-definite, decided exactly: no tolerance), and when
//    converged the law's own gamma0 bound (the law applied to the result changes
//    nothing; in 2D also ln gamma along the paired directions <= ln gamma0,
//    to 1e-9 of the sizes);
//  - raw-tensor inputs: rejected with Invalid_input_error, or as above.
// A violation prints the case and aborts (libFuzzer records it as a crash).
//
// Input layout: byte 0 = flags (bit 0: 3D, bit 1: literal mode, bit 2: raw
// tensors from IEEE doubles, bit 3: isotropic second end, bit 4: huge ratios,
// bit 5: a scale jump); byte 1: gamma0 = 1 + 10^(-8 + 9 b / 255), with bit 4
// 1 + 10^(-8 + 308 b / 255) (up to 1e300); with bit 5 a 16-bit word u: the
// second end's sizes are multiplied by 10^(140 (u / 65535 - 1/2)) (scales up
// to 1e140 apart); then per end either (raw) d(d+1)/2 doubles, or
// (built) d sizes 10^(-6 + 8 u / 65535) and d(d-1)/2 angles from 16-bit
// words; then d 16-bit words for the edge vector (-1 .. 1, scaled by 10^(k-4)
// with k from the last byte: zero-length edges included).

#include "invariant_checks.h"

#include <CGAL/Mesh_gradation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <boost/graph/adjacency_list.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>
#include <vector>

namespace MG = CGAL::Mesh_gradation;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS> Graph;

#ifndef MG_FUZZ_MAXIMUM_EDGE_VISITS
#define MG_FUZZ_MAXIMUM_EDGE_VISITS 10000
#endif

namespace {

struct Reader
{
  const std::uint8_t* data;
  std::size_t size, at = 0;
  std::uint8_t byte() { return at < size ? data[at++] : 0; }
  std::uint16_t word() { return std::uint16_t(byte() | (byte() << 8)); }
  double unit() { return word() / 65535.; }
  double raw_double()
  {
    std::uint8_t b[8];
    for(auto& x : b)
      x = byte();
    double d;
    std::memcpy(&d, b, 8);
    return d;
  }
};

template <int D>
Eigen::Matrix<double, D, D> rotation(Reader& in)
{
  const double pi = 3.14159265358979323846;
  if constexpr(D == 2) {
    const double t = in.unit() * pi;
    Eigen::Matrix2d R;
    R << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
    return R;
  } else {
    const double a = in.unit() * 2 * pi, b = in.unit() * 2 * pi, c = in.unit() * 2 * pi;
    return (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(b, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(c, Eigen::Vector3d::UnitZ())).toRotationMatrix();
  }
}

template <int D>
Eigen::Matrix<double, D, D> tensor(Reader& in, bool raw, bool isotropic)
{
  typedef Eigen::Matrix<double, D, D> Metric;
  Metric M;
  if(raw) {
    for(int i = 0; i < D; ++i)
      for(int j = i; j < D; ++j)
        M(i, j) = M(j, i) = in.raw_double();
    return M;
  }
  Eigen::Matrix<double, D, 1> h;
  for(int i = 0; i < D; ++i)
    h[i] = std::pow(10., -6 + 8 * in.unit());
  if(isotropic)
    h.setConstant(h[0]);
  const Metric R = rotation<D>(in);
  M = R * h.cwiseProduct(h).cwiseInverse().asDiagonal() * R.transpose();
  return (M + M.transpose()) / 2;
}

[[noreturn]] void fail(const char* what)
{
  std::fprintf(stderr, "fuzz_edge_law: violation: %s\n", what);
  std::abort();
}

template <int D>
void run(Reader& in, std::uint8_t flags)
{
  typedef Eigen::Matrix<double, D, D> Metric;
  typedef Eigen::Matrix<double, D, 1> Vector;
  typedef std::conditional_t<D == 2, K::Point_2, K::Point_3> Point;
  const bool literal = flags & 2, raw = flags & 4, iso = flags & 8, huge_ratio = flags & 16, jump = flags & 32;
  const double gamma0 = 1 + std::pow(10., -8 + (huge_ratio ? 308 : 9) * in.byte() / 255.);
  const double scale = jump ? std::pow(10., 140 * (in.unit() - 0.5)) : 1.;
  std::vector<Metric> M0{tensor<D>(in, raw, false), tensor<D>(in, raw, iso)};
  if(jump && !raw) // the sizes times `scale`: the metric divided by its square
    M0[1] /= scale * scale;
  Vector x;
  for(int i = 0; i < D; ++i)
    x[i] = (int(in.word()) - 32768) / 32768.; // 0x8000: exactly 0
  x *= std::pow(10., int(in.byte() % 9) - 4);
  std::vector<Vector> xs{Vector::Zero(), x};
  std::vector<Point> pts(2);
  if constexpr(D == 2)
    pts = {Point(0, 0), Point(x[0], x[1])};
  else
    pts = {Point(0, 0, 0), Point(x[0], x[1], x[2])};

  Graph g(2);
  boost::add_edge(0, 1, g);
  std::vector<Metric> M = M0;
  MG::Gradation_report r;
  try {
    r = MG::grade_metric_field(
      g, boost::make_iterator_property_map(M.begin(), get(boost::vertex_index, g)),
      MG::parameters::vertex_point_map(boost::make_iterator_property_map(pts.begin(), get(boost::vertex_index, g)))
        .gradation_ratio(gamma0)
        .never_coarser(!literal)
        .maximum_edge_visits(MG_FUZZ_MAXIMUM_EDGE_VISITS));
  } catch(const MG::Invalid_input_error&) {
    // A built tensor with an aspect ratio near 1e8, rotated, may not be SPD in
    // double any more (its small eigenvalue lost to rounding): rejecting it is right.
    if(!raw && invariant_checks::is_finite_spd(M0[0]) && invariant_checks::is_finite_spd(M0[1]))
      fail("a built SPD input was rejected");
    if(!(M[0] == M0[0] || (M[0].array().isNaN().any())) || !(M[1] == M0[1] || M[1].array().isNaN().any()))
      fail("the map changed although an error was thrown");
    return;
  }
  // Both modes: finite, SPD (decided exactly), and read back by the kernel
  // with finite positive sizes (regression_literal_mode_not_spd: an exactly
  // SPD literal-mode result of aspect ratio 1e8 had an eigenvalue of -2.3e-5
  // in Eigen's double solver, and its size read back as NaN).
  const MG::Eigen_metric_kernel<double, D> kernel;
  for(int i = 0; i < 2; ++i) {
    const Metric sym = (M[i] + M[i].transpose()) / 2;
    const Vector sizes = kernel.decompose(sym).sizes;
    if(!invariant_checks::is_finite_spd(sym) || !sizes.allFinite() || !(sizes.minCoeff() > 0)) {
      std::cerr << "end " << i << (literal ? " (literal mode)" : "") << ", sizes read back " << sizes.transpose()
                << "\nM0[0] =\n" << M0[0] << "\nM0[1] =\n" << M0[1] << "\nM[0] =\n" << M[0] << "\nM[1] =\n" << M[1] << "\n";
      fail("the result is not finite SPD");
    }
  }
  if(literal)
    return;
  // Not converged is reported, never hidden: either a stalled edge, or the
  // visit cap. The cap was reached on one edge when a leader of extreme
  // anisotropy (aspect ratio 1e4 or more) met gamma0 close to 1: the
  // never-coarser intersection closed the gap a little at each visit
  // (regression_slow_approach, aspect ratio 1.6e6: since the kernel decomposes
  // such tensors accurately, a stalled edge after 5 visits). Counted, and the
  // result must still be finite, SPD and never coarser.
  if(!r.converged && r.stalled_edges == 0 && r.edge_visits < MG_FUZZ_MAXIMUM_EDGE_VISITS)
    fail("converged == false before the cap without a stalled edge");
  // Never coarser, exactly: M_out - M_in positive semi-definite in exact
  // rationals. (Before the results were certified, the check allowed 1e-7 +
  // 1e3 eps cond(M_in), relative, and inputs of aspect ratio 1e8 needed it.)
  for(int i = 0; i < 2; ++i) {
    const Metric in_i = (M0[i] + M0[i].transpose()) / 2;
    if(!invariant_checks::is_exactly_not_coarser(in_i, M[i])) {
      std::cerr << "coarser than the input at end " << i << " (relative measure in long double: "
                << invariant_checks::worst_coarsening(in_i, M[i]) << "), gamma0 - 1 = " << gamma0 - 1 << ", edge "
                << x.transpose() << "\nM0[0] =\n" << M0[0] << "\nM0[1] =\n" << M0[1] << "\nM[0] =\n" << M[0]
                << "\nM[1] =\n" << M[1] << "\n";
      fail("coarser than the input");
    }
  }
  if(!r.converged)
    return; // a stalled edge may stay beyond the bound
  const MG::Seed_gradation_law<MG::Eigen_metric_kernel<double, D> > law;
  const std::vector<std::pair<std::size_t, std::size_t> > edges{{0, 1}};
  if(invariant_checks::law_bound_violations(law, xs, edges, M, gamma0) != 0)
    fail("the law still changes the edge after convergence");
  if constexpr(D == 2) {
    const double L = x.norm();
    if(L > 0) {
      const double slack = 1e-9 * invariant_checks::largest_size_2(M[0], M[1]) / L;
      const double log_gamma = invariant_checks::seed_law_log_gamma_2(M[0], M[1], true, L);
      if(log_gamma > std::log(gamma0) + slack) {
        std::cerr << "ln gamma " << log_gamma << ", ln gamma0 " << std::log(gamma0) << ", slack " << slack
                  << ", L " << L << "\nM0[0] =\n" << M0[0] << "\nM0[1] =\n" << M0[1] << "\nM[0] =\n" << M[0]
                  << "\nM[1] =\n" << M[1] << "\n";
        fail("ln gamma along the paired directions exceeds ln gamma0");
      }
    }
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  Reader in{data, size};
  const std::uint8_t flags = in.byte();
  if(flags & 1)
    run<3>(in, flags);
  else
    run<2>(in, flags);
  return 0;
}
