#pragma once
// summary.json of a run: the counters of RunSummary, written as NAME.partial and renamed when
// whole, so a half-written file never looks complete.
#include <string>

#include "scenario/run_summary.h"

namespace vw::scenario {

void write_summary_json(const std::string& path, const RunSummary& summary);

}  // namespace vw::scenario
