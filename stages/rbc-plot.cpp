// rbc-plot FIGURE DATA.json... -o figures/FIGURE.pdf : writes the tables behind a figure and
// runs gnuplot on figures/FIGURE.gp, making FIGURE.pdf and FIGURE.png.
#include <filesystem>
#include <fstream>

#include "io/json_file.hpp"
#include "io/output_file.hpp"
#include "io/remake_hint.hpp"
#include "plot/figure.hpp"
#include "results/average_file.hpp"
#include "results/optimum_fit_file.hpp"
#include "results/tradeoff_file.hpp"
#include "run/stage.hpp"

namespace fs = std::filesystem;

namespace {

std::string shell_quoted(const std::string& s) {
  if (s.find('\'') != std::string::npos)
    throw std::invalid_argument(s + ": paths with single quotes are not supported");
  return "'" + s + "'";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Makes a figure from avg.json or fit files with gnuplot."};
  std::string name, out, script, profile;
  std::vector<std::string> inputs;
  bool overwrite = false;
  app.add_option("figure", name, "figure name")->required();
  app.add_option("data", inputs, "avg.json or fit files (raw.h5 for shape and time-series figures)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("-o,--output", out, "figure PDF to write (a PNG is written beside it)")
      ->required();
  app.add_option("--script", script, "gnuplot script (default: figures/<figure>.gp)");
  app.add_option("--profile", profile, "the profile whose runs the figure draws, written in its corner")
      ->check([](const std::string& p) { return p.find_first_of("'\"\\\n") == std::string::npos ? "" : "no quotes, backslashes or newlines"; });
  app.add_flag("--overwrite", overwrite, "replace existing outputs");
  return rbc::run::stage_main("rbc-plot", argc, argv, app, [&] {
    const rbc::plot::FigureMaker maker = rbc::plot::figure_maker(name);
    if (!maker) {
      std::string known;
      for (const auto& n : rbc::plot::figure_names()) known += " " + n;
      throw std::invalid_argument("unknown figure \"" + name + "\" (known:" + known + ")");
    }
    if (script.empty()) script = "figures/" + name + ".gp";
    if (!fs::exists(script)) throw std::invalid_argument(script + ": no such gnuplot script");
    if (fs::path(out).extension() != ".pdf")
      throw std::invalid_argument(out + ": the output must be a .pdf");
    rbc::plot::Inputs in;
    for (const auto& path : inputs) {
      if (fs::path(path).extension() == ".h5") {
        in.raws.push_back(path);
        continue;
      }
      nlohmann::json j = rbc::io::read_json_file(path);
      if (rbc::results::is_optimum_fit(j)) {
        in.optima.push_back(rbc::io::with_remake_hint(path, [&] { return rbc::results::optimum_fit_from_json(j, path); }));
        in.optimum_origins.push_back(path);
      } else if (j.is_object() && j.contains("fit")) {
        if (j["fit"] != "tradeoff")
          throw std::invalid_argument(path + ": no figure takes an rbc-fit output of kind " + j["fit"].dump());
        in.tradeoffs.push_back(rbc::io::with_remake_hint(path, [&] { return rbc::results::tradeoff_from_json(j, path); }));
      } else {
        in.averages.push_back(rbc::io::with_remake_hint(path, [&] { return rbc::results::average_from_json(j, path); }));
        in.average_origins.push_back(path);
      }
    }
    const std::string png = fs::path(out).replace_extension(".png").string();
    rbc::io::OutputFile pdf_file(out, overwrite);
    rbc::io::OutputFile png_file(png, overwrite);
    const fs::path dir = fs::path(out).parent_path().empty() ? fs::path(".")
                                                             : fs::path(out).parent_path();
    const fs::path tables = dir / "tables";
    fs::create_directories(tables);
    const auto variables = maker(in, tables.string());
    for (const auto& [terminal, target] :
         {std::pair{"pdfcairo enhanced size 5in,3.5in", pdf_file.partial()},
          std::pair{"pngcairo enhanced size 1000,700", png_file.partial()}}) {
      // Variables, terminal and output go in a preamble file run before the figure's script.
      const std::string preamble = (tables / (name + ".preamble.gp")).string();
      {
        std::ofstream p(preamble);
        for (const auto& [k, v] : variables) p << k << " = " << v << "\n";
        // Scripts may load shared pieces from their own folder.
        p << "script_dir = " << shell_quoted(fs::absolute(script).parent_path().string()) << "\n";
        // The profile in the lower right corner of the page, so that no figure is taken for
        // another profile's (every script draws over it, none clears labels).
        if (!profile.empty())
          p << "set label 1001 'profile " << profile
            << "' at screen 0.995, screen 0.012 right front noenhanced font ',8' textcolor rgb 'gray30'\n";
        p << "set terminal " << terminal << "\nset output " << shell_quoted(target) << "\n";
      }
      const std::string command = "gnuplot " + shell_quoted(preamble) + " " + shell_quoted(script);
      if (std::system(command.c_str()) != 0)
        throw std::runtime_error("gnuplot failed on " + script);
    }
    pdf_file.commit();
    png_file.commit();
  });
}
