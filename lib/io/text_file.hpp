#pragma once
// A whole text file (a scene, a study's seeds, a table to embed), refused with a one-line reason
// naming it when it cannot be opened.
#include <string>

namespace rbc::io {

/// Throws std::invalid_argument("<path>: cannot open") if the file cannot be opened.
std::string read_text_file(const std::string& path);

}  // namespace rbc::io
