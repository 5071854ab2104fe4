#pragma once
// summary.json of a run: the counters of RunSummary, written as NAME.partial and renamed when
// whole, so a half-written file never looks complete. It is written however the run ended (its
// "complete" says whether the outputs are), also when the disk filled up: the room is reserved
// before the run writes anything else.
#include <cstddef>
#include <string>

#include "scenario/run_summary.h"

namespace vw::scenario {

inline constexpr std::size_t kSummaryReserveBytes = 256 * 1024;

// Creates PATH.partial with kSummaryReserveBytes allocated. Throws io::OutputError.
void reserve_summary_json(const std::string& path);
// Writes PATH.partial (into the reserved room when there is one) and renames it to PATH; failures
// are printed on stderr (the run's outcome is already decided).
void write_summary_json(const std::string& path, const RunSummary& summary);

}  // namespace vw::scenario
