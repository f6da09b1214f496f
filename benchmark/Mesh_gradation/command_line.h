// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The command line of the benchmarks: options `--name value` (and flags
// `--name`), each bound to a variable. An unknown option, a missing value, a
// value that is not wholly a number of the variable's type, or a failed
// require() prints the problem and the usage on standard error and exits
// with status 2.

#ifndef MESH_GRADATION_BENCHMARK_COMMAND_LINE_H
#define MESH_GRADATION_BENCHMARK_COMMAND_LINE_H

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <initializer_list>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace measurement {

/// The items of a comma-separated list ("32,64,100").
inline std::vector<std::string> split_list(const std::string& value)
{
  std::vector<std::string> items;
  std::stringstream stream(value);
  std::string item;
  while(std::getline(stream, item, ','))
    items.push_back(item);
  return items;
}

/// `text` read whole as a number; false if any of it is not ("12x", "", "1e999").
inline bool read_number(const std::string& text, double& value)
{
  if(text.empty())
    return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return errno == 0 && end == text.c_str() + text.size() && std::isfinite(value);
}

/// The same for an integer type: the number must be whole and in the type's range ("1e6" is).
template <class Integer>
bool read_integer(const std::string& text, Integer& value)
{
  double x;
  if(!read_number(text, x) || x != std::floor(x) || x < double(std::numeric_limits<Integer>::lowest()) ||
     x > double(std::numeric_limits<Integer>::max()))
    return false;
  value = Integer(x);
  return true;
}

class Command_line
{
public:
  /// `usage`: what follows "usage: <program> ", one or more lines.
  Command_line(int argc, char** argv, std::string usage) : argc_(argc), argv_(argv), usage_(std::move(usage)) {}

  /// `--name value` sets `variable`: an integer, `double`, `std::string`, or a
  /// comma-separated list of numbers or of words.
  template <class T>
  Command_line& option(const std::string& name, T& variable)
  {
    setters_[name] = [&variable](const std::string& value) { return assign(value, variable); };
    return *this;
  }

  /// `--name value` with `value` one of `allowed`.
  Command_line& choice(const std::string& name, std::string& variable, std::initializer_list<const char*> allowed)
  {
    std::vector<std::string> words(allowed.begin(), allowed.end());
    setters_[name] = [&variable, words](const std::string& value) {
      for(const std::string& w : words)
        if(value == w) {
          variable = value;
          return true;
        }
      return false;
    };
    return *this;
  }

  /// `--name value`, read by `set`, which returns false for a bad value.
  Command_line& custom(const std::string& name, std::function<bool(const std::string&)> set)
  {
    setters_[name] = std::move(set);
    return *this;
  }

  /// `--name` alone sets `variable` to `value`.
  Command_line& flag(const std::string& name, bool& variable, bool value = true)
  {
    flags_[name] = [&variable, value] { variable = value; };
    return *this;
  }

  /// Reads the command line; stops the program on any problem.
  const Command_line& parse() const
  {
    for(int i = 1; i < argc_; ++i) {
      const std::string name = argv_[i];
      const auto f = flags_.find(name);
      if(f != flags_.end()) {
        f->second();
        continue;
      }
      const auto s = setters_.find(name);
      if(s == setters_.end())
        fail("unknown option " + name);
      if(i + 1 >= argc_)
        fail("option " + name + " needs a value");
      const std::string value = argv_[++i];
      if(!s->second(value))
        fail("bad value " + value + " of " + name);
    }
    return *this;
  }

  /// Stops the program with `problem` unless `condition` holds.
  const Command_line& require(bool condition, const std::string& problem) const
  {
    if(!condition)
      fail(problem);
    return *this;
  }

  [[noreturn]] void fail(const std::string& problem) const
  {
    std::fprintf(stderr, "%s: %s\nusage: %s %s\n", argv_[0], problem.c_str(), argv_[0], usage_.c_str());
    std::exit(2);
  }

private:
  template <class Integer>
  static std::enable_if_t<std::is_integral<Integer>::value, bool> assign(const std::string& value, Integer& v)
  {
    return read_integer(value, v);
  }
  static bool assign(const std::string& value, double& v) { return read_number(value, v); }
  static bool assign(const std::string& value, std::string& v)
  {
    v = value;
    return true;
  }
  static bool assign(const std::string& value, std::vector<std::string>& v)
  {
    v = split_list(value);
    return !v.empty();
  }
  static bool assign(const std::string& value, std::vector<double>& v)
  {
    v.clear();
    for(const std::string& item : split_list(value)) {
      double x;
      if(!read_number(item, x))
        return false;
      v.push_back(x);
    }
    return !v.empty();
  }

  int argc_;
  char** argv_;
  std::string usage_;
  std::map<std::string, std::function<bool(const std::string&)> > setters_;
  std::map<std::string, std::function<void()> > flags_;
};

} // namespace measurement

#endif // MESH_GRADATION_BENCHMARK_COMMAND_LINE_H
