#pragma once
// Checks of an S-57 cell's files before GDAL reads them, so damage is reported with the file at
// fault: the ISO 8211 record structure of the base cell and each update (a zeroed block or
// flipped bytes in a record leader), and the update sequence .001, .002, … beside the .000
// (GDAL applies updates in order and stops silently at the first missing one).
#include <string>
#include <vector>

namespace vw::converters {

// The update files beside `cell` (X.000): X.001, X.002, … in order of their number. Throws
// ChartError naming the cell, the missing update and the fix when the sequence has a gap.
std::vector<std::string> cell_update_files(const std::string& cell);

// Walks the ISO 8211 records of `file` (S-57's encoding): every record starts with a 24-byte
// leader whose first five characters are its length and ends with a field terminator, and the
// records fill the file exactly. Throws ChartError naming the file, the record and the byte offset.
void check_iso8211_records(const std::string& file);

}  // namespace vw::converters
