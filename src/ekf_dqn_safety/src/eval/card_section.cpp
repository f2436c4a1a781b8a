#include "ekf_dqn_safety/card_section.h"

#include <cstdarg>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ekf_dqn_safety {

void writeCardSection(const std::string& card_path, const std::string& tag,
                      const std::string& markdown) {
  std::ifstream in(card_path);
  if (!in) throw std::runtime_error("model card " + card_path + " cannot be read");
  std::stringstream old;
  old << in.rdbuf();
  std::string text = old.str();
  const std::string begin = "<!-- begin " + tag + " -->\n", end = "<!-- end " + tag + " -->\n";
  const std::string block = begin + markdown + end;
  const std::size_t b = text.find(begin), e = text.find(end);
  if (b != std::string::npos && e != std::string::npos && e > b) {
    text.replace(b, e + end.size() - b, block);
  } else {
    if (text.find(kKeptSectionsMarker) == std::string::npos)
      text += std::string("\n") + kKeptSectionsMarker + "\n";
    text += "\n" + block;
  }
  std::ofstream out(card_path);
  out << text;
  if (!out) throw std::runtime_error("model card " + card_path + " cannot be written");
}

void appendf(std::string& out, const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  va_list again;
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, fmt, args);
  va_end(args);
  if (n > 0) {
    std::string buf(static_cast<std::size_t>(n) + 1, '\0');
    std::vsnprintf(buf.data(), buf.size(), fmt, again);
    buf.pop_back();
    out += buf;
  }
  va_end(again);
}

}  // namespace ekf_dqn_safety
