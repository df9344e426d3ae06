#pragma once
// What the membrane and field figures read of a run, small enough for the results archive
// (lib/io/archive.hpp): the header, every membrane snapshot and the last field snapshot, and the
// time series only of a single cell in shear (its figure plots them; a channel run's series are
// what avg.json already averages). Written as a raw.h5 of those parts (extract.h5), so the
// figures read it as they read a run.
#include "io/run_files.hpp"

namespace rbc::io {

RawSeries figure_extract(const RawSeries& raw);

}  // namespace rbc::io
