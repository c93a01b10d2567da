// `pipeflow study validation-3d` (issue 14): the lab's validation in its own geometry. The two
// set-ups of `pipeflow study validation` (the lab's pumped flow with beads spaced as fed, and the
// study's five beads a radius apart) with 20 mm spheres in the round 0.1 m pipe (D3Q19, dx = 2
// mm), each beside its 2D counterpart and its reference, so that the report says how much of
// the 2D model's gap to the lab is 2D's.
#pragma once

#include "app/study_cases.hpp"

namespace pf::app {

// Runs the cases not yet on disk (the 2D ones too) and writes DIR/validation-3d/report.md;
// returns the worst exit code.
int validation_3d_study(StudyCases& cases);

}  // namespace pf::app
