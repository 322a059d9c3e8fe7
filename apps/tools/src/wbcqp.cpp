// SPDX-License-Identifier: BSD-3-Clause
// WBCQP001 reader: little-endian int32 header and CSC patterns, then one float64 record per tick
//   t, c0, Hx[nnzH], g[n], Ax[nnzA], b[m_eq], Cx[nnzC], l[m_in], u[m_in], lb[n], ub[n]
#include "tools/wbcqp.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

#include "sinew/error.hpp"

namespace sinew::qp::bench {

namespace {
std::vector<char> read_all(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error(path + ": cannot open the file");
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

struct Reader {
  const std::vector<char>& buf;
  const std::string& path;
  std::size_t pos = 0;
  // Every read names its field, so that a truncated file says where it ends.
  void need(std::size_t bytes, const std::string& field) const {
    if (bytes > buf.size() - std::min(pos, buf.size()))
      throw Error(path + ": truncated: the file ends at byte " + std::to_string(buf.size()) + " inside " + field);
  }
  template <class T>
  T get(const std::string& field) {
    need(sizeof(T), field);
    T v;
    std::memcpy(&v, buf.data() + pos, sizeof(T));
    pos += sizeof(T);
    return v;
  }
  // count is checked against the bytes left before anything is allocated
  std::vector<int> ints(long long count, const std::string& field) {
    need(static_cast<std::size_t>(count) * 4, field);
    std::vector<int> v(static_cast<std::size_t>(count));
    for (auto& e : v) e = get<std::int32_t>(field);
    return v;
  }
};

// CSC pattern of a rows x n matrix: colptr[0] = 0, non-decreasing, colptr[n] = nnz (then every
// pointer indexes rowind), row indices in [0, rows) and strictly ascending within a column (a
// repeated entry would overwrite another's value); H: the upper triangle, row <= column.
void check_csc(const std::string& path, const char* name, const std::vector<int>& p, const std::vector<int>& i, int rows,
               bool upper) {
  const std::string where = path + ": pattern of " + name + ": ";
  if (p.front() != 0) throw Error(where + "colptr[0] is " + std::to_string(p.front()) + ", not 0");
  for (std::size_t c = 0; c + 1 < p.size(); ++c)
    if (p[c] > p[c + 1]) throw Error(where + "column pointers decrease at column " + std::to_string(c));
  if (p.back() != static_cast<int>(i.size()))
    throw Error(where + "colptr[n] is " + std::to_string(p.back()) + ", nnz is " + std::to_string(i.size()));
  for (std::size_t c = 0; c + 1 < p.size(); ++c)
    for (int j = p[c]; j < p[c + 1]; ++j) {
      const int r = i[static_cast<std::size_t>(j)];
      if (r < 0 || r >= rows)
        throw Error(where + "row index " + std::to_string(r) + " (entry " + std::to_string(j) + ") out of range [0, " +
                    std::to_string(rows) + ")");
      if (upper && r > static_cast<int>(c))
        throw Error(where + "row index " + std::to_string(r) + " below the diagonal in column " + std::to_string(c) +
                    " (the file holds the upper triangle)");
      if (j > p[c] && r <= i[static_cast<std::size_t>(j - 1)])
        throw Error(where + "row indices not strictly ascending in column " + std::to_string(c));
    }
}
}  // namespace

Sequence load_sequence(const std::string& path) {
  const std::vector<char> buf = read_all(path);
  Reader rd{buf, path};
  if (buf.size() < 8 || std::memcmp(buf.data(), "WBCQP001", 8) != 0) throw Error(path + ": not a WBCQP001 file (bad magic)");
  rd.pos = 8;
  rd.need(256 - 8, "the header (256 bytes)");
  const std::vector<int> h = rd.ints(16, "the header");
  if (h[0] != 1) throw Error(path + ": unsupported version " + std::to_string(h[0]));
  Sequence s;
  s.path = path;
  s.n = h[1], s.m_eq = h[2], s.m_in = h[3], s.n_ticks = h[4], s.kind = h[13];
  const int nnzH = h[5], nnzA = h[6], nnzC = h[7];
  auto header = [&](const char* field, long long v, long long lo, long long hi) {
    if (v < lo || v > hi)
      throw Error(path + ": header: " + field + " is " + std::to_string(v) + ", out of range [" + std::to_string(lo) +
                  ", " + std::to_string(hi) + "]");
  };
  const long long n = s.n;
  header("n", n, 1, 1 << 16);
  header("m_eq", s.m_eq, 0, 1 << 16);
  header("m_in", s.m_in, 0, 1 << 16);
  header("n_ticks", s.n_ticks, 1, INT32_MAX);
  header("nnzH", nnzH, 0, n * (n + 1) / 2);  // the upper triangle
  header("nnzA", nnzA, 0, s.m_eq * n);
  header("nnzC", nnzC, 0, s.m_in * n);
  s.dt = rd.get<double>("the header");
  s.mu = rd.get<double>("the header");
  s.description.assign(buf.data() + 104, strnlen(buf.data() + 104, 152));
  rd.pos = 256;
  s.Hp = rd.ints(n + 1, "colptr of H"), s.Hi = rd.ints(nnzH, "rowind of H");
  s.Ap = rd.ints(n + 1, "colptr of A_eq"), s.Ai = rd.ints(nnzA, "rowind of A_eq");
  s.Cp = rd.ints(n + 1, "colptr of C"), s.Ci = rd.ints(nnzC, "rowind of C");
  check_csc(path, "H", s.Hp, s.Hi, s.n, true);
  check_csc(path, "A_eq", s.Ap, s.Ai, s.m_eq, false);
  check_csc(path, "C", s.Cp, s.Ci, s.m_in, false);
  if ((3 * (n + 1) + nnzH + nnzA + nnzC) % 2 != 0) rd.pos += 4;
  s.record_size = static_cast<std::size_t>(2 + nnzH + n + nnzA + s.m_eq + nnzC + 2LL * s.m_in + 2 * n);
  const std::size_t record_bytes = s.record_size * sizeof(double);
  const std::size_t left = buf.size() - std::min(rd.pos, buf.size());
  const auto ticks = static_cast<std::size_t>(s.n_ticks);
  const std::string layout = std::to_string(s.n_ticks) + " ticks of " + std::to_string(s.record_size) + " doubles";
  if (rd.pos > buf.size() || left / record_bytes < ticks)  // a division: no overflow for any header
    throw Error(path + ": truncated: the file ends at byte " + std::to_string(buf.size()) + " inside the records (" +
                layout + " after byte " + std::to_string(rd.pos) + ")");
  if (left != record_bytes * ticks)
    throw Error(path + ": " + std::to_string(left - record_bytes * ticks) + " bytes after the last record (" + layout + ")");
  s.data.resize(s.record_size * static_cast<std::size_t>(s.n_ticks));
  std::memcpy(s.data.data(), buf.data() + rd.pos, s.data.size() * sizeof(double));
  return s;
}

double Sequence::tick(int k, Problem& p) const {
  if (k < 0 || k >= n_ticks) throw Error(path + ": tick " + std::to_string(k) + " out of range [0, " + std::to_string(n_ticks) + ")");
  if (p.n() != n || p.m_eq() != m_eq || p.m_in() != m_in) p = Problem(n, m_eq, m_in);
  const double* v = data.data() + record_size * static_cast<std::size_t>(k);
  const double c0 = v[1];
  v += 2;
  p.H.setZero();
  for (int c = 0; c < n; ++c)
    for (int j = Hp[c]; j < Hp[c + 1]; ++j) p.H(Hi[j], c) = p.H(c, Hi[j]) = *v++;
  for (int i = 0; i < n; ++i) p.g[i] = *v++;
  p.A.setZero();
  for (int c = 0; c < n; ++c)
    for (int j = Ap[c]; j < Ap[c + 1]; ++j) p.A(Ai[j], c) = *v++;
  for (int i = 0; i < m_eq; ++i) p.b[i] = *v++;
  p.C.setZero();
  for (int c = 0; c < n; ++c)
    for (int j = Cp[c]; j < Cp[c + 1]; ++j) p.C(Ci[j], c) = *v++;
  for (int i = 0; i < m_in; ++i) p.l[i] = *v++;
  for (int i = 0; i < m_in; ++i) p.u[i] = *v++;
  for (int i = 0; i < n; ++i) p.x_min[i] = *v++;
  for (int i = 0; i < n; ++i) p.x_max[i] = *v++;
  return c0;
}

Reference load_reference(const std::string& path, int n) {
  const std::vector<char> buf = read_all(path);
  Reader rd{buf, path};
  if (buf.size() < 16 || std::memcmp(buf.data(), "WBCREF01", 8) != 0) throw Error(path + ": not a WBCREF01 file (bad magic)");
  rd.pos = 8;
  const int rn = rd.get<std::int32_t>("the header"), ticks = rd.get<std::int32_t>("the header");
  if (rn != n) throw Error(path + ": reference has n = " + std::to_string(rn) + ", the sequence " + std::to_string(n));
  Reference ref;
  for (int k = 0; k < ticks; ++k) {
    const std::string field = "the record of tick " + std::to_string(k);
    rd.need((1 + static_cast<std::size_t>(n)) * sizeof(double), field);
    ref.f_best.push_back(rd.get<double>(field));
    Vector x(n);
    for (int i = 0; i < n; ++i) x[i] = rd.get<double>(field);
    ref.x.push_back(x);
  }
  return ref;
}

}  // namespace sinew::qp::bench
