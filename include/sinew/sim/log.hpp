// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Trajectory logs of a simulation: t, q, v, the world pose of every scene body and the contacts
// (position, normal, force) of each recorded step, written as CSV or as a compact little-endian
// binary file for the browser viewer. The format is specified in sim/log_format.md (stable:
// readers check `version`; new fields only ever come with a new version number).
//
// Recording copies into memory (it allocates: call it between steps, not inside a real-time
// loop); reserve() beforehand keeps the copies allocation-free for that many records.
#include <cstdint>
#include <string>
#include <vector>

#include "sinew/sim/simulator.hpp"

namespace sinew::sim {

inline constexpr char kLogMagic[8] = {'S', 'I', 'N', 'E', 'W', 'S', 'I', 'M'};
inline constexpr std::uint32_t kLogVersion = 1;

class TrajectoryLog {
 public:
  /// `max_contacts`: contacts kept per record (the first ones of a step; 0 keeps none).
  explicit TrajectoryLog(const Simulator& sim, int max_contacts = 16);
  void reserve(std::size_t records);
  /// Appends the simulator's current state and last step's contacts.
  void record(Simulator& sim);

  std::size_t size() const { return count_; }
  int nq() const { return nq_; }
  int nv() const { return nv_; }
  int nbodies() const { return static_cast<int>(bodies_.size()); }
  int max_contacts() const { return max_contacts_; }
  /// Doubles per record (see log_format.md): 1 + nq + nv + 7 nbodies + 1 + 9 max_contacts.
  std::size_t record_doubles() const { return record_doubles_; }
  const double* record_data(std::size_t i) const { return data_.data() + i * record_doubles_; }

  /// Throws sinew::Error when the file cannot be written.
  void write_csv(const std::string& path) const;
  void write_binary(const std::string& path) const;

 private:
  std::string scene_;
  int nq_ = 0, nv_ = 0, max_contacts_ = 0;
  double dt_ = 0.0;
  std::vector<std::string> bodies_;
  std::size_t record_doubles_ = 0, count_ = 0;
  std::vector<double> data_;
};

/// A binary log read back (for tests and tools): the header fields and the records.
struct LogFile {
  std::uint32_t version = 0, nq = 0, nv = 0, max_contacts = 0;
  double dt = 0.0;
  std::string scene;
  std::vector<std::string> bodies;
  std::size_t record_doubles = 0;
  std::vector<double> records;  ///< record_doubles per record
  std::size_t size() const { return record_doubles ? records.size() / record_doubles : 0; }
};
/// Throws sinew::Error naming the file and the problem (bad magic, version, truncated).
LogFile read_binary_log(const std::string& path);

}  // namespace sinew::sim
