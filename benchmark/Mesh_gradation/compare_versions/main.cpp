// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Two versions of the package in one process, calls alternating old / new:
// on a VM whose timings move by up to 50 % from one process to the next
// (memory placement), a paired run is the only fair comparison of a change
// of a few percent. Cases: the seed's example 1 (a diagonal field, graded
// axis by axis) and random sizes in [0.01, 0.11], serial and parallel, on the
// structured cube. Results must be equal, bit for bit, between the versions.
//
// Usage: compare_versions N RUNS [trim [old|new]]
//   trim: 1 for malloc_trim before each call; old / new: run that version
//   only, for runs in separate processes (what a user's process sees: a
//   paired run shares one heap and one page cache between the versions).

#include "structured_cube_mesh.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#ifdef __GLIBC__
#include <malloc.h>
#endif

double grade_cube_old(const Cube_mesh&, std::vector<Eigen::Matrix3d>&, std::vector<double>&, int, std::size_t&);
double grade_cube_new(const Cube_mesh&, std::vector<Eigen::Matrix3d>&, std::vector<double>&, int, std::size_t&);

int main(int argc, char** argv)
{
  if(argc < 3) {
    std::fprintf(stderr, "usage: %s N RUNS [trim [old|new]]\n", argv[0]);
    return 2;
  }
  const int n = std::atoi(argv[1]), runs = std::atoi(argv[2]);
  const bool trim = argc > 3 && std::atoi(argv[3]) != 0;
  const std::string only = argc > 4 ? argv[4] : "";
  if(!(only.empty() || only == "old" || only == "new")) {
    std::fprintf(stderr, "the fourth argument is old or new\n");
    return 2;
  }
  const Cube_mesh cube(n);
  std::vector<Eigen::Matrix3d> metrics_in;
  std::vector<double> sizes_in;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> size(0.01, 0.11);
  for(const auto& p : cube.points) {
    metrics_in.push_back(diagonal_metric(example_1_sizes(p)));
    sizes_in.push_back(size(rng));
  }
  const char* names[4] = {"example 1, serial", "example 1, parallel", "sizes, serial", "sizes, parallel"};
  std::vector<double> times[2][4];
  std::size_t visits[2][4] = {};
  std::vector<Eigen::Matrix3d> metrics, metric_result[2][4];
  std::vector<double> sizes, size_result[2][4];
  for(int r = 0; r < runs; ++r)
    for(int which = 0; which < 4; ++which)
      for(int k = 0; k < 2; ++k) {
        const int version = r % 2 ? 1 - k : k; // old first in even runs, new first in odd ones
        if(!only.empty() && version != (only == "new" ? 1 : 0))
          continue;
        metrics = metrics_in;
        sizes = sizes_in;
#ifdef __GLIBC__
        if(trim)
          malloc_trim(0);
#endif
        times[version][which].push_back(version ? grade_cube_new(cube, metrics, sizes, which, visits[1][which])
                                                : grade_cube_old(cube, metrics, sizes, which, visits[0][which]));
        metric_result[version][which] = metrics;
        size_result[version][which] = sizes;
      }
  if(!only.empty()) { // one version: its times only
    const int version = only == "new" ? 1 : 0;
    for(int which = 0; which < 4; ++which) {
      std::vector<double> t = times[version][which];
      std::sort(t.begin(), t.end());
      std::printf("%-20s %s: median %.1f ms (%.1f-%.1f), %zu edge visits\n", names[which], only.c_str(),
                  t[t.size() / 2], t.front(), t.back(), visits[version][which]);
    }
    return 0;
  }
  double median[2][4];
  for(int which = 0; which < 4; ++which) {
    for(int version = 0; version < 2; ++version) {
      std::vector<double> t = times[version][which];
      std::sort(t.begin(), t.end());
      median[version][which] = t[t.size() / 2];
      std::printf("%-20s %s: median %.1f ms (%.1f-%.1f), %zu edge visits\n", names[which], version ? "new" : "old",
                  median[version][which], t.front(), t.back(), visits[version][which]);
    }
    const bool same = metric_result[0][which] == metric_result[1][which] && size_result[0][which] == size_result[1][which];
    std::printf("%-20s old / new %.3f, results %s\n", names[which], median[0][which] / median[1][which],
                same ? "equal" : "DIFFERENT");
  }
  for(int version = 0; version < 2; ++version)
    std::printf("%s: parallel speed-up, example 1 %.2f, sizes %.2f\n", version ? "new" : "old",
                median[version][0] / median[version][1], median[version][2] / median[version][3]);
}
