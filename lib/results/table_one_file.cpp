#include "results/table_one_file.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "io/json_file.hpp"
#include "io/remake_hint.hpp"
#include "results/average_file.hpp"
#include "results/json_reader.hpp"

namespace rbc::results {

json to_json(const TableOneFit& t) {
  json rows = json::array(), matches = json::array();
  for (const TableOneLine& r : t.rows)
    rows.push_back({{"fibrinogen_mg_ml", r.fibrinogen_mg_ml},
                    {"energy_uJ_m2", r.energy_uj_m2},
                    {"eps_bar", r.eps_bar},
                    {"fitted", r.fitted},
                    {"relative_residual", r.relative_residual},
                    {"eps_bar_per_uJ_m2", r.eps_bar_per_uj_m2},
                    {"off_the_line", r.off_the_line}});
  for (const ExactMatch& m : t.exact_reading.eps_bar)
    matches.push_back({{"eps_bar", m.eps_bar},
                       {"printed_in_row", m.printed_in_row},
                       {"energy_of_row", m.energy_of_row ? json(*m.energy_of_row) : json(nullptr)},
                       {"energy_at_exact_ratio_uJ_m2", m.energy_at_exact_ratio_uj_m2}});
  const ExactReading& x = t.exact_reading;
  return {{"schema", table_one_schema},
          {"fit", "table_one"},
          {"model", t.model},
          {"k_per_uJ_m2", to_json(t.k_per_uj_m2)},
          {"radius_um", t.radius_um},
          {"implied_kappa_J", t.implied_kappa_j},
          {"implied_kappa_kT_310K", t.implied_kappa_kt_310k},
          {"tolerance", t.tolerance},
          {"rows", rows},
          {"rows_off_the_line", t.rows_off_the_line},
          {"exact_reading", {{"eps_bar_per_uJ_m2", x.eps_bar_per_uj_m2},
                             {"rows_sharing_it", x.rows_sharing_it},
                             {"eps_bar_matching_some_energy", x.eps_bar_matching_some_energy},
                             {"implied_kappa_J", x.implied_kappa_j},
                             {"eps_bar", matches}}}};
}

TableOneFit table_one_from_json(const json& j, const std::string& origin) {
  if (!j.is_object() || j.value("fit", "") != "table_one")
    throw std::invalid_argument(origin + ": not an rbc-fit output of kind table_one");
  const Reader r(j, origin, "fit file");
  r.require_schema(table_one_schema, "rbc-fit");
  TableOneFit t;
  t.model = r.has("model") ? r.text("model") : "";
  t.k_per_uj_m2 = r.required_estimate("k_per_uJ_m2");
  t.radius_um = r.number("radius_um");
  t.implied_kappa_j = r.number("implied_kappa_J");
  t.implied_kappa_kt_310k = r.number("implied_kappa_kT_310K");
  t.tolerance = r.number("tolerance");
  t.rows_off_the_line = static_cast<int>(r.integer("rows_off_the_line"));
  const json& rows = j.contains("rows") && j["rows"].is_array() ? j["rows"] : throw std::invalid_argument(origin + ": fit file lacks \"rows\"");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Reader x(rows[i], origin, "fit file", fmt::format("rows.{}.", i));
    t.rows.push_back({x.number("fibrinogen_mg_ml"), x.number("energy_uJ_m2"), x.number("eps_bar"), x.number("fitted"),
                      x.number("relative_residual"), x.number("eps_bar_per_uJ_m2"), x.boolean("off_the_line")});
  }
  const Reader e = r.at("exact_reading");
  t.exact_reading.eps_bar_per_uj_m2 = e.number("eps_bar_per_uJ_m2");
  t.exact_reading.rows_sharing_it = static_cast<int>(e.integer("rows_sharing_it"));
  t.exact_reading.eps_bar_matching_some_energy = static_cast<int>(e.integer("eps_bar_matching_some_energy"));
  t.exact_reading.implied_kappa_j = e.number("implied_kappa_J");
  const json& matches = j["exact_reading"].contains("eps_bar") && j["exact_reading"]["eps_bar"].is_array()
                            ? j["exact_reading"]["eps_bar"]
                            : throw std::invalid_argument(origin + ": fit file lacks \"exact_reading.eps_bar\"");
  for (std::size_t i = 0; i < matches.size(); ++i) {
    const Reader m(matches[i], origin, "fit file", fmt::format("exact_reading.eps_bar.{}.", i));
    ExactMatch x{m.number("eps_bar"), static_cast<std::size_t>(m.integer("printed_in_row")), std::nullopt,
                 m.number("energy_at_exact_ratio_uJ_m2")};
    if (m.has("energy_of_row")) x.energy_of_row = static_cast<std::size_t>(m.integer("energy_of_row"));
    t.exact_reading.eps_bar.push_back(x);
  }
  return t;
}

TableOneFit read_table_one(const std::string& path) {
  return io::with_remake_hint(path, [&] { return table_one_from_json(io::read_json_file(path), path); });
}

}  // namespace rbc::results
