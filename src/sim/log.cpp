// SPDX-License-Identifier: BSD-3-Clause
// Trajectory logs (include/sinew/sim/log.hpp; the binary layout is include/sinew/sim/log_format.md).
#include "sinew/sim/log.hpp"

#include <bit>
#include <cstring>
#include <fstream>
#include <sstream>
#include <iomanip>

#include "sinew/detail/atomic_write.hpp"
#include "sinew/error.hpp"

namespace sinew::sim {

static_assert(std::endian::native == std::endian::little, "the log format is little-endian; add byte swaps here");

TrajectoryLog::TrajectoryLog(const Simulator& sim, int max_contacts)
    : scene_(sim.scene().name),
      nq_(sim.model().nq),
      nv_(sim.model().nv),
      max_contacts_(std::max(0, max_contacts)),
      dt_(sim.options().dt),
      bodies_(sim.scene().body_names) {
  record_doubles_ = static_cast<std::size_t>(1 + nq_ + nv_ + 7 * nbodies() + 1 + 9 * max_contacts_);
}

void TrajectoryLog::reserve(std::size_t records) { data_.reserve(records * record_doubles_); }

void TrajectoryLog::record(Simulator& sim) {
  const std::size_t start = data_.size();
  data_.resize(start + record_doubles_, 0.0);
  double* r = data_.data() + start;
  *r++ = sim.time();
  for (int i = 0; i < nq_; ++i) *r++ = sim.q()[i];
  for (int i = 0; i < nv_; ++i) *r++ = sim.v()[i];
  SE3 X;
  Vector3 lin, ang;
  for (int b = 0; b < nbodies(); ++b) {
    sim.body_state(b, X, lin, ang);
    const Quaternion Q(X.rotation);
    const double pose[7] = {X.translation.x(), X.translation.y(), X.translation.z(), Q.x(), Q.y(), Q.z(), Q.w()};
    for (double x : pose) *r++ = x;
  }
  const int nc = std::min(sim.ncontacts(), max_contacts_);
  *r++ = nc;
  for (int k = 0; k < nc; ++k) {
    const contact::ContactPoint& c = sim.contacts()[static_cast<std::size_t>(k)];
    const Vector3 f = sim.contact_force(k);
    const double slot[9] = {c.position.x(), c.position.y(), c.position.z(), c.normal.x(), c.normal.y(), c.normal.z(),
                            f.x(), f.y(), f.z()};
    for (double x : slot) *r++ = x;
  }
  ++count_;
}

void TrajectoryLog::write_csv(const std::string& path) const {
  std::ostringstream out;  // written atomically at the end (detail/atomic_write.hpp)
  out << "t";
  for (int i = 0; i < nq_; ++i) out << ",q" << i;
  for (int i = 0; i < nv_; ++i) out << ",v" << i;
  for (const auto& b : bodies_)
    for (const char* s : {"_px", "_py", "_pz", "_qx", "_qy", "_qz", "_qw"}) out << "," << b << s;
  out << ",ncontacts";
  for (int k = 0; k < max_contacts_; ++k)
    for (const char* s : {"_px", "_py", "_pz", "_nx", "_ny", "_nz", "_fx", "_fy", "_fz"}) out << ",c" << k << s;
  out << "\n" << std::setprecision(17);
  for (std::size_t i = 0; i < count_; ++i) {
    const double* r = record_data(i);
    for (std::size_t j = 0; j < record_doubles_; ++j) out << (j ? "," : "") << r[j];
    out << "\n";
  }
  detail::write_file_atomically(path, out.str());
}

namespace {
void put_u32(std::string& s, std::uint32_t x) { s.append(reinterpret_cast<const char*>(&x), 4); }
void put_f64(std::string& s, double x) { s.append(reinterpret_cast<const char*>(&x), 8); }
void put_str(std::string& s, const std::string& x) {
  put_u32(s, static_cast<std::uint32_t>(x.size()));
  s += x;
}
}  // namespace

void TrajectoryLog::write_binary(const std::string& path) const {
  std::string h(kLogMagic, 8);
  put_u32(h, kLogVersion);
  put_u32(h, 0);  // header_size, patched below
  put_u32(h, static_cast<std::uint32_t>(nq_));
  put_u32(h, static_cast<std::uint32_t>(nv_));
  put_u32(h, static_cast<std::uint32_t>(nbodies()));
  put_u32(h, static_cast<std::uint32_t>(max_contacts_));
  put_f64(h, dt_);
  put_u32(h, static_cast<std::uint32_t>(8 * record_doubles_));
  put_u32(h, 0);
  put_str(h, scene_);
  for (const auto& b : bodies_) put_str(h, b);
  h.resize((h.size() + 7) / 8 * 8, '\0');
  const auto size = static_cast<std::uint32_t>(h.size());
  std::memcpy(h.data() + 12, &size, 4);
  h.append(reinterpret_cast<const char*>(data_.data()), 8 * count_ * record_doubles_);
  detail::write_file_atomically(path, h);
}

LogFile read_binary_log(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open");
  const std::string b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t at = 0;
  auto need = [&](std::size_t n) {
    if (at + n > b.size()) throw Error(path + ": truncated header");
  };
  auto u32 = [&] {
    need(4);
    std::uint32_t x;
    std::memcpy(&x, b.data() + at, 4);
    at += 4;
    return x;
  };
  auto str = [&] {
    const std::uint32_t n = u32();
    need(n);
    std::string s = b.substr(at, n);
    at += n;
    return s;
  };
  need(8);
  if (std::memcmp(b.data(), kLogMagic, 8) != 0) throw Error(path + ": not a sinew simulation log (bad magic)");
  at = 8;
  LogFile f;
  f.version = u32();
  if (f.version != kLogVersion) throw Error(path + ": log version " + std::to_string(f.version) + " (this reader knows 1)");
  const std::uint32_t header_size = u32();
  f.nq = u32(), f.nv = u32();
  const std::uint32_t nb = u32();
  f.max_contacts = u32();
  need(8);
  std::memcpy(&f.dt, b.data() + at, 8);
  at += 8;
  const std::uint32_t record_size = u32();
  u32();
  f.scene = str();
  for (std::uint32_t i = 0; i < nb; ++i) f.bodies.push_back(str());
  f.record_doubles = record_size / 8;
  // The header's sizes must agree with each other and with the file (64-bit: no overflow).
  const std::uint64_t expected = 8ull * (1ull + f.nq + f.nv + 7ull * nb + 1ull + 9ull * f.max_contacts);
  if (record_size != expected)
    throw Error(path + ": header field record_size = " + std::to_string(record_size) + " contradicts nq = " +
                std::to_string(f.nq) + ", nv = " + std::to_string(f.nv) + ", nbodies = " + std::to_string(nb) +
                ", max_contacts = " + std::to_string(f.max_contacts) + " (8 (1 + nq + nv + 7 nbodies + 1 + 9 max_contacts) = " +
                std::to_string(expected) + ")");
  if (header_size < at || header_size % 8 != 0)
    throw Error(path + ": header field header_size = " + std::to_string(header_size) + " is not a multiple of 8 at least " +
                std::to_string(at) + " (the end of the scene and body names)");
  if (header_size > b.size())
    throw Error(path + ": header field header_size = " + std::to_string(header_size) + " exceeds the file size " +
                std::to_string(b.size()));
  if ((b.size() - header_size) % record_size != 0)
    throw Error(path + ": truncated records (" + std::to_string(b.size() - header_size) + " bytes after the header, not a multiple of record_size " +
                std::to_string(record_size) + ")");
  f.records.resize((b.size() - header_size) / 8);
  std::memcpy(f.records.data(), b.data() + header_size, b.size() - header_size);
  return f;
}

}  // namespace sinew::sim
