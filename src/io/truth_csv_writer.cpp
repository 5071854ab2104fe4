#include "io/truth_csv_writer.h"

#include <charconv>
#include <string_view>
#include <system_error>
#include <utility>

namespace vw::io {
namespace {

// One row's text, formatted without printf: std::to_chars with a fixed precision writes exactly
// what printf's "%.Nf" writes (C locale), at a fraction of the cost (truth.csv is written for
// every vessel at every output step).
class RowText {
 public:
  void fixed(double value, int precision) {
    const auto result =
        std::to_chars(end_, buffer_ + kCapacity, value, std::chars_format::fixed, precision);
    if (result.ec == std::errc()) {
      end_ = result.ptr;
    } else {
      text("?");  // cannot happen: the buffer holds 14 doubles of the largest magnitude
    }
  }
  void text(std::string_view s) { text(s.data(), s.size()); }
  void comma() { *end_++ = ','; }
  void newline() { *end_++ = '\n'; }
  const char* data() const { return buffer_; }
  std::size_t size() const { return static_cast<std::size_t>(end_ - buffer_); }

 private:
  void text(const char* s, std::size_t n) {
    const std::size_t left = static_cast<std::size_t>(buffer_ + kCapacity - end_);
    const std::size_t room = left > 2 ? left - 2 : 0;  // keep room for the separators
    if (n > room) n = room;                            // ids and edge names are far shorter
    std::char_traits<char>::copy(end_, s, n);
    end_ += n;
  }

  static constexpr std::size_t kCapacity = 8192;
  char buffer_[kCapacity];
  char* end_ = buffer_;
};

}  // namespace

TruthCsvWriter::TruthCsvWriter(std::string path, bool georeferenced)
    : file_(std::move(path)), georeferenced_(georeferenced) {
  file_.write("t_s,id,type,x_m,y_m,");
  if (georeferenced_) file_.write("lat_deg,lon_deg,");
  file_.write(
      "heading_deg,speed_mps,sog_mps,cog_deg,rot_degps,rudder_deg,rpm,cross_track_m,edge\n");
}

void TruthCsvWriter::write(const TruthRow& r) {
  // Fixed formats keep the file identical between runs of the same scenario and seed.
  RowText line;
  line.fixed(r.t_s, 3);
  line.comma();
  line.text(r.id);
  line.comma();
  line.text(r.type);
  line.comma();
  line.fixed(r.x_m, 3);
  line.comma();
  line.fixed(r.y_m, 3);
  line.comma();
  if (georeferenced_) {
    line.fixed(r.lat_deg.value_or(0.0), 8);
    line.comma();
    line.fixed(r.lon_deg.value_or(0.0), 8);
    line.comma();
  }
  const struct {
    double value;
    int precision;
  } fields[] = {{r.heading_deg, 4}, {r.speed_mps, 4},  {r.sog_mps, 4}, {r.cog_deg, 4},
                {r.rot_degps, 5},   {r.rudder_deg, 3}, {r.rpm, 2},     {r.cross_track_m, 3}};
  for (const auto& f : fields) {
    line.fixed(f.value, f.precision);
    line.comma();
  }
  line.text(r.edge);
  line.newline();
  file_.write(line.data(), line.size());
  ++rows_;
}

void TruthCsvWriter::finish() { file_.close(); }

}  // namespace vw::io
