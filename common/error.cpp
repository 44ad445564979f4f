#include "common/error.h"

#include <cstdio>

namespace usc {

std::string one_line(const std::string& msg) {
  // Most messages have no control character: one scan, one copy.
  bool clean = true;
  for (unsigned char c : msg) clean &= c >= 0x20 && c != 0x7f;
  if (clean) return msg;
  std::string out;
  out.reserve(msg.size());
  for (unsigned char c : msg) {
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else out += static_cast<char>(c);
  }
  return out;
}

std::string located(const std::string& file, int line, int column, const std::string& field,
                    const std::string& message) {
  std::string out = file;
  if (line > 0) {
    out += ":" + std::to_string(line);
    if (column > 0) out += ":" + std::to_string(column);
  }
  out += ": ";
  if (!field.empty()) out += field + ": ";
  return out + message;
}

}  // namespace usc
