// SPDX-License-Identifier: BSD-3-Clause
// AF_PACKET transport (packet(7)): SOCK_RAW bound to (ifindex, ETH_P 0x88A4), our own outgoing
// frames ignored (PACKET_IGNORE_OUTGOING, Linux 4.20), qdisc bypassed, ppoll for sub-ms timeouts.
#include "sinew/fieldbus/raw_socket.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <linux/if_packet.h>
#include <net/if.h>
#include <poll.h>
#include <sched.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "sinew/fieldbus/master.hpp"

#ifndef PACKET_IGNORE_OUTGOING
#define PACKET_IGNORE_OUTGOING 23
#endif

namespace sinew::fieldbus {

namespace {
// Runs f() with the calling thread inside network namespace `ns` (empty: as is).
template <class F>
void in_netns(const std::string& ns, F f) {
  if (ns.empty()) return f();
  const int self = open("/proc/self/ns/net", O_RDONLY | O_CLOEXEC);
  const int target = open(("/run/netns/" + ns).c_str(), O_RDONLY | O_CLOEXEC);
  if (self < 0 || target < 0 || setns(target, CLONE_NEWNET) != 0) {
    const std::string err = std::strerror(errno);
    if (self >= 0) close(self);
    if (target >= 0) close(target);
    throw FieldbusError("cannot enter network namespace " + ns + ": " + err);
  }
  close(target);
  try {
    f();
  } catch (...) {
    setns(self, CLONE_NEWNET);
    close(self);
    throw;
  }
  setns(self, CLONE_NEWNET);
  close(self);
}
}  // namespace

RawSocketTransport::RawSocketTransport(const std::string& ifname, const std::string& netns) {
  in_netns(netns, [&] {
    fd_ = socket(AF_PACKET, SOCK_RAW | SOCK_CLOEXEC, htons(kEtherType));
    if (fd_ < 0) throw FieldbusError("raw socket: " + std::string(std::strerror(errno)) + " (needs root or CAP_NET_RAW)");
    const unsigned idx = if_nametoindex(ifname.c_str());
    if (idx == 0) {
      close(fd_);
      throw FieldbusError("no network interface '" + ifname + "'");
    }
    const int one = 1;
    setsockopt(fd_, SOL_PACKET, PACKET_IGNORE_OUTGOING, &one, sizeof one);
    setsockopt(fd_, SOL_PACKET, PACKET_QDISC_BYPASS, &one, sizeof one);
    sockaddr_ll sa{};
    sa.sll_family = AF_PACKET;
    sa.sll_protocol = htons(kEtherType);
    sa.sll_ifindex = static_cast<int>(idx);
    if (bind(fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0) {
      const std::string err = std::strerror(errno);
      close(fd_);
      throw FieldbusError("bind to " + ifname + ": " + err);
    }
  });
}

RawSocketTransport::~RawSocketTransport() {
  if (fd_ >= 0) close(fd_);
}

bool RawSocketTransport::send(std::span<const std::uint8_t> frame) noexcept {
  return ::send(fd_, frame.data(), frame.size(), 0) == static_cast<ssize_t>(frame.size());
}

int RawSocketTransport::receive(std::span<std::uint8_t> buf, rt::Nanos timeout) noexcept {
  const rt::Nanos end = rt::now_ns() + timeout;
  for (;;) {
    const ssize_t n = recv(fd_, buf.data(), buf.size(), MSG_DONTWAIT);
    if (n >= 14 && buf[12] == (kEtherType >> 8) && buf[13] == (kEtherType & 0xff)) return static_cast<int>(n);
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) return -1;
    if (n >= 0) continue;  // not ours
    const rt::Nanos left = end - rt::now_ns();
    if (left <= 0) return 0;
    if (busy_) continue;
    pollfd p{fd_, POLLIN, 0};
    const timespec ts = rt::to_timespec(left);
    if (ppoll(&p, 1, &ts, nullptr) < 0 && errno != EINTR) return -1;
  }
}

}  // namespace sinew::fieldbus
