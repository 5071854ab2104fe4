#include "web/state_json.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string_view>

namespace vw::web {
namespace {

// The state's text written directly: the run publishes it at every step, for thousands of
// vessels, and building a JSON document of objects first cost most of the server's time
// (docs/performance.md, "The web station"). Numbers are the shortest text that reads back as
// the same double (std::to_chars), with ".0" after a whole one, as nlohmann's dump() writes them;
// not finite: null, as it.
class StateText {
 public:
  explicit StateText(std::size_t vessels) { out_.reserve(256 + 360 * vessels); }

  void raw(std::string_view s) { out_.append(s); }
  void key(std::string_view k) {
    out_ += '"';
    out_.append(k);
    out_ += "\":";
  }
  void number(double value) {
    if (!std::isfinite(value)) {
      out_.append("null");
      return;
    }
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    const std::string_view text(buffer, static_cast<std::size_t>(result.ptr - buffer));
    out_.append(text);
    // A whole number still reads as a float (as nlohmann writes 5.0): for typed readers.
    if (text.find_first_of(".e") == std::string_view::npos) out_.append(".0");
  }
  void boolean(bool value) { out_.append(value ? "true" : "false"); }
  // A JSON string: quotes, backslashes and control characters escaped; other bytes as given.
  void string(std::string_view s) {
    out_ += '"';
    for (const char c : s) {
      switch (c) {
        case '"':
          out_.append("\\\"");
          break;
        case '\\':
          out_.append("\\\\");
          break;
        case '\n':
          out_.append("\\n");
          break;
        case '\r':
          out_.append("\\r");
          break;
        case '\t':
          out_.append("\\t");
          break;
        default:
          if (static_cast<unsigned char>(c) < 0x20) {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
            out_.append(escaped);
          } else {
            out_ += c;
          }
      }
    }
    out_ += '"';
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

}  // namespace

std::string state_json(const LivePicture& picture) {
  StateText j(picture.vessels.size());
  j.raw("{");
  j.key("factor");
  j.number(picture.factor);
  j.raw(",");
  j.key("paused");
  j.boolean(picture.paused);
  j.raw(",");
  j.key("t_s");
  j.number(picture.t_s);
  j.raw(",");
  j.key("utc_s");
  j.number(picture.utc_s);
  j.raw(",");
  j.key("vessels");
  j.raw("[");
  bool first = true;
  for (const LiveVessel& v : picture.vessels) {
    j.raw(first ? "{" : ",{");
    first = false;
    j.key("beam_m");
    j.number(v.type ? v.type->beam_m : 0.0);
    j.raw(",");
    j.key("cog_deg");
    j.number(v.cog_deg);
    j.raw(",");
    j.key("control");
    j.string(v.control);
    j.raw(",");
    j.key("heading_deg");
    j.number(v.heading_deg);
    j.raw(",");
    j.key("id");
    j.string(v.id);
    j.raw(",");
    j.key("lat_deg");
    j.number(v.lat_deg);
    j.raw(",");
    j.key("length_m");
    j.number(v.type ? v.type->length_m : 0.0);
    j.raw(",");
    j.key("lon_deg");
    j.number(v.lon_deg);
    j.raw(",");
    j.key("rot_degps");
    j.number(v.rot_degps);
    j.raw(",");
    j.key("rpm");
    j.number(v.rpm);
    j.raw(",");
    j.key("rudder_deg");
    j.number(v.rudder_deg);
    j.raw(",");
    j.key("sog_mps");
    j.number(v.sog_mps);
    j.raw(",");
    j.key("speed_mps");
    j.number(v.speed_mps);
    j.raw(",");
    j.key("type");
    j.string(v.type ? std::string_view(v.type->name) : std::string_view());
    j.raw("}");
  }
  j.raw("]}");
  return j.take();
}

}  // namespace vw::web
