#pragma once
// The per-run token that every request changing the run must carry (docs/web-station.md,
// "Security"): drawn from the system's random source, never from the run's seed, so that it
// cannot be predicted from the scenario.
#include <string>
#include <string_view>

namespace vw::web {

// 32 hexadecimal digits (128 random bits).
std::string make_run_token();

// Whether `given` is `expected`, in a time that does not depend on where they differ.
bool token_matches(std::string_view expected, std::string_view given);

}  // namespace vw::web
