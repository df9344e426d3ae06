// Every figure rbc-plot can make, rendered by its gnuplot script from small inputs: synthetic
// averages and fits for the curves, the profiles, the optima and the trade, and tiny runs for
// the figures of shapes and fields. Each must leave a PDF and a PNG that gnuplot wrote
// without a complaint, and a maker added without a case here fails the last check.
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <set>
#include <tuple>

#include "../unit/average_fixture.hpp"
#include "fit/tradeoff.hpp"
#include "pipeline_fixture.hpp"
#include "plot/figure.hpp"
#include "results/tradeoff_file.hpp"

namespace rbc::pipeline {
namespace {

using nlohmann::json;

class Figures : public Pipeline {
 protected:
  std::set<std::string> rendered;

  // Renders `name` from `inputs` (paths relative to the test directory) with its own script.
  void render(const std::string& name, const std::string& inputs, const std::string& script = "") {
    const std::string gp = source("figures/" + (script.empty() ? name : script) + ".gp");
    const Result r = run("rbc-plot", name + " " + inputs + " --script '" + gp + "' -o " + name + ".pdf");
    ASSERT_EQ(r.status, 0) << name << ": " << r.err;
    EXPECT_EQ(r.err.find("warning"), std::string::npos) << name << ": " << r.err;
    for (const char* ext : {".pdf", ".png"}) {
      std::ifstream f(dir / (name + ext), std::ios::binary | std::ios::ate);
      ASSERT_TRUE(f) << name << ext;
      EXPECT_GT(f.tellg(), 2000) << name << ext << " is nearly empty";
    }
    rendered.insert(name);
  }

  // The cell-free profile, slightly below Poiseuille's.
  std::string cell_free() const {
    std::vector<double> y, u;
    for (int j = 0; j < 30; ++j) {
      y.push_back((j + 0.5) / 30);
      u.push_back(4 * y.back() * (1 - y.back()) * 0.999);
    }
    return write("cellfree.json",
                 testing::average_json({{"hematocrit", 0.0}, {"cells", 0}, {"flux_ratio", {{"mean", 0.0}, {"stderr", 0.0}}},
                                        {"velocity_profile", {{"y", y}, {"u", u}, {"stderr", std::vector<double>(30, 1e-5)}}}})
                     .dump());
  }

  // An average of the synthetic study: Qc/Q0 a parabola in phi with its maximum inside, which
  // moves with eps_bar; [eta] with a minimum in eps_bar; eta_eff falling with Ca.
  std::string average(double ca, double eps, double phi, double lambda, long seed) {
    const double x = std::log(1 + eps), s = seed == 1 ? 1.0 : -1.0;
    const double q_star = 0.3 + 0.02 * x - 0.003 * x * x, phi_star = 0.3;
    const double q = q_star * (2 * phi / phi_star - phi * phi / (phi_star * phi_star)) + 0.002 * s;
    const double eta = (2.5 - 0.3 * x + 0.05 * x * x) / (lambda == 1 ? 1.0 : 0.8) + 0.02 * s;
    const double rel = 1 + phi * eta * (1 + 1 / std::sqrt(ca));
    std::vector<double> y, c;
    for (int j = 0; j < 30; ++j) {
      y.push_back((j + 0.5) / 30);
      c.push_back(phi * (1 + 0.5 * std::cos(6 * 3.14159265 * y.back())));
    }
    const std::string name = fmt::format("avg_ca{}_eps{}_phi{}_lam{}_s{}.json", ca, eps, phi, lambda, seed);
    write(name, testing::average_json({{"case", {{"capillary", ca}, {"adhesion_energy", eps}, {"viscosity_contrast", lambda}, {"seed", seed}}},
                                       {"hematocrit", phi},
                                       {"cells", static_cast<int>(phi * 100)},
                                       {"flux_ratio", {{"mean", q}, {"stderr", 0.002}}},
                                       {"cell_velocity", {{"mean", q / phi}, {"stderr", 0.004}}},
                                       {"normalized_viscosity", {{"mean", eta}, {"stderr", 0.02}}},
                                       {"relative_viscosity", {{"mean", rel}, {"stderr", 0.01}}},
                                       {"concentration_profile", {{"y", y}, {"phi", c}, {"stderr", std::vector<double>(30, 0.005)}}}})
                    .dump());
    return name;
  }

  std::string runs(const std::vector<double>& cas, const std::vector<double>& epss, const std::vector<double>& phis,
                   double lambda = 1.0) {
    std::string list;
    for (const double ca : cas)
      for (const double eps : epss)
        for (const double phi : phis)
          for (const long seed : {1L, 2L}) list += " " + average(ca, eps, phi, lambda, seed);
    return list;
  }

  // A tiny run of `scene` (TOML), simulated; returns its raw.h5.
  std::string simulate(const std::string& name, const std::string& scene) {
    write(name + ".toml", scene);
    EXPECT_EQ(run("rbc-init", name + ".toml -o " + name + "-init.h5").status, 0);
    const Result sim = run("rbc-simulate", name + "-init.h5 -o " + name + ".h5 --quiet");
    EXPECT_EQ(sim.status, 0) << sim.err;
    return name + ".h5";
  }
};

TEST_F(Figures, EveryFigureMakerRendersFromSmallInputs) {
  // Five eps_bar > 0: enough for the quadratic in ln eps_bar of the optimal adhesion.
  const std::vector<double> phis{0.1, 0.2, 0.3, 0.4}, epss{0.0, 5.2, 15.1, 36.81, 73.63, 220.91};
  // Curves against phi, panels by Ca, curves by eps_bar; the flux with its fitted curves.
  const std::string flux = runs({0.9, 25.0}, epss, phis);
  ASSERT_EQ(run("rbc-fit", "hematocrit" + flux + " -o hematocrit.json").status, 0);
  ASSERT_EQ(run("rbc-fit", "adhesion hematocrit.json -o adhesion.json").status, 0);
  ASSERT_EQ(run("rbc-fit", "viscosity" + flux + " -o viscosity.json").status, 0);
  render("flux-hematocrit", flux + " hematocrit.json");
  render("velocity-hematocrit", flux);
  render("viscosity-hematocrit", flux);
  const std::string lambda10 = runs({25.0}, epss, phis, 10.0);
  ASSERT_EQ(run("rbc-fit", "hematocrit" + lambda10 + " -o hematocrit10.json").status, 0);
  render("flux-hematocrit-lambda10", lambda10 + " hematocrit10.json");
  render("flux-adhesion", "hematocrit.json adhesion.json");
  render("adhesion-range", "hematocrit.json adhesion.json");
  // Against eps_bar at one phi, curves by Ca; against Ca, panels by lambda.
  const std::string dense = runs({0.9, 25.0}, epss, {0.46});
  ASSERT_EQ(run("rbc-fit", "viscosity" + dense + " -o viscosity-dense.json").status, 0);
  render("viscosity-adhesion", dense + " viscosity-dense.json");
  render("viscosity-capillary", runs({0.9, 9.0, 25.0, 90.0}, {0.0, 220.91}, {0.4}) +
                                    runs({0.9, 9.0, 25.0, 90.0}, {0.0, 220.91}, {0.4}, 10.0));
  render("concentration-dense", runs({25.0}, epss, {0.46}));
  render("poiseuille", cell_free());
  // The speed-accuracy trade: an R0 series and a Re series about one centre, two seeds there.
  std::vector<results::Average> knobs;
  for (const auto& [r0, re, q, seed] : std::vector<std::tuple<double, double, double, long>>{
           {5, 1, 0.19, 1}, {8, 1, 0.20, 1}, {15, 1, 0.21, 1}, {8, 0.5, 0.205, 1}, {8, 1, 0.22, 2}}) {
    const long width = static_cast<long>(7.5 * r0);
    knobs.push_back(testing::average({{"case", {{"radius_lattice", r0}, {"reynolds", re}, {"width", width}, {"length", 4 * width}, {"seed", seed}}},
                                      {"flux_ratio", {{"mean", q}, {"stderr", 0.001}}},
                                      {"cost", {{"cpu_seconds", std::pow(r0, 4) / re / 100}}}}));
  }
  write("tradeoff.json", results::to_json(fit::tradeoff(knobs)).dump());
  render("tradeoff", "tradeoff.json");

  // Shapes and fields from tiny channel runs, and one cell in shear at lambda = 1 and 10.
  std::string channel;
  for (const std::string eps : {"0.0", "53.0"})
    channel += " " + simulate("channel" + eps, "[cells]\nhematocrit = 0.2\n[adhesion]\nenergy = " + eps +
                                                   "\n[flow]\ncapillary = 9.0\nreynolds = 1.0\n[numerics]\n"
                                                   "radius_lattice = 4.0\n[run]\nstrain = 1.0\noutput_every = 0.05\n"
                                                   "snapshot_every = 0.5\nfield_every = 0.5\n");
  render("schematic", "channel0.0.h5");
  for (const char* name : {"snapshots-lambda1", "snapshots-lambda10", "snapshots-dense", "snapshots-ca0.9", "snapshots-ca9"})
    render(name, channel);
  render("streamlines", channel);
  std::string shear;
  for (const std::string lambda : {"1.0", "10.0"})
    shear += " " + simulate("shear" + lambda, "[channel]\nwidth_um = 24.0\nlength = 1.5\n[cells]\ncount = 1\n"
                                              "viscosity_contrast = " + lambda + "\n[flow]\nkind = \"shear\"\n"
                                              "capillary = 1.0\nreynolds = 3.2\n[numerics]\nradius_lattice = 5.0\n"
                                              "[run]\nstrain = 1.0\noutput_every = 0.05\nsnapshot_every = 0.5\n");
  render("single-cell", shear);

  for (const std::string& name : plot::figure_names()) EXPECT_TRUE(rendered.contains(name)) << name << " is not rendered here";
}

// Chromium (Debian package `chromium`) if it is installed: the report's images are checked as
// a browser loads them, not only as files that exist.
std::string chromium() {
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"})
    if (std::system(fmt::format("command -v {} > /dev/null 2>&1", name).c_str()) == 0) return name;
  return "";
}

// The report opened in headless Chromium inside a page that lists, once every image has
// finished, those that failed to decode: "images N broken [a.png b.png]".
std::string loaded_images(const fs::path& dir, const std::string& browser) {
  std::ofstream(dir / "harness.html") << R"(<!doctype html><html><body><pre id="out">pending</pre>
<iframe id="report" src="index.html"></iframe>
<script>
const frame = document.getElementById('report');
frame.onload = () => {
  const images = Array.from(frame.contentDocument.images);
  const report = () => {
    if (!images.every(i => i.complete)) return setTimeout(report, 20);
    const broken = images.filter(i => i.naturalWidth === 0).map(i => i.getAttribute('src'));
    document.getElementById('out').textContent = 'images ' + images.length + ' broken [' + broken.join(' ') + ']';
  };
  report();
};
</script></body></html>)";
  const fs::path dom = dir / "dom.html";
  // --no-sandbox: CI runs as root; the file-access flag lets the page read the report's frame.
  const std::string command = fmt::format(
      "timeout 120 {} --headless --no-sandbox --disable-gpu --allow-file-access-from-files --virtual-time-budget=20000 "
      "--dump-dom 'file://{}' > '{}' 2> /dev/null",
      browser, (dir / "harness.html").string(), dom.string());
  if (std::system(command.c_str()) != 0) return "chromium failed";
  std::ifstream in(dom);
  std::stringstream text;
  text << in.rdbuf();
  const std::string page = text.str(), open = "<pre id=\"out\">";
  const std::size_t from = page.find(open);
  if (from == std::string::npos) return "no result in: " + page.substr(0, 300);
  return page.substr(from + open.size(), page.find('<', from + open.size()) - from - open.size());
}

TEST_F(Figures, TheReportLoadsEveryImageInHeadlessChromium) {
  const std::string browser = chromium();
  if (browser.empty()) GTEST_SKIP() << "Chromium is not installed (Debian package chromium)";
  render("poiseuille", cell_free());
  std::vector<results::Average> knobs;
  for (const auto& [r0, q] : std::vector<std::pair<double, double>>{{5, 0.19}, {8, 0.20}, {15, 0.21}}) {
    const long width = static_cast<long>(7.5 * r0);
    knobs.push_back(testing::average({{"case", {{"radius_lattice", r0}, {"width", width}, {"length", 4 * width}}},
                                      {"flux_ratio", {{"mean", q}, {"stderr", 0.001}}},
                                      {"cost", {{"cpu_seconds", std::pow(r0, 4) / 100}}}}));
  }
  write("tradeoff.json", results::to_json(fit::tradeoff(knobs)).dump());
  render("tradeoff", "tradeoff.json");
  ASSERT_EQ(run("rbc-report", "poiseuille tradeoff --profile test --studies '" + source("study") + "' -o index.html").status, 0);
  EXPECT_EQ(loaded_images(dir, browser), "images 2 broken []");
  // The check sees a figure that is not there, and one that is there but is no image.
  fs::remove(dir / "tradeoff.png");
  write("poiseuille.png", "not a PNG");
  EXPECT_EQ(loaded_images(dir, browser), "images 2 broken [poiseuille.png tradeoff.png]");
}

}  // namespace
}  // namespace rbc::pipeline
