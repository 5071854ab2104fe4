#include "core/strict_number.h"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

namespace vw::core {

std::optional<double> parse_strict_number(std::string_view text) {
  // from_chars takes no leading '+'; accept one before a digit or '.' only, so "+-4" stays bad.
  if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  if (text.empty()) return std::nullopt;
  double value = 0.0;
  // chars_format::general: no hex, no blanks, locale-independent; a result out of range is an
  // error rather than ±inf or 0.
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

double parse_cli_number(const std::string& flag, const std::string& text) {
  const auto value = parse_strict_number(text);
  if (!value) throw std::invalid_argument(flag + " needs a number, got '" + text + "'");
  return *value;
}

}  // namespace vw::core
