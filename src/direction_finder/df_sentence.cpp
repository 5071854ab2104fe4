#include "direction_finder/df_sentence.h"

#include <vector>

#include "protocols/nmea0183.h"

namespace vw::direction_finder {

std::string df_sentence(const DfReport& r) {
  using protocols::nmea::format_fixed;
  std::vector<std::string> fields = {r.station,
                                     protocols::nmea::format_time_hhmmss(r.utc_s, 2),
                                     format_fixed(r.bearing_deg, 1),
                                     "T",
                                     format_fixed(r.sigma_deg, 1),
                                     r.mmsi ? std::to_string(*r.mmsi) : std::string(),
                                     std::string(1, r.channel)};
  return protocols::nmea::build_sentence("P", "VWDB", fields);
}

}  // namespace vw::direction_finder
