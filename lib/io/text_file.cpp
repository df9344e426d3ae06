#include "io/text_file.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rbc::io {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace rbc::io
