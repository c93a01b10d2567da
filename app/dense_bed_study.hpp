// `pipeflow study dense-bed` (issue 16): beds of hundreds of beads swept in flow velocity and in
// mean diameter, each case on three deposits, with the transport rate against the Shields number
// beside the bed-load laws of Meyer-Peter & Mueller (1948) and Wong & Parker (2006), and the
// bed-velocity profiles.
#pragma once

#include "app/study_cases.hpp"

namespace pf::app {

// Runs the cases not yet on disk and writes DIR/dense-bed/report.md; returns the worst exit code.
int dense_bed_study(StudyCases& cases);

}  // namespace pf::app
