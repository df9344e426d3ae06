#pragma once
// What the figures read of a run, small enough for the results archive (lib/io/archive.hpp), in
// two files written as a raw.h5 of those parts, so that the figures read them as they read a run:
// - extract.h5, for the membrane figures: the header, the membrane snapshots a figure draws, and
//   the time series only of a single cell in shear (its figure plots them and all its snapshots;
//   a channel run's series are what avg.json already averages);
// - field.h5, for the streamlines alone: the header, the last field snapshot and the membranes
//   nearest it. The field is most of a run's figure data (0.4 MB compressed at R0 = 15), so only
//   the cases whose figure draws it (a study's {fields}) carry it.
#include <cstddef>
#include <vector>

#include "io/run_files.hpp"

namespace rbc::io {

/// The most membrane snapshots of one run a figure draws side by side (plot/snapshots_figure).
inline constexpr std::size_t most_drawn_times = 3;

/// The snapshots a figure draws of a run with these snapshot strains, n of them (n <= the
/// snapshots): the nearest to T/n, 2T/n, ..., T (T the last), made distinct when they are few.
std::vector<std::size_t> drawn_snapshots(const std::vector<double>& strain, std::size_t n);

/// A channel run keeps the snapshots drawn for every n up to most_drawn_times, so each figure
/// draws from the extract what it would from the run; with few snapshots (at most twice that),
/// all of them. No field.
RawSeries figure_extract(const RawSeries& raw);

/// The last field snapshot and the membrane snapshot nearest it; std::invalid_argument if the
/// run wrote no field (its scene's run.field_every is 0).
RawSeries field_extract(const RawSeries& raw);

}  // namespace rbc::io
