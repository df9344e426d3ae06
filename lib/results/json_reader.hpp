#pragma once
// Reading a JSON document of the results layer key by key (internal to results/): every value
// checked for its kind, every refusal one line naming the file, the document and the key's path.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "results/average.hpp"

namespace rbc::results {

using nlohmann::json;

// Reading one document, with the path of each key for the refusal.
class Reader {
 public:
  /// `document` names the kind of file in the refusals ("avg.json", "fit file").
  Reader(const json& j, std::string origin, std::string document, std::string path = "")
      : j_(j), origin_(std::move(origin)), document_(std::move(document)), path_(std::move(path)) {}

  bool has(const char* key) const { return j_.contains(key) && !j_[key].is_null(); }
  Reader at(const char* key) const {
    if (!j_.contains(key)) fail(key, "lacks");
    return {j_[key], origin_, document_, path_ + key + "."};
  }
  double number(const char* key) const {
    const json& v = present(key);
    if (!v.is_number()) fail(key, "is not a number in");
    return v.get<double>();
  }
  long integer(const char* key) const {
    const json& v = present(key);
    if (!v.is_number_integer()) fail(key, "is not an integer in");
    return v.get<long>();
  }
  bool boolean(const char* key) const {
    const json& v = present(key);
    if (!v.is_boolean()) fail(key, "is not true or false in");
    return v.get<bool>();
  }
  std::string text(const char* key) const {
    const json& v = present(key);
    if (!v.is_string()) fail(key, "is not a string in");
    return v.get<std::string>();
  }
  std::vector<double> numbers(const char* key) const {
    const json& v = present(key);
    if (!v.is_array()) fail(key, "is not an array in");
    std::vector<double> out;
    for (const json& x : v) {
      if (!x.is_number()) fail(key, "holds a value that is not a number in");
      out.push_back(x.get<double>());
    }
    return out;
  }
  std::optional<double> optional_number(const char* key) const {
    if (!has(key)) return std::nullopt;
    return number(key);
  }
  Estimate estimate() const {
    return {number("mean"), number("stderr"), optional_number("replica_sd")};
  }
  std::optional<Estimate> optional_estimate(const char* key) const {
    if (!has(key)) return std::nullopt;
    return at(key).estimate();
  }
  Estimate required_estimate(const char* key) const { return at(key).estimate(); }

  /// Refuses a document of another layout version than `expected` (no "schema" key: version 1,
  /// written before the key existed); `stage` is the program that writes this version.
  void require_schema(int expected, const char* stage) const {
    const int schema = j_.contains("schema") ? static_cast<int>(integer("schema")) : 1;
    if (schema != expected)
      throw std::invalid_argument(fmt::format("{}: {} of schema version {}, this build reads version {}; remake it with this build's {}",
                                              origin_, document_, schema, expected, stage));
  }

 private:
  const json& present(const char* key) const {
    if (!j_.contains(key)) fail(key, "lacks");
    return j_[key];
  }
  // "lacks" or "is not ... in": the refusal reads `avg.json lacks "a.b"` or `avg.json key "a.b" is not ...`.
  [[noreturn]] void fail(const char* key, const std::string& what) const {
    const std::string name = path_ + key;
    if (what == "lacks") throw std::invalid_argument(fmt::format("{}: {} lacks \"{}\"", origin_, document_, name));
    throw std::invalid_argument(
        fmt::format("{}: {} key \"{}\" {}", origin_, document_, name, what.substr(0, what.size() - 3)));
  }

  const json& j_;
  std::string origin_;
  std::string document_;
  std::string path_;
};

/// A case as avg.json writes it (results/average_file.hpp); `seed` and `strain` where the
/// document may lack them (files written before those keys existed), else both required.
inline Case read_case(const Reader& c, std::optional<long> seed, std::optional<double> strain) {
  return {c.number("capillary"),      c.number("viscosity_contrast"), c.number("adhesion_energy"),
          c.number("reynolds"),       c.number("radius_lattice"),     c.integer("width"),
          c.integer("length"),        c.text("collision"),            c.text("kernel"),
          c.number("tau_out"),        seed && !c.has("seed") ? *seed : c.integer("seed"),
          strain && !c.has("strain") ? *strain : c.number("strain")};
}

}  // namespace rbc::results
