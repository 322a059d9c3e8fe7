// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The element nesting depth of an XML text, measured before it is given to a recursive parser
// (tinyxml2, urdfdom): a document nested deeper than any robot description would exhaust the
// parser's stack or time. A linear scan: comments, CDATA sections, processing instructions and
// declarations are skipped, quoted attribute values too; `<x>` opens, `</x>` closes, `<x/>` does
// neither. Malformed text is left to the parser (the depth is only a bound).
#include <cstddef>
#include <string_view>

namespace sinew::detail {

/// The largest nesting depth of the elements of xml, or stop + 1 as soon as it exceeds stop.
inline std::size_t xml_nesting_depth(std::string_view xml, std::size_t stop) noexcept {
  std::size_t depth = 0, deepest = 0, i = 0;
  const std::size_t n = xml.size();
  auto skip_to = [&](std::string_view end) {
    const std::size_t at = xml.find(end, i);
    i = at == std::string_view::npos ? n : at + end.size();
  };
  while (i < n) {
    if (xml[i] != '<') {
      ++i;
      continue;
    }
    if (xml.compare(i, 4, "<!--") == 0) {
      skip_to("-->");
    } else if (xml.compare(i, 9, "<![CDATA[") == 0) {
      skip_to("]]>");
    } else if (i + 1 < n && (xml[i + 1] == '?' || xml[i + 1] == '!')) {
      skip_to(">");
    } else if (i + 1 < n && xml[i + 1] == '/') {
      if (depth > 0) --depth;
      skip_to(">");
    } else {  // a start tag: to its end, over quoted values
      ++i;
      char quote = 0;
      bool self_closing = false;
      while (i < n) {
        const char c = xml[i++];
        if (quote) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '>') {
          self_closing = i >= 2 && xml[i - 2] == '/';
          break;
        }
      }
      if (!self_closing && ++depth > deepest) {
        deepest = depth;
        if (deepest > stop) return stop + 1;
      }
    }
  }
  return deepest;
}

}  // namespace sinew::detail
