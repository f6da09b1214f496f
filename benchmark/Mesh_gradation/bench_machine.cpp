// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What a second core gives on this machine, before any gradation is timed:
// the same work done by one thread and then split over all of them, for a
// loop of arithmetic and for four ways of touching memory (the passes of a
// snapshot and of a Dijkstra are made of the last four). Prints medians of
// --runs and the speed-ups. On a VM whose arithmetic scales but whose memory
// loops do not, the memory is the limit (perhaps shared with busier
// neighbours): its parallel speed-ups of memory-bound calls then say more about
// the host than about the code.
//
//   bench_machine [--runs 5] [--mib 64] [--threads all]
//
// Plain C++17 and std::thread: no CGAL, no TBB.

#include "measurement.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

using measurement::Clock;
using measurement::seconds_since;
using measurement::Timing;

namespace {

// Each kernel does the part [begin, end) of its work and returns a value that
// its loop computes, so that the loop is not optimized away (the scatter's
// stores to shared atomics are kept anyway).
typedef std::function<std::uint64_t(std::size_t begin, std::size_t end)> Kernel;

// The time of the whole work [0, count) cut into `threads` equal parts, one per thread.
double time_split(const Kernel& kernel, std::size_t count, unsigned threads, std::uint64_t& sink)
{
  std::vector<std::uint64_t> result(threads, 0);
  const Clock::time_point start = Clock::now();
  std::vector<std::thread> pool;
  for(unsigned t = 1; t < threads; ++t)
    pool.emplace_back([&, t] { result[t] = kernel(count * t / threads, count * (t + 1) / threads); });
  result[0] = kernel(0, count / threads);
  for(std::thread& thread : pool)
    thread.join();
  const double seconds = seconds_since(start);
  for(const std::uint64_t r : result)
    sink += r;
  return seconds;
}

// The integer `text` if it is one in [low, high], else -1.
long long parse_in_range(const char* text, long long low, long long high)
{
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text, &end, 10);
  return errno == 0 && end != text && *end == '\0' && value >= low && value <= high ? value : -1;
}

} // namespace

int main(int argc, char** argv)
{
  // Five arrays of at most 16 383 MiB each: their positions must fit in 32 bits.
  long long runs = 5, mib = 64, threads = (std::max)(1u, std::thread::hardware_concurrency());
  bool valid = argc % 2 == 1;
  for(int i = 1; valid && i + 1 < argc; i += 2) {
    const std::string option = argv[i];
    if(option == "--runs")
      valid = (runs = parse_in_range(argv[i + 1], 1, 1000)) > 0;
    else if(option == "--mib")
      valid = (mib = parse_in_range(argv[i + 1], 1, 16383)) > 0;
    else if(option == "--threads")
      valid = (threads = parse_in_range(argv[i + 1], 1, 256)) > 0;
    else
      valid = false;
  }
  if(!valid) {
    std::fprintf(stderr, "usage: bench_machine [--runs 5 (1..1000)] [--mib 64 (1..16383)] "
                         "[--threads N (1..256; default: the hardware threads)]\n");
    return 1;
  }

  // 32-bit entries, like the snapshot's arcs: `data` is read, `slot` written,
  // `index` holds random positions in them, `next` a random cycle through them.
  const std::size_t n = std::size_t(mib) * (std::size_t(1) << 20) / sizeof(std::uint32_t);
  std::vector<std::uint32_t> data(n), index(n), next(n);
  // Two threads may write one slot: atomic, relaxed (a plain store on x86).
  std::vector<std::atomic<std::uint32_t> > slot(n);
  std::mt19937_64 rng(12345);
  for(std::size_t i = 0; i < n; ++i) {
    data[i] = std::uint32_t(i);
    slot[i].store(0, std::memory_order_relaxed);
    index[i] = std::uint32_t(rng() % n);
  }
  // One cycle through every entry, in a random order, so that a chase is one
  // cache miss after another, each waiting for the one before; part
  // [begin, end) of a chase walks the stretch of the cycle from order[begin].
  std::vector<std::uint32_t> order(n);
  for(std::size_t i = 0; i < n; ++i)
    order[i] = std::uint32_t(i);
  std::shuffle(order.begin(), order.end(), rng);
  for(std::size_t i = 0; i + 1 < n; ++i)
    next[order[i]] = order[i + 1];
  next[order[n - 1]] = order[0];

  struct Case
  {
    const char* name;
    std::size_t count;
    Kernel kernel;
  };
  const std::vector<Case> cases = {
    {"arithmetic: 8 independent chains of multiply-adds, no memory", std::size_t(1) << 27,
     [](std::size_t begin, std::size_t end) {
       double x[8];
       for(int k = 0; k < 8; ++k)
         x[k] = 1. + 1e-3 * k;
       for(std::size_t i = begin; i < end; ++i)
         for(int k = 0; k < 8; ++k)
           x[k] = x[k] * 0.9999999 + 1e-7;
       double s = 0;
       for(int k = 0; k < 8; ++k)
         s += x[k];
       std::uint64_t bits;
       std::memcpy(&bits, &s, sizeof bits);
       return bits;
     }},
    {"streaming read: sum of the array, 4 times", n,
     [&](std::size_t begin, std::size_t end) {
       std::uint64_t s = 0;
       for(int pass = 0; pass < 4; ++pass)
         for(std::size_t i = begin; i < end; ++i)
           s += data[i];
       return s;
     }},
    {"gather: sum of data[index[i]]", n,
     [&](std::size_t begin, std::size_t end) {
       std::uint64_t s = 0;
       for(std::size_t i = begin; i < end; ++i)
         s += data[index[i]];
       return s;
     }},
    {"scatter: slot[index[i]] = i", n,
     [&](std::size_t begin, std::size_t end) {
       for(std::size_t i = begin; i < end; ++i)
         slot[index[i]].store(std::uint32_t(i), std::memory_order_relaxed);
       return std::uint64_t(slot[begin].load(std::memory_order_relaxed));
     }},
    {"chase: i = next[i], a quarter of the entries", n / 4,
     [&](std::size_t begin, std::size_t end) {
       std::uint32_t i = order[begin];
       for(std::size_t step = begin; step < end; ++step)
         i = next[i];
       return std::uint64_t(i);
     }},
  };

  std::printf("bench_machine: %lld threads, arrays of %lld MiB, medians of %lld runs\n\n", threads, mib, runs);
  std::printf("| loop | 1 thread, ms | %lld threads, ms | speed-up |\n|---|---|---|---|\n", threads);
  std::uint64_t sink = 0;
  for(const Case& c : cases) {
    std::vector<double> one, all;
    for(int r = 0; r < runs; ++r) { // alternating, so that a change of the host's load hits both
      one.push_back(time_split(c.kernel, c.count, 1, sink));
      all.push_back(time_split(c.kernel, c.count, unsigned(threads), sink));
    }
    const Timing t1(one), tn(all);
    std::printf("| %s | %s | %s | **%.2f** |\n", c.name, t1.str().c_str(), tn.str().c_str(), t1.median / tn.median);
    std::fflush(stdout);
  }
  std::printf("\n(checksum %llu)\n", static_cast<unsigned long long>(sink % 1000));
  return 0;
}
