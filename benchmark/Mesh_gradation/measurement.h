// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Timing and memory helpers shared by the benchmarks.

#ifndef MESH_GRADATION_BENCHMARK_MEASUREMENT_H
#define MESH_GRADATION_BENCHMARK_MEASUREMENT_H

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace measurement {

typedef std::chrono::steady_clock Clock;

inline double seconds_since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Median, min and max of a few timings.
struct Timing
{
  double median = 0, min = 0, max = 0;
  Timing() = default;
  explicit Timing(std::vector<double> t)
  {
    if(t.empty())
      return;
    std::sort(t.begin(), t.end());
    median = t.size() % 2 ? t[t.size() / 2] : 0.5 * (t[t.size() / 2 - 1] + t[t.size() / 2]);
    min = t.front();
    max = t.back();
  }
  std::string str(double scale = 1e3) const // milliseconds by default
  {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "%.1f (%.1f–%.1f)", median * scale, min * scale, max * scale);
    return buffer;
  }
};

/// A line of /proc/self/status, in MiB ("VmRSS", "VmHWM"); -1 if unavailable.
inline double status_mib(const char* key)
{
  std::ifstream status("/proc/self/status");
  std::string line;
  const std::string prefix = std::string(key) + ":";
  while(std::getline(status, line))
    if(line.compare(0, prefix.size(), prefix) == 0)
      return std::atof(line.c_str() + prefix.size()) / 1024.;
  return -1;
}

/// Peak memory of one phase: resets the kernel's high-water mark (Linux
/// /proc/self/clear_refs, "5") at the start; `peak()` is the high-water mark
/// since then and `extra()` its excess over the resident size at the start.
/// The heap's free pages go back to the system first: the phase would reuse
/// them without raising the mark (17-20 MiB of a tensor call on the 1M cube).
struct Memory_phase
{
  double start_rss;
  bool reset;
  Memory_phase()
  {
#ifdef __GLIBC__
    malloc_trim(0);
#endif
    std::ofstream clear("/proc/self/clear_refs");
    clear << "5";
    clear.close();
    reset = !clear.fail();
    start_rss = status_mib("VmRSS");
  }
  double peak() const { return status_mib("VmHWM"); }
  double extra() const { return peak() - start_rss; }
};

} // namespace measurement

#endif // MESH_GRADATION_BENCHMARK_MEASUREMENT_H
