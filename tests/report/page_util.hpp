// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Test helpers: a fake page bundle in a temporary SINEW_WEB_DIR (the pages' structure and data are
// tested without node; the browser test runs the real bundles), and reading a page's data back.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sinew::test {

// The fake bundle has a "</script>" in a string, which the writer must neutralise.
inline const char* kFakeBundle = "window.sinewFake = '</script><b>';";

class FakeWebDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("sinew-web-" + std::to_string(::getpid()) + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    for (const char* name : {"report.bundle.js", "replay.bundle.js"}) std::ofstream(dir_ / name) << kFakeBundle;
    ::setenv("SINEW_WEB_DIR", dir_.c_str(), 1);
  }
  void TearDown() override {
    ::unsetenv("SINEW_WEB_DIR");
    std::filesystem::remove_all(dir_);
  }
  std::filesystem::path dir_;
};

// The JSON of <script type="application/json" id="sinew-data">.
inline nlohmann::json page_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"sinew-data\">";
  const std::size_t a = html.find(open);
  EXPECT_NE(a, std::string::npos);
  const std::size_t b = html.find("</script>", a);
  return nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
}

template <class T>
std::vector<T> decode(const std::string& b64) {
  std::vector<unsigned char> bytes;
  unsigned v = 0;
  int bits = 0;
  for (const char c : b64) {
    const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const char* p = std::strchr(abc, c);
    if (c == '=' || !p) break;
    v = (v << 6) | static_cast<unsigned>(p - abc);
    bits += 6;
    if (bits >= 8) bits -= 8, bytes.push_back(static_cast<unsigned char>((v >> bits) & 255));
  }
  std::vector<T> out(bytes.size() / sizeof(T));
  std::memcpy(out.data(), bytes.data(), out.size() * sizeof(T));
  return out;
}

}  // namespace sinew::test
