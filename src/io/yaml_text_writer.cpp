#include "io/yaml_text_writer.hpp"

#include <yaml-cpp/emitter.h>

namespace tcsim::io {

// Printable ASCII without '"' and '\' is written as it is; anything else (escapes, UTF-8, bytes
// that are not) goes through yaml-cpp's own double-quoted writer, so the text stays its text.
void TextWriter::append_quoted(std::string& out, const std::string& s) {
  bool plain = true;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u > 0x7e || c == '"' || c == '\\') {
      plain = false;
      break;
    }
  }
  if (plain) {
    out += '"';
    out += s;
    out += '"';
    return;
  }
  YAML::Emitter e;
  e << YAML::DoubleQuoted << s;
  out += e.c_str();
}

}  // namespace tcsim::io
