#include "run/pending_runs.hpp"

#include <stdexcept>

#include "results/average_file.hpp"
#include "run/average.hpp"
#include "units/lattice_parameters.hpp"
#include "units/scene.hpp"

namespace rbc::run {
namespace {

results::Average pending_run(const std::string& path) {
  const units::Scene s = units::read_scene_file(path);
  units::LatticeParameters p;
  try {
    units::validate(s);
    p = units::derive(s);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  results::Average a;
  a.case_ = case_of(s, p);
  a.hematocrit = p.hematocrit;
  a.cells = p.cells;
  a.flow = s.flow.kind;
  return a;
}

}  // namespace

RunInputs read_run_inputs(const std::vector<std::string>& paths) {
  RunInputs in;
  std::vector<std::string> averages;
  for (const std::string& path : paths) {
    if (path.ends_with(".toml")) in.pending.push_back(pending_run(path));
    else averages.push_back(path);
  }
  in.finished = results::read_averages(averages);
  return in;
}

}  // namespace rbc::run
