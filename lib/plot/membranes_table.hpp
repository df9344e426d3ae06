#pragma once
// Membranes of one raw.h5 snapshot as a gnuplot data block, for the figures that draw cells.
#include <ostream>

#include "io/run_files.hpp"

namespace rbc::plot {

/// Columns x/W, y/W, cell; cells separated by blank lines, the block ended by a second one. x
/// is wrapped into [0, L): a cell across the periodic edge is written at both images (gnuplot
/// clips each at the border).
void write_membranes(const io::RawSeries& raw, std::size_t snapshot, std::ostream& out);

}  // namespace rbc::plot
