// SPDX-License-Identifier: BSD-3-Clause
// A veth pair into a namespace of its own (ip-netns(8), veth(4)) and the slave-side server thread.
#include <unistd.h>

#include <cstdlib>

#include "sinew/fieldbus/master.hpp"
#include "sinew/fieldbus/raw_socket.hpp"
#include "sinew/rt/setup.hpp"

namespace sinew::fieldbus {

namespace {
void ip(const std::string& args) {
  const std::string cmd = "ip " + args + " 2>/dev/null";
  if (std::system(cmd.c_str()) != 0) throw FieldbusError("'ip " + args + "' failed (needs root and iproute2)");
}
}  // namespace

bool veth_available(std::string& why) {
  if (geteuid() != 0) {
    why = "needs root (network namespaces, veth and raw sockets)";
    return false;
  }
  if (std::system("ip -V >/dev/null 2>&1") != 0) {
    why = "needs the ip command (Debian package iproute2)";
    return false;
  }
  return true;
}

VethPair::VethPair(const std::string& name) {
  static std::atomic<int> counter{0};
  ns_ = name.empty() ? "snw" + std::to_string(getpid()) + "x" + std::to_string(counter++) : name;
  master_ = ns_ + "m";
  slave_ = ns_ + "s";
  ip("netns add " + ns_);
  try {
    ip("link add " + master_ + " type veth peer name " + slave_);
    ip("link set " + slave_ + " netns " + ns_);
    ip("link set " + master_ + " up");
    ip("-n " + ns_ + " link set " + slave_ + " up");
    // no IPv6 chatter on the EtherCAT link
    std::system(("sysctl -qw net.ipv6.conf." + master_ + ".disable_ipv6=1 >/dev/null 2>&1").c_str());
  } catch (...) {
    std::system(("ip link del " + master_ + " 2>/dev/null; ip netns del " + ns_ + " 2>/dev/null").c_str());
    throw;
  }
}

VethPair::~VethPair() {
  std::system(("ip link del " + master_ + " 2>/dev/null; ip netns del " + ns_ + " 2>/dev/null").c_str());
}

void VethPair::set_link(bool up) { ip("link set " + master_ + (up ? " up" : " down")); }

SlaveServer::SlaveServer(SimBus& bus, const std::string& ifname, const std::string& netns, int priority, int cpu,
                         bool busy_poll)
    : bus_(bus), sock_(ifname, netns) {
  sock_.set_busy_poll(busy_poll);
  thread_ = std::thread([this, priority, cpu] {
    rt::RtSetup setup({.priority = priority, .cpu = cpu});
    std::array<std::uint8_t, kMaxFrame> buf{};
    while (!stop_.load(std::memory_order_relaxed)) {
      const int n = sock_.receive(buf, 2 * rt::kMilli);
      const rt::Nanos t = rt::now_ns();
      if (n <= 0) {
        bus_.advance(t);  // timers run without frames (sync manager watchdog)
        continue;
      }
      if (bus_.process({buf.data(), static_cast<std::size_t>(n)}, t)) {
        buf[6] |= 0x02;  // as an ESC does: the returned frame's source address is marked
        sock_.send({buf.data(), static_cast<std::size_t>(n)});
      }
      frames_.fetch_add(1, std::memory_order_relaxed);
    }
  });
}

SlaveServer::~SlaveServer() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

}  // namespace sinew::fieldbus
