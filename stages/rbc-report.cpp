// rbc-report --profile P --validation figures/validation.md --table1 fits/table1.json
//            --cost figures/cost.md FIGURE... -o figures/index.html :
// one page that opens with the claims table, then the profile's cost per study (rbc-archive
// tally), every figure (its PNG and the caption its study declares) and the seed's Table 1
// as we fit it, so the reproduction can be judged at a glance.
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/json_file.hpp"
#include "io/output_file.hpp"
#include "io/text_file.hpp"
#include "plot/figure.hpp"
#include "results/table_one_file.hpp"
#include "run/stage.hpp"
#include "study/products.hpp"

namespace {

std::string escaped(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

// A Markdown pipe table (rbc-validate's, rbc-archive tally's) as an HTML table; other lines as paragraphs.
std::string table_html(const std::string& md) {
  std::istringstream in(md);
  std::string html, line;
  bool header = true;
  for (std::string line_; std::getline(in, line_);) {
    line = line_;
    if (line.rfind("|", 0) != 0) {
      if (line.rfind("# ", 0) == 0) html += "<h2>" + escaped(line.substr(2)) + "</h2>\n";
      else if (!line.empty()) html += "<p>" + escaped(line) + "</p>\n";  // the level, the bias, what was not judged
      continue;
    }
    if (line.find("---") != std::string::npos) continue;
    if (header) html += "<table>\n";
    html += "<tr>";
    std::size_t from = 1;
    for (std::size_t bar; (bar = line.find('|', from)) != std::string::npos; from = bar + 1) {
      std::string cell = line.substr(from, bar - from);
      const auto a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
      cell = a == std::string::npos ? "" : cell.substr(a, b - a + 1);
      if (cell.size() > 4 && cell.starts_with("**")) cell = cell.substr(2, cell.size() - 4);
      html += fmt::format("<{0}>{1}</{0}>", header ? "th" : "td", escaped(cell));
    }
    html += "</tr>\n";
    header = false;
  }
  return html + (header ? "" : "</table>\n");
}

// Table 1 of the seed with our fit of eps_bar against the AFM energy (rbc-fit table1).
// Table 1 read exactly: the ratio most rows share, and which printed eps_bar match an energy at it.
std::string exact_reading_html(const rbc::results::TableOneFit& t) {
  const rbc::results::ExactReading& x = t.exact_reading;
  std::string where;
  for (const auto& m : x.eps_bar)
    where += fmt::format("{}{} (row {}): {}", where.empty() ? "" : "; ", m.eps_bar, m.printed_in_row + 1,
                         m.energy_of_row ? fmt::format("row {}'s energy", *m.energy_of_row + 1)
                                         : fmt::format("no row's energy (it would be {:.4g} uJ/m^2)", m.energy_at_exact_ratio_uj_m2));
  return fmt::format("<p>Read exactly, {} rows share eps_bar / |E| = {:.4g} (kappa = {:.3g} J), and {} of the {} printed eps_bar "
                     "match some row's energy at that ratio: {}.</p>\n",
                     x.rows_sharing_it, x.eps_bar_per_uj_m2, x.implied_kappa_j, x.eps_bar_matching_some_energy, x.eps_bar.size(), where);
}

std::string table1_html(const std::string& path) {
  if (path.empty()) return "";
  const rbc::results::TableOneFit t = rbc::results::read_table_one(path);
  std::string rows;
  for (const auto& r : t.rows)
    rows += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{:.1f}</td><td>{:.3g}</td><td>{:.0f} %</td><td>{}</td></tr>\n",
                        r.fibrinogen_mg_ml, r.energy_uj_m2, r.eps_bar, r.eps_bar_per_uj_m2, r.fitted, 100 * r.relative_residual,
                        r.off_the_line ? "off the line" : "on it");
  return fmt::format(
      "<h2>Table 1: fibrinogen, adhesion energy, eps_bar</h2>\n<p>The seed's rows with eps_bar / |E| "
      "and a fit through the origin, k = {:.4g} per uJ/m^2 (bending rigidity implied at R0 = {} um: "
      "{:.3g} J = {:.3g} kT): rows more than {:.0f} % off the line are flagged ({} of {}).</p>\n"
      "<table>\n<tr><th>fibrinogen (mg/ml)</th><th>E (uJ/m^2)</th><th>eps_bar (seed)</th>"
      "<th>eps_bar / |E|</th><th>k |E| (fit)</th><th>off by</th><th></th></tr>\n{}</table>\n",
      t.k_per_uj_m2.mean, t.radius_um, t.implied_kappa_j, t.implied_kappa_kt_310k, 100 * t.tolerance, t.rows_off_the_line,
      t.rows.size(), rows) +
         exact_reading_html(t);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Writes figures/index.html: every figure with its caption, and the claims table."};
  std::string profile = "quick", validation, table1, out;
  std::vector<std::string> figures;
  std::string cost;
  bool overwrite = false;
  app.add_option("figures", figures, "figure names (their PNGs sit beside the output)")->required();
  app.add_option("--profile", profile, "profile the figures were made at");
  app.add_option("--validation", validation, "the claims table (rbc-validate)")->check(CLI::ExistingFile);
  app.add_option("--table1", table1, "rbc-fit table1 output")->check(CLI::ExistingFile);
  app.add_option("--cost", cost, "the profile's cost per study (rbc-archive tally)")->check(CLI::ExistingFile);
  std::string studies = "study";
  app.add_option("--studies", studies, "folder of the study files (a figure's caption is its study's)")
      ->capture_default_str()->check(CLI::ExistingDirectory);
  app.add_option("-o,--output", out, "HTML page to write")->required();
  app.add_flag("--overwrite", overwrite, "replace an existing output");
  return rbc::run::stage_main("rbc-report", argc, argv, app, [&] {
    std::string body;
    for (const auto& name : figures) {
      if (!rbc::plot::figure_maker(name)) throw std::invalid_argument("unknown figure \"" + name + "\"");
      const std::filesystem::path study = std::filesystem::path(studies) / (name + ".toml");
      std::string caption = std::filesystem::exists(study) ? rbc::study::product_caption(study.string(), name + ".pdf") : "";
      if (caption.empty()) caption = name;
      body += fmt::format("<figure><img src=\"{0}.png\" alt=\"{0}\"><figcaption><b>{0}</b> — {1} "
                          "(<a href=\"{0}.pdf\">PDF</a>)</figcaption></figure>\n",
                          name, escaped(caption));
    }
    const std::string claims = validation.empty() ? "<p>No claims table (run <code>make validate</code>).</p>\n"
                                                  : table_html(rbc::io::read_text_file(validation));
    const std::string page = fmt::format(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>rbc2d: the seed rebuilt ({0})</title>\n"
        "<style>body{{font-family:sans-serif;max-width:1100px;margin:auto}} figure{{margin:1.5em 0}} "
        "img{{max-width:100%}} table{{border-collapse:collapse;font-size:0.85em}} "
        "td,th{{border:1px solid #aaa;padding:4px;vertical-align:top}}</style></head><body>\n"
        "<h1>rbc2d: red blood cell aggregates in a 2D channel, rebuilt from raw runs</h1>\n"
        "<p>Profile <code>{0}</code> (study/profiles/{0}.toml; cost and accuracy of each profile: "
        "README.md). Every figure below is made by <code>make figures PROFILE={0}</code> from the runs in "
        "runs/{0}/; error bars are standard errors from block averaging.</p>\n{2}{3}{1}{4}</body></html>\n",
        escaped(profile), body, claims, cost.empty() ? "" : table_html(rbc::io::read_text_file(cost)), table1_html(table1));
    rbc::io::OutputFile output(out, overwrite);
    std::ofstream(output.partial()) << page;
    output.commit();
  });
}
