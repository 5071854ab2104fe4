#pragma once
// Splitting one CSV line (our files never quote) and reading its numbers fast, for the truth
// and track files of an hour of a thousand vessels.
#include <string>
#include <string_view>
#include <vector>

namespace vw::score {

// Fields of `line` separated by commas, a trailing CR dropped.
void split_csv_line(std::string_view line, std::vector<std::string_view>& fields);

// A finite decimal number (no surrounding spaces) into `value`; false when the text is not one.
bool read_number(std::string_view text, double& value);

// Index of `name` in the header, or −1.
int column_index(const std::vector<std::string_view>& header, std::string_view name);

}  // namespace vw::score
