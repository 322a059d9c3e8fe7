// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Real Ethernet: an AF_PACKET raw socket bound to one interface for EtherType 0x88A4 (packet(7)),
// a veth pair with one end in a network namespace of its own (ip-netns(8), veth(4)), and a
// server thread that runs a SimBus behind the namespaced end, so the master's frames cross the
// Linux network stack as they would to a NIC.
#include <atomic>
#include <string>
#include <thread>

#include "sinew/fieldbus/sim_bus.hpp"
#include "sinew/fieldbus/transport.hpp"

namespace sinew::fieldbus {

class RawSocketTransport : public Transport {
 public:
  /// Opens and binds the socket; throws FieldbusError (needs CAP_NET_RAW). If `netns` is
  /// non-empty the socket is created inside that namespace (by /run/netns/<netns>).
  explicit RawSocketTransport(const std::string& ifname, const std::string& netns = "");
  /// Spin on the socket while waiting instead of sleeping in ppoll (lower latency, one busy CPU).
  void set_busy_poll(bool on) noexcept { busy_ = on; }
  ~RawSocketTransport() override;
  RawSocketTransport(const RawSocketTransport&) = delete;
  RawSocketTransport& operator=(const RawSocketTransport&) = delete;

  bool send(std::span<const std::uint8_t> frame) noexcept override;
  int receive(std::span<std::uint8_t> buf, rt::Nanos timeout) noexcept override;

 private:
  int fd_ = -1;
  bool busy_ = false;
};

/// Whether this process may create namespaces and raw sockets; `why` says what is missing.
bool veth_available(std::string& why);

/// A veth pair "<name>m" (master side, this namespace) and "<name>s" (moved into namespace
/// <name>), both up; removed on destruction. Throws FieldbusError.
class VethPair {
 public:
  explicit VethPair(const std::string& name = "");
  ~VethPair();
  VethPair(const VethPair&) = delete;
  VethPair& operator=(const VethPair&) = delete;
  const std::string& master_if() const { return master_; }
  const std::string& slave_if() const { return slave_; }
  const std::string& netns() const { return ns_; }
  /// Cable pulled / plugged back: the master-side link down or up.
  void set_link(bool up);

 private:
  std::string ns_, master_, slave_;
};

/// Runs `bus` behind `ifname` in `netns` on its own thread: every EtherCAT frame received is
/// processed by the slaves and sent back. Optional SCHED_FIFO priority and CPU.
class SlaveServer {
 public:
  SlaveServer(SimBus& bus, const std::string& ifname, const std::string& netns, int priority = 0, int cpu = -1,
              bool busy_poll = false);
  ~SlaveServer();
  SlaveServer(const SlaveServer&) = delete;
  SlaveServer& operator=(const SlaveServer&) = delete;
  std::int64_t frames() const noexcept { return frames_.load(); }

 private:
  SimBus& bus_;
  RawSocketTransport sock_;
  std::atomic<bool> stop_{false};
  std::atomic<std::int64_t> frames_{0};
  std::thread thread_;
};

}  // namespace sinew::fieldbus
