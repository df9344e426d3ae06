// docs/scene.md against the code: every key the scene parser knows has a row whose default is
// the code's default, and every row names a key the parser accepts, so the reference cannot
// drift from lib/units/scene.hpp.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "units/scene.hpp"

namespace rbc::units {
namespace {

/// The reference table's rows: `section.key` -> default cell text (the backquotes removed).
std::map<std::string, std::string> documented_keys() {
  std::ifstream in(RBC_SOURCE_DIR "/docs/scene.md");
  std::map<std::string, std::string> rows;
  for (std::string line; std::getline(in, line);) {
    if (!line.starts_with("| `")) continue;
    std::vector<std::string> cells;
    std::stringstream s(line.substr(1));
    for (std::string cell; std::getline(s, cell, '|');) cells.push_back(cell);
    const auto unquote = [](std::string c) {
      const auto a = c.find('`'), b = c.rfind('`');
      return a == std::string::npos || a == b ? std::string() : c.substr(a + 1, b - a - 1);
    };
    if (cells.size() >= 5) rows[unquote(cells[0])] = cells[4].find("none") != std::string::npos ? "none" : unquote(cells[4]);
  }
  return rows;
}

/// The code's keys and defaults, read from the canonical text of a default scene.
std::map<std::string, std::string> code_keys() {
  std::map<std::string, std::string> keys;
  std::istringstream text(to_toml(Scene{}));
  std::string section;
  for (std::string line; std::getline(text, line);) {
    if (line.starts_with("[")) section = line.substr(1, line.size() - 2);
    else if (const auto eq = line.find(" = "); eq != std::string::npos) keys[section + "." + line.substr(0, eq)] = line.substr(eq + 3);
  }
  keys["cells.count"] = "none";  // optional: absent from a default scene
  return keys;
}

TEST(SceneReference, EveryKeyOfTheCodeIsDocumentedWithItsDefault) {
  const auto documented = documented_keys();
  const auto code = code_keys();
  ASSERT_GT(code.size(), 25u);
  for (const auto& [key, value] : code) {
    const auto row = documented.find(key);
    ASSERT_NE(row, documented.end()) << key << " is missing from docs/scene.md";
    EXPECT_EQ(row->second, value) << key << ": docs/scene.md gives another default";
  }
}

TEST(SceneReference, EveryDocumentedKeyIsAKeyTheParserAccepts) {
  for (const auto& [key, value] : documented_keys()) {
    const auto dot = key.find('.');
    ASSERT_NE(dot, std::string::npos) << key;
    if (value == "none") continue;
    const std::string text = "[" + key.substr(0, dot) + "]\n" + key.substr(dot + 1) + " = " + value + "\n";
    EXPECT_NO_THROW(parse_scene(text, "docs/scene.md")) << text;
  }
  EXPECT_THROW(parse_scene("[cells]\nhematokrit = 0.1\n", "x"), std::invalid_argument);  // the check itself can fail
}

}  // namespace
}  // namespace rbc::units
