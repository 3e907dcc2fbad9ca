#include "common/xml_escape.h"

namespace tiltwing {

std::string escapeXml(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&apos;"; break;
      case '\n': o += "&#10;"; break;
      case '\t': o += "&#9;"; break;
      default: o += c < 0x20 ? '?' : ch;
    }
  }
  return o;
}

}  // namespace tiltwing
