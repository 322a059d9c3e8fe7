// SPDX-License-Identifier: BSD-3-Clause
// Self-contained pages: the bundle and the data inlined into one HTML file (page.hpp).
#include "page.hpp"

#include <bit>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sinew/detail/atomic_write.hpp"
#include "sinew/error.hpp"
#include "sinew/model/resources.hpp"
#include "sinew/report/report.hpp"

namespace sinew::report {

// $SINEW_WEB_DIR, else share/sinew/web beside the libraries (resource_dir).
std::string web_dir() {
  if (const char* env = std::getenv("SINEW_WEB_DIR"); env && *env) return env;
  return resource_dir("web");
}

namespace detail {
namespace {

static_assert(std::endian::native == std::endian::little, "the pages store little-endian floats");

std::string base64(const unsigned char* p, std::size_t n) {
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  for (std::size_t i = 0; i < n; i += 3) {
    const unsigned v = (p[i] << 16) | ((i + 1 < n ? p[i + 1] : 0) << 8) | (i + 2 < n ? p[i + 2] : 0);
    out += abc[(v >> 18) & 63];
    out += abc[(v >> 12) & 63];
    out += i + 1 < n ? abc[(v >> 6) & 63] : '=';
    out += i + 2 < n ? abc[v & 63] : '=';
  }
  return out;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// Inside <script>, "</script" or "<!--" would end or confuse the element. '<' only occurs inside
// JSON strings, where \u003c is the same character.
std::string script_safe_json(const nlohmann::json& data) {
  const std::string s = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    if (c == '<') out += "\\u003c";
    else out += c;
  }
  return out;
}

std::string read_bundle(const std::string& name) {
  const std::filesystem::path path = std::filesystem::path(web_dir()) / name;
  std::ifstream f(path, std::ios::binary);
  if (!f)
    throw Error("the page script '" + path.string() +
                "' is missing: build the sinew_web target (needs node and npm; scripts/web.sh runs npm ci) "
                "or point SINEW_WEB_DIR at a directory holding " + name);
  std::ostringstream os;
  os << f.rdbuf();
  std::string js = os.str();
  // esbuild escapes "</script" in strings; a bundle that still has one would end the element early.
  for (std::size_t i = js.find("</script"); i != std::string::npos; i = js.find("</script", i)) js.replace(i, 2, "<\\/");
  return js;
}

}  // namespace

std::string base64_f32(const std::vector<float>& values) {
  return base64(reinterpret_cast<const unsigned char*>(values.data()), values.size() * sizeof(float));
}
std::string base64_f64(const std::vector<double>& values) {
  return base64(reinterpret_cast<const unsigned char*>(values.data()), values.size() * sizeof(double));
}

std::string page(const std::string& title, const nlohmann::json& data, const std::string& bundle) {
  const std::string js = read_bundle(bundle);
  return "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
         html_escape(title) + "</title>\n</head>\n<body>\n<div id=\"app\"></div>\n" +
         "<script type=\"application/json\" id=\"sinew-data\">" + script_safe_json(data) + "</script>\n<script>" + js +
         "</script>\n</body>\n</html>\n";
}

void write_file(const std::string& path, const std::string& text) { sinew::detail::write_file_atomically(path, text); }

void check_finite(double x, const std::string& what) {
  if (!std::isfinite(x)) throw ArgumentError(what + " must be finite");
}

void check_phase(const Phase& p) {
  check_finite(p.t_start, "phase '" + p.name + "': t_start");
  check_finite(p.t_end, "phase '" + p.name + "': t_end");
  if (p.t_end < p.t_start) throw ArgumentError("phase '" + p.name + "': t_end is before t_start");
}

nlohmann::json phases_json(const std::vector<Phase>& phases) {
  nlohmann::json out = nlohmann::json::array();
  for (const Phase& p : phases) out.push_back({{"name", p.name}, {"t_start", p.t_start}, {"t_end", p.t_end}});
  return out;
}

}  // namespace detail
}  // namespace sinew::report
