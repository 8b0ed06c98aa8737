#pragma once
// Text from a bad input file as a message quotes it ("file:line: field:
// reason"); the scenario and parameter loaders share it. It lives in the
// contract, beside the types every library uses, so that the libraries need
// no command-line helper; its namespace is that of the message convention.

#include <cstdio>
#include <string>
#include <string_view>

namespace shoal::cli {

/// Control bytes escaped as \xNN: a NUL would cut the message short.
inline std::string escaped(std::string_view text) {
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", u);
      out += hex;
    } else {
      out += c;
    }
  }
  return out;
}

/// A key: quoted when the message would not show where it ends: when it is
/// empty ("file:8: : reason"), holds control bytes (escaped), a colon or a
/// quote (`: 3` would read as an empty field), or starts or ends with a space.
inline std::string key_text(const std::string& key) {
  const bool plain = !key.empty() && escaped(key) == key && key.find_first_of(":\"") == std::string::npos &&
                     key.front() != ' ' && key.back() != ' ';
  if (plain) return key;
  std::string quoted(1, '"');  // not "\"" + ...: GCC 12 warns falsely (-Wrestrict) on that
  for (const char c : escaped(key)) {
    if (c == '"') quoted += '\\';
    quoted += c;
  }
  quoted += '"';
  return quoted;
}

}  // namespace shoal::cli
