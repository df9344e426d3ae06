#pragma once
// The ParaView sidecar of a raw.h5: an XDMF 2 file (the XML that tells ParaView and VisIt how
// to read HDF5 datasets as meshes; xdmf.org, "XDMF Model and Format") with two temporal
// collections, both pointing into raw.h5 by hyperslabs (no data copied):
//   fields     one uniform mesh per field snapshot, ny x nx nodes at (x + 1/2, y + 1/2) in
//              lattice units, node attributes velocity_x, velocity_y, density, inside; a
//              3DCoRectMesh one node thick (ParaView's reader lays a 2DCoRectMesh in the y-z
//              plane and fails on its hyperslabs: tried with ParaView 5.11);
//   membranes  one polyline mesh per membrane snapshot, one closed loop per cell, from
//              snapshots/nodes_in_channel (each cell shifted by whole channel lengths so its
//              centroid lies in the channel) and the connectivity snapshots/loops.
// Times are strain units. Written next to raw.h5 as raw.xdmf by rbc-simulate.
#include <string>

#include "io/run_files.hpp"

namespace rbc::io {

/// The XDMF text for `series`, whose file is `h5_name` (relative to the XDMF file).
std::string xdmf_text(const RawSeries& series, const std::string& h5_name);

}  // namespace rbc::io
