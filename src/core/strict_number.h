#pragma once
// Numbers typed by people (command-line flags, TraCI orders, CSV cells, chart attributes): the
// whole text must be one finite decimal number, so "2.5x", " 20", "0x10", "inf" or "1e999" are
// refused instead of being read as a prefix, a hex value or an infinity.
#include <optional>
#include <string>
#include <string_view>

namespace vw::core {

// The number the whole text spells, in the C locale's decimal notation: an optional sign,
// digits with an optional '.', an optional exponent. nullopt for empty text, blanks, hex,
// inf/nan, trailing characters, or a value a double cannot hold (beyond about ±1.8e308, or
// non-zero but below about 2.2e-308).
std::optional<double> parse_strict_number(std::string_view text);

// A command-line flag's number: parse_strict_number's, or std::invalid_argument naming the flag
// and the text.
double parse_cli_number(const std::string& flag, const std::string& text);

}  // namespace vw::core
