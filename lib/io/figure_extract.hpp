#pragma once
// What the membrane and field figures read of a run, small enough for the results archive
// (lib/io/archive.hpp): the header, the membrane snapshots a figure draws, the last field
// snapshot, and the time series only of a single cell in shear (its figure plots them and all
// its snapshots; a channel run's series are what avg.json already averages). Written as a raw.h5
// of those parts (extract.h5), so the figures read it as they read a run.
#include <cstddef>
#include <vector>

#include "io/run_files.hpp"

namespace rbc::io {

/// The most membrane snapshots of one run a figure draws side by side (plot/snapshots_figure).
inline constexpr std::size_t most_drawn_times = 3;

/// The snapshots a figure draws of a run with these snapshot strains, n of them (n <= the
/// snapshots): the nearest to T/n, 2T/n, ..., T (T the last), made distinct when they are few.
std::vector<std::size_t> drawn_snapshots(const std::vector<double>& strain, std::size_t n);

/// A channel run keeps the snapshots drawn for every n up to most_drawn_times and the one nearest
/// its last field (the streamlines' membranes), so each figure draws from the extract what it
/// would from the run; with few snapshots (at most twice that), all of them.
RawSeries figure_extract(const RawSeries& raw);

}  // namespace rbc::io
