#pragma once
// A family of figures: membranes of suspensions in the channel from raw.h5 snapshots, one row
// per adhesion energy (ascending) and one column per time (the snapshots nearest to one
// third, two thirds and the end of each run) or per hematocrit (the last snapshot).
#include <map>
#include <string>

#include "plot/figure.hpp"

namespace rbc::plot {

struct SnapshotsSpec {
  enum class Columns { times, hematocrits };
  std::string name;  ///< figure name (and figures/<name>.gp)
  Columns columns = Columns::times;
};

std::map<std::string, std::string> snapshots_figure(const SnapshotsSpec& spec, const Inputs& in,
                                                    const std::string& dir);

}  // namespace rbc::plot
