// rbc-report --profile P --validation figures/validation.md FIGURE... -o figures/index.html :
// one page with every figure (its PNG, caption and data source) and the claims table, so the
// reproduction can be judged at a glance.
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/output_file.hpp"
#include "plot/figure.hpp"
#include "run/stage.hpp"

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

// A Markdown pipe table (rbc-validate's) as an HTML table; other lines as paragraphs.
std::string table_html(const std::string& md) {
  std::istringstream in(md);
  std::string html, line;
  bool header = true;
  for (std::string line_; std::getline(in, line_);) {
    line = line_;
    if (line.rfind("|", 0) != 0) {
      if (line.rfind("# ", 0) == 0) html += "<h2>" + escaped(line.substr(2)) + "</h2>\n";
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Writes figures/index.html: every figure with its caption, and the claims table."};
  std::string profile = "quick", validation, out;
  std::vector<std::string> figures;
  bool overwrite = false;
  app.add_option("figures", figures, "figure names (their PNGs sit beside the output)")->required();
  app.add_option("--profile", profile, "profile the figures were made at");
  app.add_option("--validation", validation, "the claims table (rbc-validate)")->check(CLI::ExistingFile);
  app.add_option("-o,--output", out, "HTML page to write")->required();
  app.add_flag("--overwrite", overwrite, "replace an existing output");
  return rbc::run::stage_main("rbc-report", argc, argv, app, [&] {
    std::string body;
    for (const auto& name : figures) {
      if (!rbc::plot::figure_maker(name)) throw std::invalid_argument("unknown figure \"" + name + "\"");
      body += fmt::format("<figure><img src=\"{0}.png\" alt=\"{0}\"><figcaption><b>{0}</b> — {1} "
                          "(<a href=\"{0}.pdf\">PDF</a>)</figcaption></figure>\n",
                          name, escaped(rbc::plot::figure_caption(name)));
    }
    std::string claims = "<p>No claims table (run <code>make validate</code>).</p>\n";
    if (!validation.empty()) {
      std::ifstream in(validation);
      std::stringstream md;
      md << in.rdbuf();
      claims = table_html(md.str());
    }
    const std::string page = fmt::format(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>rbc2d: the seed rebuilt ({0})</title>\n"
        "<style>body{{font-family:sans-serif;max-width:1100px;margin:auto}} figure{{margin:1.5em 0}} "
        "img{{max-width:100%}} table{{border-collapse:collapse;font-size:0.85em}} "
        "td,th{{border:1px solid #aaa;padding:4px;vertical-align:top}}</style></head><body>\n"
        "<h1>rbc2d: red blood cell aggregates in a 2D channel, rebuilt from raw runs</h1>\n"
        "<p>Profile <code>{0}</code> (study/profiles/{0}.toml; cost and accuracy of each profile: "
        "README.md). Every figure below is made by <code>make figures PROFILE={0}</code> from the runs in "
        "runs/{0}/; error bars are standard errors from block averaging.</p>\n{1}{2}</body></html>\n",
        escaped(profile), body, claims);
    rbc::io::OutputFile output(out, overwrite);
    std::ofstream(output.partial()) << page;
    output.commit();
  });
}
