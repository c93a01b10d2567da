// `pipeflow study NAME`: runs the cases of one of the study's tables or figures
// (docs/method.md section 8) and writes DIR/NAME/report.md with tables, CSV and plots.
#pragma once

#include <string>

#include "app/study_cases.hpp"

namespace pf::app {

// Names: validation, flow-sweep, diameter-sweep, saltation-table,
// critical-velocity, velocity-curves, stable-velocity, all (those seven), and dense-bed (the
// study's next step, issue 16; not in all).
int study_command(const std::string& name, const StudySettings& settings);

}  // namespace pf::app
