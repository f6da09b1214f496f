// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A minimal test harness: each test executable holds several named cases;
// a case fails if any check fails or if it throws. main() prints one line per
// case and returns non-zero if any failed. expect_error() catches the package's
// error for the tests of bad input.

#ifndef MESH_GRADATION_TEST_HARNESS_H
#define MESH_GRADATION_TEST_HARNESS_H

#include <CGAL/Mesh_gradation/Invalid_input_error.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace test_harness {

struct Case
{
  std::string name;
  std::function<void()> body;
};

inline std::vector<Case>& cases()
{
  static std::vector<Case> all;
  return all;
}

inline int& failures_in_case()
{
  static int n = 0;
  return n;
}

struct Registrar
{
  Registrar(const char* name, std::function<void()> body) { cases().push_back({name, std::move(body)}); }
};

inline void report_failure(const char* file, int line, const std::string& what)
{
  ++failures_in_case();
  std::cerr << file << ":" << line << ": check failed: " << what << "\n";
}

inline int run_all(int argc, char** argv)
{
  int passed = 0, failed = 0;
  const std::string only = argc > 1 ? argv[1] : "";
  for(const Case& c : cases()) {
    if(!only.empty() && c.name.find(only) == std::string::npos)
      continue;
    failures_in_case() = 0;
    try {
      c.body();
    } catch(const std::exception& e) {
      report_failure(__FILE__, __LINE__, std::string("unexpected exception: ") + e.what());
    }
    if(failures_in_case() == 0) {
      ++passed;
      std::cout << "[pass] " << c.name << "\n";
    } else {
      ++failed;
      std::cout << "[FAIL] " << c.name << "\n";
    }
  }
  std::cout << passed << " passed, " << failed << " failed\n";
  return failed == 0 && passed > 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

/// Runs `f`. `thrown` says whether it threw a `CGAL::Mesh_gradation::Invalid_input_error`;
/// the error is returned, so that its message and fields can be checked (an empty one
/// if nothing was thrown).
template <class F>
CGAL::Mesh_gradation::Invalid_input_error expect_error(F&& f, bool& thrown)
{
  thrown = false;
  try {
    f();
  } catch(const CGAL::Mesh_gradation::Invalid_input_error& e) {
    thrown = true;
    return e;
  }
  return CGAL::Mesh_gradation::Invalid_input_error("", "");
}

} // namespace test_harness

#define MG_CONCAT_(a, b) a##b
#define MG_CONCAT(a, b) MG_CONCAT_(a, b)
#define TEST_CASE(name)                                                              \
  static void MG_CONCAT(test_body_, __LINE__)();                                     \
  static test_harness::Registrar MG_CONCAT(test_registrar_, __LINE__)(name, &MG_CONCAT(test_body_, __LINE__)); \
  static void MG_CONCAT(test_body_, __LINE__)()

#define CHECK(cond)                                                                  \
  do {                                                                               \
    if(!(cond))                                                                      \
      test_harness::report_failure(__FILE__, __LINE__, #cond);                       \
  } while(false)

// |a - b| <= tol * max(1, |b|)
#define CHECK_CLOSE(a, b, tol)                                                       \
  do {                                                                               \
    const double mg_a_ = (a), mg_b_ = (b);                                           \
    if(!(std::abs(mg_a_ - mg_b_) <= (tol) * std::max(1.0, std::abs(mg_b_))))        \
      test_harness::report_failure(__FILE__, __LINE__,                               \
        std::string(#a " == " #b " (") + std::to_string(mg_a_) + " vs " +            \
        std::to_string(mg_b_) + ")");                                                \
  } while(false)

#define CHECK_THROWS(expr, Exception)                                                \
  do {                                                                               \
    bool mg_thrown_ = false;                                                         \
    try { (void)(expr); } catch(const Exception&) { mg_thrown_ = true; }             \
    if(!mg_thrown_)                                                                  \
      test_harness::report_failure(__FILE__, __LINE__, "expected " #Exception " from " #expr); \
  } while(false)

#define TEST_MAIN()                                                                  \
  int main(int argc, char** argv) { return test_harness::run_all(argc, argv); }

#endif // MESH_GRADATION_TEST_HARNESS_H
