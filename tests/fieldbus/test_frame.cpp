// SPDX-License-Identifier: BSD-3-Clause
// EtherCAT frames against byte vectors worked out by hand from ETG.1000.4 section 5.3, and CoE SDO
// messages against ETG.1000.6 section 5.6.2 / CiA 301 7.2.4.3.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "sinew/fieldbus/coe.hpp"
#include "sinew/fieldbus/frame.hpp"

using namespace sinew::fieldbus;

namespace {
std::vector<std::uint8_t> padded(std::vector<std::uint8_t> v) {
  v.resize(kMinFrame, 0);
  return v;
}
}  // namespace

TEST(Frame, BrdOfAlStatusByteExact) {
  std::array<std::uint8_t, kMaxFrame> buf{};
  FrameBuilder fb(buf);
  ASSERT_NE(fb.add(Command::BRD, 0x05, 0x0000, 0x0130, 2), nullptr);
  // Ethernet: broadcast, source 02:00:00:00:00:01, EtherType 88 A4 (big endian).
  // EtherCAT header: length 14 (10 header + 2 data + 2 WKC), type 1 -> 0x100E little endian.
  // Datagram: BRD (7), index 5, ADP 0, ADO 0x0130, length 2 without "more", IRQ 0, data 0, WKC 0.
  const auto want = padded({0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0x02, 0x00, 0x00, 0x00, 0x00, 0x01, 0x88, 0xa4,
                            0x0e, 0x10,
                            0x07, 0x05, 0x00, 0x00, 0x30, 0x01, 0x02, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00});
  ASSERT_EQ(fb.size(), want.size());
  EXPECT_EQ(std::vector<std::uint8_t>(buf.begin(), buf.begin() + static_cast<long>(fb.size())), want);
}

TEST(Frame, TwoDatagramsWithMoreBitByteExact) {
  std::array<std::uint8_t, kMaxFrame> buf{};
  FrameBuilder fb(buf);
  const std::uint8_t station[2] = {0x03, 0x10};
  const std::uint8_t pd[4] = {0x11, 0x22, 0x33, 0x44};
  fb.add(Command::APWR, 0x01, 0xFFFE, 0x0010, 2, station);  // position 2 (ADP = -2)
  fb.add_logical(Command::LRW, 0x02, 0x00010000, 4, pd);
  // EtherCAT length: (10 + 2 + 2) + (10 + 4 + 2) = 30 -> 0x101E. First datagram's length field
  // 0x8002: 2 bytes, more follow. Logical address 0x00010000: ADP 0x0000, ADO 0x0001.
  const auto want = padded({0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0x02, 0x00, 0x00, 0x00, 0x00, 0x01, 0x88, 0xa4,
                            0x1e, 0x10,
                            0x02, 0x01, 0xfe, 0xff, 0x10, 0x00, 0x02, 0x80, 0x00, 0x00, 0x03, 0x10, 0x00, 0x00,
                            0x0c, 0x02, 0x00, 0x00, 0x01, 0x00, 0x04, 0x00, 0x00, 0x00, 0x11, 0x22, 0x33, 0x44, 0x00, 0x00});
  EXPECT_EQ(std::vector<std::uint8_t>(buf.begin(), buf.begin() + static_cast<long>(fb.size())), want);
  EXPECT_EQ(fb.count(), 2);
  EXPECT_EQ(fb.payload(), 46u);
}

TEST(Frame, DecodesAReturnedFrame) {
  // The APWR + LRW frame above as it comes back from 3 slaves: ADP incremented to 0x0001, WKC 1;
  // LRW data read back and WKC 9 (3 x (write 2 + read 1)).
  std::vector<std::uint8_t> f = padded({0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x02, 0x00, 0x00, 0x00, 0x00, 0x01, 0x88, 0xa4,
                                        0x1e, 0x10,
                                        0x02, 0x01, 0x01, 0x00, 0x10, 0x00, 0x02, 0x80, 0x00, 0x00, 0x03, 0x10, 0x01, 0x00,
                                        0x0c, 0x02, 0x00, 0x00, 0x01, 0x00, 0x04, 0x00, 0x00, 0x00, 0xaa, 0xbb, 0xcc, 0xdd, 0x09, 0x00});
  std::array<Datagram, 4> d;
  ASSERT_EQ(parse_frame(f, d), 2);
  EXPECT_EQ(d[0].cmd, Command::APWR);
  EXPECT_EQ(d[0].adp, 1);
  EXPECT_EQ(d[0].ado, 0x0010);
  EXPECT_TRUE(d[0].more);
  EXPECT_EQ(d[0].length, 2);
  EXPECT_EQ(d[0].wkc, 1);
  EXPECT_EQ(d[1].cmd, Command::LRW);
  EXPECT_EQ(d[1].logical(), 0x00010000u);
  EXPECT_FALSE(d[1].more);
  EXPECT_EQ(get32(d[1].data), 0xddccbbaau);
  EXPECT_EQ(d[1].wkc, 9);
  d[1].set_wkc(7);
  EXPECT_EQ(f[44], 7);
}

TEST(Frame, RejectsMalformed) {
  std::array<Datagram, 4> d;
  std::vector<std::uint8_t> f = padded({0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0, 0, 0, 0, 0, 1, 0x08, 0x00});
  EXPECT_EQ(parse_frame(f, d), -1);  // IPv4, not EtherCAT
  f[12] = 0x88, f[13] = 0xa4;
  f[14] = 0x30, f[15] = 0x10;  // length 48 claims more than the datagram holds
  EXPECT_EQ(parse_frame(f, d), -1);
  f[14] = 0x0e, f[15] = 0x20;  // type 2 is not datagrams
  EXPECT_EQ(parse_frame(f, d), -1);
  std::array<std::uint8_t, kMaxFrame> buf{};
  FrameBuilder fb(buf);
  EXPECT_EQ(fb.add(Command::LRD, 0, 0, 0, 1500), nullptr);  // longer than a frame
  EXPECT_STREQ(to_string(Command::FRMW), "FRMW");
}

TEST(Coe, SdoDownloadExpeditedByteExact) {
  std::array<std::uint8_t, kSdoFrame> b{};
  // 0x6060:00 = 8 (1 byte), mailbox counter 1. Mailbox: length 10, address 0, channel 0,
  // type 3 (CoE) | counter 1 << 4. CoE: service 2 (SDO request) << 12. SDO command 0x2F:
  // ccs 1 (0x20), n = 3 (0x0C), expedited (0x02), size indicated (0x01).
  ASSERT_EQ(encode_sdo({SdoMessage::DownloadRequest, 0x6060, 0, 1, 8, 1}, b), kSdoFrame);
  const std::array<std::uint8_t, kSdoFrame> want = {0x0a, 0x00, 0x00, 0x00, 0x00, 0x13, 0x00, 0x20,
                                                     0x2f, 0x60, 0x60, 0x00, 0x08, 0x00, 0x00, 0x00};
  EXPECT_EQ(b, want);
  SdoMessage m;
  ASSERT_TRUE(decode_sdo(b, m));
  EXPECT_EQ(m.kind, SdoMessage::DownloadRequest);
  EXPECT_EQ(m.index, 0x6060);
  EXPECT_EQ(m.size, 1);
  EXPECT_EQ(m.data, 8u);
  EXPECT_EQ(m.counter, 1);
}

TEST(Coe, UploadResponseAndAbortByteExact) {
  std::array<std::uint8_t, kSdoFrame> b{};
  encode_sdo({SdoMessage::UploadResponse, 0x6064, 0, 4, 0x12345678, 2}, b);
  const std::array<std::uint8_t, kSdoFrame> up = {0x0a, 0x00, 0x00, 0x00, 0x00, 0x23, 0x00, 0x30,
                                                   0x43, 0x64, 0x60, 0x00, 0x78, 0x56, 0x34, 0x12};
  EXPECT_EQ(b, up);
  encode_sdo({SdoMessage::Abort, 0x6040, 0, 4, sdo_abort::NoObject, 3}, b);
  const std::array<std::uint8_t, kSdoFrame> ab = {0x0a, 0x00, 0x00, 0x00, 0x00, 0x33, 0x00, 0x30,
                                                   0x80, 0x40, 0x60, 0x00, 0x00, 0x00, 0x02, 0x06};
  EXPECT_EQ(b, ab);
  SdoMessage m;
  ASSERT_TRUE(decode_sdo(ab, m));
  EXPECT_EQ(m.kind, SdoMessage::Abort);
  EXPECT_EQ(m.data, sdo_abort::NoObject);
  b[5] = 0x14;  // mailbox type 4 is EoE, not CoE
  EXPECT_FALSE(decode_sdo(b, m));
}

TEST(Coe, NormalTransferByteExact) {
  // Upload response of 0x1008:00 = "abc" as a normal transfer: mailbox length 10 + 3, command 0x41
  // (scs 2, size indicated, not expedited), the data field holds the complete size 3, data follow.
  std::array<std::uint8_t, 32> b{};
  const std::uint8_t abc[] = {'a', 'b', 'c'};
  SdoMessage up{.kind = SdoMessage::UploadResponse, .index = 0x1008, .subindex = 0, .counter = 1, .bytes = abc, .nbytes = 3};
  ASSERT_EQ(encode_sdo(up, b), kSdoFrame + 3);
  const std::array<std::uint8_t, 19> want = {0x0d, 0x00, 0x00, 0x00, 0x00, 0x13, 0x00, 0x30, 0x41, 0x08,
                                              0x10, 0x00, 0x03, 0x00, 0x00, 0x00, 'a',  'b',  'c'};
  EXPECT_TRUE(std::equal(want.begin(), want.end(), b.begin()));
  SdoMessage m;
  ASSERT_TRUE(decode_sdo(b, m));
  EXPECT_EQ(m.kind, SdoMessage::UploadResponse);
  ASSERT_EQ(m.nbytes, 3);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(m.bytes), 3), "abc");
  b[12] = 100;  // a complete size beyond this mailbox would need segments
  EXPECT_FALSE(decode_sdo(b, m));
}
