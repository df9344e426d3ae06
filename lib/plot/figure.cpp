#include "plot/figure.hpp"

namespace rbc::plot {

std::map<std::string, std::string> poiseuille_figure(const Inputs&, const std::string&);
std::map<std::string, std::string> single_cell_figure(const Inputs&, const std::string&);
std::map<std::string, std::string> snapshots_dense_figure(const Inputs&, const std::string&);

namespace {
const std::map<std::string, FigureMaker>& registry() {
  static const std::map<std::string, FigureMaker> makers{{"poiseuille", &poiseuille_figure},
                                                         {"single-cell", &single_cell_figure},
                                                         {"snapshots-dense", &snapshots_dense_figure}};
  return makers;
}
}  // namespace

FigureMaker figure_maker(const std::string& name) {
  const auto it = registry().find(name);
  return it == registry().end() ? nullptr : it->second;
}

std::vector<std::string> figure_names() {
  std::vector<std::string> names;
  for (const auto& [name, maker] : registry()) names.push_back(name);
  return names;
}

}  // namespace rbc::plot
