// Copyright (c) 2026 The Mesh_gradation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading and writing Medit ASCII files: `.mesh` (the mesh) and `.sol`
// (SolAtVertices: one scalar size or one symmetric tensor per vertex), the
// formats of MMG, ParMmg, refine, tucanos and Gamma's libMeshb.
//
// Tensor component order in the file (type 3), a column-wise upper triangle:
//   2D: m11 m12 m22
//   3D: m11 m12 m22 m13 m23 m33
// Verified in MMG's source (MmgTools/mmg, src/common/inout.c,
// MMG5_readDoubleSol3D / MMG5_readFloatSol3D): MMG stores a tensor as
// m11 m12 m13 m22 m23 m33 and swaps slots 2 and 3 between the file and its
// storage, so the file holds m11 m12 m22 m13 m23 m33; 2D files are read
// without a swap into m11 m12 m22.
//
// What is read: MeshVersionFormatted (1 to 4), Dimension (2 or 3), Vertices,
// Edges, Triangles, Tetrahedra, End; the sections Corners, Ridges,
// Required{Vertices,Edges,Triangles,Tetrahedra,Quadrilaterals}, Quadrilaterals,
// Hexahedra, Prisms, Pyramids, Normals, NormalAtVertices, Tangents and
// TangentAtVertices are skipped with their counts and kept verbatim in
// `Medit_mesh::other_sections`. `#` starts a comment up to the end of the line.
// The keyword End is required, so that a file cut at a section boundary is
// reported as truncated. Binary `.meshb` / `.solb` files are refused, by name and,
// whatever the name, by content. SolAtVertices holds one vertex per line.
//
// Errors: every fault of a file throws `Medit_parse_error` (file name, line):
// missing, empty or binary file, truncated file, a count that does not match the
// entries, a SolAtVertices line with too few or too many values, an element
// with a repeated vertex, a .sol given for a .mesh or the reverse, an unknown
// keyword, a NaN or infinite number, a wrong dimension, a vertex index out of
// range, a sol whose dimension or vertex count differs from its mesh's, a size
// that is not > 0, a tensor that is not positive definite. The caller's
// object is filled only on success (the file is read into a local first).
// Writers write to a temporary file next to the target and rename it, so a
// failure never leaves a partial file; they throw `std::runtime_error` when
// the file cannot be written and `std::invalid_argument` for an inconsistent
// object.

#ifndef CGAL_MESH_GRADATION_IO_MEDIT_H
#define CGAL_MESH_GRADATION_IO_MEDIT_H

#include <CGAL/Mesh_gradation/IO/Medit_mesh.h>
#include <CGAL/Mesh_gradation/IO/Medit_parse_error.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_gradation {
namespace IO {

/// \ingroup PkgMeshGradationIO
/// What a SolAtVertices field holds per vertex (the Medit type codes).
enum class Medit_sol_type
{
  scalar = 1, ///< one size per vertex
  tensor = 3  ///< one symmetric tensor per vertex
};

/// \ingroup PkgMeshGradationIO
/// One SolAtVertices field: per vertex one value (scalar) or the d(d+1)/2
/// components of a symmetric tensor in the file's order, the columns of the upper
/// triangle: m11 m12 m22 in 2D, m11 m12 m22 m13 m23 m33 in 3D.
/// \sa `read_medit_sol()`, `write_medit_sol()`, `metrics_from_sol()`, `sol_from_metrics()`
struct Medit_sol
{
  int dimension = 3;                            ///< 2 or 3
  int version = 2;                              ///< MeshVersionFormatted, kept on writing
  Medit_sol_type type = Medit_sol_type::scalar; ///< what each vertex holds
  std::vector<double> values;                   ///< `components()` numbers per vertex, vertex after vertex

  /// Numbers per vertex: 1, 3 (2D tensor) or 6 (3D tensor).
  std::size_t components() const
  {
    return type == Medit_sol_type::scalar ? 1 : (dimension == 2 ? 3 : 6);
  }
  /// `values.size() / components()`.
  std::size_t number_of_vertices() const { return values.size() / components(); }

  friend bool operator==(const Medit_sol& a, const Medit_sol& b)
  {
    return a.dimension == b.dimension && a.version == b.version && a.type == b.type && a.values == b.values;
  }
};

namespace internal {

inline bool has_extension(const std::string& file_name, const std::string& extension)
{
  return file_name.size() >= extension.size() &&
         file_name.compare(file_name.size() - extension.size(), extension.size(), extension) == 0;
}

inline void refuse_binary(const std::string& file_name)
{
  if(has_extension(file_name, ".meshb") || has_extension(file_name, ".solb"))
    throw Medit_parse_error(file_name, 0, "binary Medit files are not supported (use the ASCII .mesh / .sol)");
}

struct Medit_token
{
  std::string text;
  std::size_t line = 0;
};

// Whitespace-separated tokens with their line numbers; '#' comments skipped.
class Medit_tokenizer
{
public:
  explicit Medit_tokenizer(const std::string& file_name) : file_(file_name)
  {
    refuse_binary(file_name);
    std::ifstream in(file_name, std::ios::binary);
    if(!in)
      throw Medit_parse_error(file_name, 0, "cannot open the file (missing or unreadable)");
    // In one allocation of the file's size where it has one (growing a string
    // from an input iterator peaks at about three times the file).
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    in.seekg(0, std::ios::beg);
    if(size > 0 && in) {
      data_.resize(std::size_t(size));
      in.read(&data_[0], size);
      data_.resize(std::size_t(in.gcount()));
      in.clear(in.rdstate() & ~(std::ios::failbit | std::ios::eofbit));
    } else {
      in.clear();
      data_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    if(in.bad())
      throw Medit_parse_error(file_name, 0, "read error");
    refuse_binary_content();
  }

  /// The next token, or `false` at the end of the file.
  bool next(Medit_token& t)
  {
    for(;;) {
      while(pos_ < data_.size() && is_space(data_[pos_])) {
        if(data_[pos_] == '\n')
          ++line_;
        ++pos_;
      }
      if(pos_ < data_.size() && data_[pos_] == '#') {
        while(pos_ < data_.size() && data_[pos_] != '\n')
          ++pos_;
        continue;
      }
      break;
    }
    if(pos_ == data_.size())
      return false;
    const std::size_t start = pos_;
    while(pos_ < data_.size() && !is_space(data_[pos_]) && data_[pos_] != '#')
      ++pos_;
    t.text.assign(data_, start, pos_ - start);
    t.line = last_line_ = line_;
    return true;
  }

  /// The next token; its absence means the file was cut short.
  Medit_token require(const std::string& what)
  {
    Medit_token t;
    if(!next(t))
      fail(last_line_, "the file ends where " + what + " was expected (truncated file?)");
    return t;
  }

  [[noreturn]] void fail(std::size_t line, const std::string& message) const
  {
    throw Medit_parse_error(file_, line, message);
  }

  const std::string& file_name() const { return file_; }

  // ---- typed tokens

  long long integer(const std::string& what)
  {
    const Medit_token t = require(what);
    long long v = 0;
    const char* first = t.text.data() + (t.text[0] == '+' ? 1 : 0);
    const char* last = t.text.data() + t.text.size();
    const auto r = std::from_chars(first, last, v);
    if(r.ec != std::errc() || r.ptr != last)
      fail(t.line, "expected an integer (" + what + "), found '" + t.text + "'" + keyword_hint(t.text));
    return v;
  }

  double real(const std::string& what, std::size_t* line = nullptr)
  {
    const Medit_token t = require(what);
    if(line)
      *line = t.line;
    double v = 0;
    const char* first = t.text.data() + (t.text[0] == '+' ? 1 : 0);
    const char* last = t.text.data() + t.text.size();
    const auto r = std::from_chars(first, last, v, std::chars_format::general);
    if(r.ec != std::errc() || r.ptr != last) {
      // from_chars refuses out-of-range values: say so rather than "not a number"
      if(r.ec == std::errc::result_out_of_range)
        fail(t.line, "the number '" + t.text + "' (" + what + ") is out of the range of double");
      fail(t.line, "expected a number (" + what + "), found '" + t.text + "'" + keyword_hint(t.text));
    }
    if(!std::isfinite(v))
      fail(t.line, "the number '" + t.text + "' (" + what + ") is not finite");
    return v;
  }

  /// A section's entry count. Each entry takes at least one byte, so a count
  /// above the number of bytes left is refused at once (a fuzzed count of 9e8
  /// vertices). A count below it may still be far more than the entries that
  /// follow: nothing is allocated from the count alone (see room_for()).
  std::size_t count(const std::string& section)
  {
    const long long n = integer("the number of entries of " + section);
    if(n < 0)
      fail(last_line_, "the count of " + section + " is negative");
    if(std::size_t(n) > data_.size() - pos_)
      fail(last_line_, "the count of " + section + " (" + std::to_string(n) + ") is larger than the rest of the file can hold"
                       " (truncated file?)");
    return std::size_t(n);
  }

  /// How many of `wanted` objects of `object_size` bytes to reserve: no more
  /// than would take the bytes left in the file, which they are read from; the
  /// storage grows past that only with the entries actually read. (Reserving
  /// the declared count allocated 48 times a 40 MB file that declared 4e7
  /// tensors, 1.9 GB, before its parse error.)
  std::size_t room_for(std::size_t wanted, std::size_t object_size) const
  {
    return (std::min)(wanted, (data_.size() - pos_) / object_size);
  }

  /// A vertex index of the file (from 1), checked against `n` and returned from 0.
  std::size_t vertex_index(std::size_t n, const std::string& what)
  {
    const long long i = integer(what);
    if(i < 1 || std::size_t(i) > n)
      fail(last_line_, "vertex index " + std::to_string(i) + " (" + what + ") is out of range [1, " +
                    std::to_string(n) + "]");
    return std::size_t(i - 1);
  }

  /// The line of the last token read (of the last line with one at the end of the file).
  std::size_t line() const { return last_line_; }

private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

  // Whatever the file's name: a control byte other than white space (a .meshb
  // or .solb starts with the integer 1, bytes 01 00 00 00) means binary data,
  // which is refused without quoting it; an empty file is said to be empty.
  // Bytes >= 0x80 are allowed (UTF-8 comments).
  void refuse_binary_content() const
  {
    bool only_space = true;
    for(std::size_t i = 0; i < data_.size(); ++i) {
      const unsigned char c = static_cast<unsigned char>(data_[i]);
      if((c < 0x20 && !is_space(data_[i])) || c == 0x7f)
        fail(0, "binary content (byte " + std::to_string(i) + " is " + std::to_string(unsigned(c)) +
                  "): only ASCII Medit files are read (a binary .meshb / .solb?)");
      only_space = only_space && is_space(data_[i]);
    }
    if(only_space)
      fail(0, data_.empty() ? "the file is empty" : "the file holds only white space");
  }

  // A keyword where a number was expected usually means a count too large.
  static std::string keyword_hint(const std::string& text)
  {
    if(!text.empty() && ((text[0] >= 'A' && text[0] <= 'Z') || (text[0] >= 'a' && text[0] <= 'z')) &&
       text != "nan" && text != "inf" && text != "NaN" && text != "Inf")
      return " (is the section's count larger than its entries?)";
    return "";
  }

  std::string file_;
  std::string data_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
  std::size_t last_line_ = 1;
};

inline bool is_number_like(const std::string& s)
{
  return !s.empty() && ((s[0] >= '0' && s[0] <= '9') || s[0] == '-' || s[0] == '+' || s[0] == '.');
}

[[noreturn]] inline void unexpected_token(Medit_tokenizer& in, const Medit_token& t, const std::string& last_section)
{
  if(is_number_like(t.text))
    in.fail(t.line, "found the number '" + t.text + "' where a keyword was expected" +
                      (last_section.empty() ? std::string()
                                            : " (is the count of " + last_section + " smaller than its entries?)"));
  in.fail(t.line, "unknown keyword '" + t.text + "'");
}

// Sections kept verbatim: numbers per entry (0: the dimension).
inline bool other_section_width(const std::string& keyword, std::size_t& width)
{
  static const std::pair<const char*, std::size_t> known[] = {
    {"Corners", 1}, {"Ridges", 1}, {"RequiredVertices", 1}, {"RequiredEdges", 1},
    {"RequiredTriangles", 1}, {"RequiredTetrahedra", 1}, {"RequiredQuadrilaterals", 1},
    {"Quadrilaterals", 5}, {"Hexahedra", 9}, {"Prisms", 7}, {"Pyramids", 6},
    {"Normals", 0}, {"NormalAtVertices", 2}, {"Tangents", 0}, {"TangentAtVertices", 2}};
  for(const auto& k : known)
    if(keyword == k.first) {
      width = k.second;
      return true;
    }
  return false;
}

// The header keywords shared by .mesh and .sol.
inline bool read_header_keyword(Medit_tokenizer& in, const Medit_token& t, int& version, int& dimension,
                                std::size_t& dimension_line)
{
  if(t.text == "MeshVersionFormatted") {
    const long long v = in.integer("the version after MeshVersionFormatted");
    if(v < 1 || v > 4)
      in.fail(in.line(), "MeshVersionFormatted " + std::to_string(v) + " is not 1, 2, 3 or 4");
    version = int(v);
    return true;
  }
  if(t.text == "Dimension") {
    if(dimension != 0)
      in.fail(t.line, "a second Dimension keyword");
    const long long d = in.integer("the dimension after Dimension");
    dimension_line = in.line();
    if(d != 2 && d != 3)
      in.fail(dimension_line, "Dimension " + std::to_string(d) + " is not 2 or 3");
    dimension = int(d);
    return true;
  }
  return false;
}

template <std::size_t N>
void read_elements(Medit_tokenizer& in, const std::string& section, std::size_t number_of_vertices,
                   std::vector<Medit_element<N> >& elements)
{
  const std::size_t n = in.count(section);
  elements.reserve(in.room_for(n, sizeof(Medit_element<N>)));
  for(std::size_t i = 0; i < n; ++i) {
    const std::string what = section + " entry " + std::to_string(i + 1) + " of " + std::to_string(n);
    Medit_element<N> e;
    for(std::size_t k = 0; k < N; ++k) {
      e.vertices[k] = in.vertex_index(number_of_vertices, what);
      for(std::size_t j = 0; j < k; ++j)
        if(e.vertices[j] == e.vertices[k])
          in.fail(in.line(), "vertex " + std::to_string(e.vertices[k] + 1) + " appears twice in " + what +
                               " (a degenerate element)");
    }
    e.reference = long(in.integer("the reference of " + what));
    elements.push_back(e);
  }
}

// Checked symmetric positive definiteness of the d x d tensor from file components.
inline bool is_positive_definite(const double* c, int dimension)
{
  if(dimension == 2) {
    Eigen::Matrix2d M;
    M << c[0], c[1], c[1], c[2];
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> s(M, Eigen::EigenvaluesOnly);
    return s.info() == Eigen::Success && s.eigenvalues()[0] > 0;
  }
  Eigen::Matrix3d M;
  M << c[0], c[1], c[3], c[1], c[2], c[4], c[3], c[4], c[5];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> s(M, Eigen::EigenvaluesOnly);
  return s.info() == Eigen::Success && s.eigenvalues()[0] > 0;
}

inline void append_number(std::string& out, double x)
{
  char buffer[32];
  // %.17g, locale-free: enough digits to read back the same double
  const auto r = std::to_chars(buffer, buffer + sizeof(buffer), x, std::chars_format::general, 17);
  out.append(buffer, r.ptr);
}

inline void append_integer(std::string& out, long long x)
{
  char buffer[24];
  const auto r = std::to_chars(buffer, buffer + sizeof(buffer), x);
  out.append(buffer, r.ptr);
}

// Writes `text` to `file_name` through a temporary file and a rename, so that
// the target is either the old file or the complete new one.
inline void write_file_atomically(const std::string& file_name, const std::string& text)
{
  const std::string temporary = file_name + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if(!out)
      throw std::runtime_error("cannot create " + temporary);
    out.write(text.data(), std::streamsize(text.size()));
    out.close();
    if(!out) {
      std::remove(temporary.c_str());
      throw std::runtime_error("cannot write " + temporary);
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, file_name, ec);
  if(ec) {
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot rename " + temporary + " to " + file_name + ": " + ec.message());
  }
}

inline void append_header(std::string& out, int version, int dimension)
{
  out += "MeshVersionFormatted ";
  append_integer(out, version);
  out += "\n\nDimension ";
  append_integer(out, dimension);
  out += "\n\n";
}

template <std::size_t N>
void append_elements(std::string& out, const char* keyword, const std::vector<Medit_element<N> >& elements,
                     std::size_t number_of_vertices)
{
  if(elements.empty())
    return;
  out += keyword;
  out += '\n';
  append_integer(out, (long long)(elements.size()));
  out += '\n';
  for(const auto& e : elements) {
    for(std::size_t k = 0; k < N; ++k) {
      if(e.vertices[k] >= number_of_vertices)
        throw std::invalid_argument(std::string("write_medit_mesh: a vertex of ") + keyword + " is out of range");
      append_integer(out, (long long)(e.vertices[k] + 1));
      out += ' ';
    }
    append_integer(out, e.reference);
    out += '\n';
  }
  out += '\n';
}

} // namespace internal

/// \ingroup PkgMeshGradationIO
/// Reads an ASCII Medit `.mesh` file into `mesh`: MeshVersionFormatted (1 to 4),
/// Dimension (2 or 3), Vertices, Edges, Triangles, Tetrahedra, End; the other sections of
/// the format are skipped with their counts and kept verbatim in `Medit_mesh::other_sections`.
/// `#` starts a comment. Binary `.meshb` files are refused.
/// \throws Medit_parse_error for every fault of the file (missing or truncated file, a
///         count that does not match its entries, an unknown keyword, a non-finite
///         number, a wrong dimension, a vertex index out of range); `mesh` is then untouched.
inline void read_medit_mesh(const std::string& file_name, Medit_mesh& mesh)
{
  internal::Medit_tokenizer in(file_name);
  Medit_mesh m;
  int version = 0, dimension = 0;
  std::size_t dimension_line = 0;
  bool has_vertices = false, has_edges = false, has_triangles = false, has_tetrahedra = false;
  std::string last_section;
  internal::Medit_token t;
  for(;;) {
    if(!in.next(t))
      in.fail(in.line(), "the file ends without the keyword End (truncated file?)");
    if(t.text == "End")
      break;
    if(internal::read_header_keyword(in, t, version, dimension, dimension_line))
      continue;
    auto once = [&](bool& seen) {
      if(seen)
        in.fail(t.line, "a second " + t.text + " section");
      seen = true;
    };
    auto needs_vertices = [&]() {
      if(!has_vertices)
        in.fail(t.line, t.text + " before Vertices");
    };
    if(t.text == "Vertices") {
      once(has_vertices);
      if(dimension == 0)
        in.fail(t.line, "Vertices before Dimension");
      const std::size_t n = in.count("Vertices");
      m.points.reserve(in.room_for(n, sizeof(m.points[0]) + sizeof(m.point_references[0])));
      m.point_references.reserve(m.points.capacity());
      for(std::size_t i = 0; i < n; ++i) {
        const std::string what = "vertex " + std::to_string(i + 1) + " of " + std::to_string(n);
        std::array<double, 3> xyz{0., 0., 0.};
        for(int k = 0; k < dimension; ++k)
          xyz[std::size_t(k)] = in.real("a coordinate of " + what);
        m.points.push_back(xyz);
        m.point_references.push_back(long(in.integer("the reference of " + what)));
      }
    } else if(t.text == "Edges") {
      once(has_edges);
      needs_vertices();
      internal::read_elements(in, "Edges", m.points.size(), m.edges);
    } else if(t.text == "Triangles") {
      once(has_triangles);
      needs_vertices();
      internal::read_elements(in, "Triangles", m.points.size(), m.triangles);
    } else if(t.text == "Tetrahedra") {
      once(has_tetrahedra);
      needs_vertices();
      if(dimension != 3)
        in.fail(t.line, "Tetrahedra in a mesh of dimension 2");
      internal::read_elements(in, "Tetrahedra", m.points.size(), m.tetrahedra);
    } else {
      std::size_t width = 0;
      if(t.text == "SolAtVertices")
        in.fail(t.line, "SolAtVertices in a .mesh file: this is a solution (.sol) file; "
                        "is it given in place of the mesh (order: the mesh, then the solution)?");
      if(!internal::other_section_width(t.text, width))
        internal::unexpected_token(in, t, last_section);
      if(width == 0) {
        if(dimension == 0)
          in.fail(t.line, t.text + " before Dimension");
        width = std::size_t(dimension);
      }
      Medit_other_section s;
      s.keyword = t.text;
      s.count = in.count(t.text);
      s.tokens_per_entry = width;
      s.tokens.reserve(in.room_for(s.count * width, sizeof(std::string)));
      for(std::size_t i = 0; i < s.count * width; ++i) {
        internal::Medit_token v = in.require("an entry of " + s.keyword);
        if(!internal::is_number_like(v.text))
          in.fail(v.line, "expected a number in " + s.keyword + ", found '" + v.text +
                            "' (is the section's count larger than its entries?)");
        s.tokens.push_back(std::move(v.text));
      }
      m.other_sections.push_back(std::move(s));
    }
    last_section = t.text;
  }
  if(version == 0)
    in.fail(t.line, "no MeshVersionFormatted keyword");
  if(dimension == 0)
    in.fail(t.line, "no Dimension keyword");
  m.version = version;
  m.dimension = dimension;
  mesh = std::move(m);
}

namespace internal {

inline void read_medit_sol(const std::string& file_name, const Medit_mesh* mesh, Medit_sol& sol)
{
  Medit_tokenizer in(file_name);
  Medit_sol s;
  int version = 0, dimension = 0;
  std::size_t dimension_line = 0;
  bool has_field = false;
  std::string last_section;
  Medit_token t;
  for(;;) {
    if(!in.next(t))
      in.fail(in.line(), "the file ends without the keyword End (truncated file?)");
    if(t.text == "End")
      break;
    if(read_header_keyword(in, t, version, dimension, dimension_line)) {
      if(t.text == "Dimension" && mesh && dimension != mesh->dimension)
        in.fail(dimension_line, "the solution's dimension " + std::to_string(dimension) +
                                  " differs from its mesh's, " + std::to_string(mesh->dimension));
      continue;
    }
    if(t.text == "Vertices" || t.text == "Edges" || t.text == "Triangles" || t.text == "Tetrahedra")
      in.fail(t.line, t.text + " in a .sol file: this is a mesh (.mesh) file; "
                               "is it given in place of the solution (order: the mesh, then the solution)?");
    if(t.text != "SolAtVertices")
      unexpected_token(in, t, last_section);
    if(has_field)
      in.fail(t.line, "a second SolAtVertices section");
    has_field = true;
    if(dimension == 0)
      in.fail(t.line, "SolAtVertices before Dimension");
    const std::size_t n = in.count("SolAtVertices");
    if(mesh && n != mesh->number_of_vertices())
      in.fail(in.line(), "the solution has " + std::to_string(n) + " vertices, its mesh " +
                           std::to_string(mesh->number_of_vertices()));
    const long long fields = in.integer("the number of fields of SolAtVertices");
    if(fields != 1)
      in.fail(in.line(), std::to_string(fields) + " fields per vertex: only one (a size or a metric) is supported");
    const long long type = in.integer("the field type (1: scalar, 3: tensor)");
    if(type != 1 && type != 3)
      in.fail(in.line(), "field type " + std::to_string(type) +
                           " is not supported (1: scalar size, 3: symmetric tensor)");
    s.type = type == 1 ? Medit_sol_type::scalar : Medit_sol_type::tensor;
    s.dimension = dimension;
    const std::size_t k = s.components();
    s.values.reserve(in.room_for(n * k, sizeof(double)));
    // One vertex per line, as every writer of the format does: a line with too
    // few or too many values is reported at that line, not where the shift shows.
    const std::string entry = k == 1 ? "a size" : "a tensor of " + std::to_string(k) + " components";
    std::size_t previous_line = in.line();
    for(std::size_t i = 0; i < n; ++i) {
      const std::string what = "vertex " + std::to_string(i + 1) + " of " + std::to_string(n);
      std::size_t first_line = 0;
      for(std::size_t c = 0; c < k; ++c) {
        std::size_t line = 0;
        s.values.push_back(in.real("a value of " + what, &line));
        if(c == 0) {
          first_line = line;
          if(i > 0 && line == previous_line)
            in.fail(line, "more values on this line than " + entry + " (vertex " + std::to_string(i) + " of " +
                            std::to_string(n) + "): one vertex per line");
        } else if(line != first_line)
          in.fail(first_line, "this line holds " + std::to_string(c) + " value" + (c > 1 ? "s" : "") + ", " + entry +
                                " is expected (" + what + "): one vertex per line");
      }
      previous_line = first_line;
      const double* v = &s.values[i * k];
      if(k == 1 && !(v[0] > 0))
        in.fail(first_line, "the size of " + what + " is not > 0");
      if(k > 1 && !is_positive_definite(v, dimension))
        in.fail(first_line, "the tensor of " + what + " is not positive definite");
    }
    last_section = t.text;
  }
  if(version == 0)
    in.fail(t.line, "no MeshVersionFormatted keyword");
  if(dimension == 0)
    in.fail(t.line, "no Dimension keyword");
  if(!has_field)
    in.fail(t.line, "no SolAtVertices section");
  s.version = version;
  sol = std::move(s);
}

} // namespace internal

/// \ingroup PkgMeshGradationIO
/// Reads an ASCII Medit `.sol` file (one SolAtVertices field of type 1 or 3).
/// Sizes must be > 0, tensors positive definite. Binary `.solb` files are refused.
/// \throws Medit_parse_error; `sol` is then untouched.
inline void read_medit_sol(const std::string& file_name, Medit_sol& sol)
{
  internal::read_medit_sol(file_name, nullptr, sol);
}

/// \ingroup PkgMeshGradationIO
/// Reads an ASCII Medit `.sol` file as above, and checks that the field belongs to
/// `mesh`: same dimension, one value per vertex.
/// \throws Medit_parse_error; `sol` is then untouched.
inline void read_medit_sol(const std::string& file_name, const Medit_mesh& mesh, Medit_sol& sol)
{
  internal::read_medit_sol(file_name, &mesh, sol);
}

/// \ingroup PkgMeshGradationIO
/// Writes `mesh` as an ASCII Medit `.mesh` file (numbers with 17 significant
/// digits: reading it back gives the same doubles). The file is written beside the
/// target under a temporary name and renamed, so a failure never leaves a partial file.
/// \throws std::invalid_argument for an inconsistent mesh, std::runtime_error if
///         the file cannot be written; an existing file is then unchanged.
inline void write_medit_mesh(const std::string& file_name, const Medit_mesh& mesh)
{
  internal::refuse_binary(file_name);
  if(mesh.dimension != 2 && mesh.dimension != 3)
    throw std::invalid_argument("write_medit_mesh: the dimension must be 2 or 3");
  if(!mesh.point_references.empty() && mesh.point_references.size() != mesh.points.size())
    throw std::invalid_argument("write_medit_mesh: point_references must be empty or one per point");
  std::string out;
  out.reserve(64 * mesh.points.size() + 32 * (mesh.triangles.size() + mesh.tetrahedra.size()) + 64);
  internal::append_header(out, mesh.version, mesh.dimension);
  out += "Vertices\n";
  internal::append_integer(out, (long long)(mesh.points.size()));
  out += '\n';
  for(std::size_t i = 0; i < mesh.points.size(); ++i) {
    for(int k = 0; k < mesh.dimension; ++k) {
      internal::append_number(out, mesh.points[i][k]);
      out += ' ';
    }
    internal::append_integer(out, mesh.point_references.empty() ? 0 : mesh.point_references[i]);
    out += '\n';
  }
  out += '\n';
  internal::append_elements(out, "Edges", mesh.edges, mesh.points.size());
  internal::append_elements(out, "Triangles", mesh.triangles, mesh.points.size());
  internal::append_elements(out, "Tetrahedra", mesh.tetrahedra, mesh.points.size());
  for(const Medit_other_section& s : mesh.other_sections) {
    if(s.tokens_per_entry == 0 || s.tokens.size() != s.count * s.tokens_per_entry)
      throw std::invalid_argument("write_medit_mesh: section " + s.keyword + " has the wrong number of tokens");
    out += s.keyword + "\n";
    internal::append_integer(out, (long long)(s.count));
    out += '\n';
    for(std::size_t i = 0; i < s.tokens.size(); ++i)
      out += s.tokens[i] + ((i + 1) % s.tokens_per_entry == 0 ? "\n" : " ");
    out += '\n';
  }
  out += "End\n";
  internal::write_file_atomically(file_name, out);
}

/// \ingroup PkgMeshGradationIO
/// Writes `sol` as an ASCII Medit `.sol` file (17 significant digits), as
/// `write_medit_mesh()` writes a mesh.
/// \throws as `write_medit_mesh()`.
inline void write_medit_sol(const std::string& file_name, const Medit_sol& sol)
{
  internal::refuse_binary(file_name);
  if(sol.dimension != 2 && sol.dimension != 3)
    throw std::invalid_argument("write_medit_sol: the dimension must be 2 or 3");
  const std::size_t k = sol.components();
  if(sol.values.size() % k != 0)
    throw std::invalid_argument("write_medit_sol: the number of values is not a multiple of the components");
  std::string out;
  out.reserve(25 * sol.values.size() + 128);
  internal::append_header(out, sol.version, sol.dimension);
  out += "SolAtVertices\n";
  internal::append_integer(out, (long long)(sol.number_of_vertices()));
  out += "\n1 ";
  internal::append_integer(out, int(sol.type));
  out += '\n';
  for(std::size_t i = 0; i < sol.values.size(); ++i) {
    internal::append_number(out, sol.values[i]);
    out += (i + 1) % k == 0 ? '\n' : ' ';
  }
  out += "\nEnd\n";
  internal::write_file_atomically(file_name, out);
}

// ---------------------------------------------------------------- conversions

/// \ingroup PkgMeshGradationIO
/// The sizes of a scalar field, one per vertex.
/// \throws std::invalid_argument for a tensor field.
inline std::vector<double> sizes_from_sol(const Medit_sol& sol)
{
  if(sol.type != Medit_sol_type::scalar)
    throw std::invalid_argument("sizes_from_sol: the field holds tensors, not sizes");
  return sol.values;
}

/// \ingroup PkgMeshGradationIO
/// The tensors of a tensor field of dimension D (file order m11 m12 m22 [m13 m23 m33]).
/// \tparam D 2 or 3.
/// \throws std::invalid_argument for a scalar field or another dimension.
template <int D>
std::vector<Eigen::Matrix<double, D, D> > metrics_from_sol(const Medit_sol& sol)
{
  static_assert(D == 2 || D == 3, "metrics_from_sol: D is 2 or 3");
  if(sol.type != Medit_sol_type::tensor || sol.dimension != D)
    throw std::invalid_argument("metrics_from_sol: the field does not hold " + std::to_string(D) + "D tensors");
  std::vector<Eigen::Matrix<double, D, D> > M(sol.number_of_vertices());
  const std::size_t k = sol.components();
  for(std::size_t i = 0; i < M.size(); ++i) {
    const double* c = &sol.values[i * k];
    if constexpr(D == 2)
      M[i] << c[0], c[1], c[1], c[2];
    else
      M[i] << c[0], c[1], c[3], c[1], c[2], c[4], c[3], c[4], c[5];
  }
  return M;
}

/// \ingroup PkgMeshGradationIO
/// A scalar field of the given dimension, one size per vertex.
inline Medit_sol sol_from_sizes(const std::vector<double>& sizes, int dimension)
{
  Medit_sol s;
  s.dimension = dimension;
  s.type = Medit_sol_type::scalar;
  s.values = sizes;
  return s;
}

/// \ingroup PkgMeshGradationIO
/// A tensor field; the upper triangle of each matrix is written
/// (a matrix is assumed symmetric, as the gradation functions keep it).
/// \tparam D 2 or 3.
template <int D>
Medit_sol sol_from_metrics(const std::vector<Eigen::Matrix<double, D, D> >& metrics)
{
  static_assert(D == 2 || D == 3, "sol_from_metrics: D is 2 or 3");
  Medit_sol s;
  s.dimension = D;
  s.type = Medit_sol_type::tensor;
  s.values.reserve(metrics.size() * (D == 2 ? 3 : 6));
  for(const auto& M : metrics) {
    if constexpr(D == 2)
      s.values.insert(s.values.end(), {M(0, 0), M(0, 1), M(1, 1)});
    else
      s.values.insert(s.values.end(), {M(0, 0), M(0, 1), M(1, 1), M(0, 2), M(1, 2), M(2, 2)});
  }
  return s;
}

} // namespace IO
} // namespace Mesh_gradation
} // namespace CGAL

#endif // CGAL_MESH_GRADATION_IO_MEDIT_H
