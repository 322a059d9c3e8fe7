// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// How frames reach the slaves: an interface with an in-process implementation (a SimBus called
// on send, optionally on a manual clock for fast deterministic tests) and AF_PACKET raw sockets
// (raw_socket.hpp).
#include <array>
#include <span>

#include "sinew/fieldbus/frame.hpp"
#include "sinew/rt/clock.hpp"

namespace sinew::fieldbus {

class SimBus;

class Transport {
 public:
  virtual ~Transport() = default;
  /// Sends one frame; false when the link refused it.
  virtual bool send(std::span<const std::uint8_t> frame) noexcept = 0;
  /// Receives one EtherCAT frame within `timeout`: its length, 0 on timeout, -1 on error.
  virtual int receive(std::span<std::uint8_t> buf, rt::Nanos timeout) noexcept = 0;
  /// The master's clock (DC reference) and a sleep on it.
  virtual rt::Nanos now() const noexcept { return rt::now_ns(); }
  virtual void sleep(rt::Nanos dt) noexcept { rt::sleep_until(rt::now_ns() + dt); }
};

/// In-process: the frame goes through the SimBus's slaves during send().
class SimTransport : public Transport {
 public:
  /// `manual_clock`: time starts at 1 s and moves only by sleep() / advance(), and by
  /// `per_frame_ns` on each frame.
  explicit SimTransport(SimBus& bus, bool manual_clock = false, rt::Nanos per_frame_ns = 0) noexcept
      : bus_(bus), manual_(manual_clock), per_frame_(per_frame_ns) {}
  bool send(std::span<const std::uint8_t> frame) noexcept override;
  int receive(std::span<std::uint8_t> buf, rt::Nanos timeout) noexcept override;
  rt::Nanos now() const noexcept override { return manual_ ? time_ : rt::now_ns(); }
  void sleep(rt::Nanos dt) noexcept override;
  void advance(rt::Nanos dt) noexcept { time_ += dt; }

 private:
  SimBus& bus_;
  bool manual_;
  rt::Nanos per_frame_;
  rt::Nanos time_ = rt::kSecond;
  std::array<std::uint8_t, kMaxFrame> pending_{};
  std::size_t len_ = 0;
};

}  // namespace sinew::fieldbus
