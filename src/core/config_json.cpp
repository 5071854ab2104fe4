#include "core/config_json.h"

#include <fstream>
#include <set>
#include <vector>

#include "core/config_error.h"

namespace vw::core {

std::string read_config_file(const std::string& file, std::size_t max_bytes) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file, "", "cannot open the file", "check the path");
  std::string text;
  std::vector<char> chunk(1 << 16);
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) {
      throw ConfigError(file, "", "is longer than " + std::to_string(max_bytes >> 20) + " MiB",
                        "a configuration file is JSON text; is this the right file?");
    }
  }
  return text;
}

namespace {

// Where the parser is, so a repeated key can be named by its JSON path.
struct Frame {
  bool array = false;
  std::size_t index = 0;  // arrays: the element being parsed
  std::string key;        // objects: the member being parsed
  std::set<std::string> keys;
};

std::string path_of(const std::vector<Frame>& frames) {
  std::string p;
  for (const auto& f : frames) p += "/" + (f.array ? std::to_string(f.index) : f.key);
  return p;
}

}  // namespace

nlohmann::json parse_config_json(const std::string& text, const std::string& file) {
  using Event = nlohmann::json::parse_event_t;
  std::vector<Frame> frames;
  std::string repeated;  // the JSON path of the first repeated key
  const auto element_done = [&frames] {
    if (!frames.empty() && frames.back().array) ++frames.back().index;
  };
  const auto callback = [&](int, Event event, nlohmann::json& parsed) {
    switch (event) {
      case Event::object_start:
        frames.push_back(Frame{});
        break;
      case Event::array_start:
        frames.push_back(Frame{true});
        break;
      case Event::key: {
        Frame& f = frames.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second && repeated.empty()) repeated = path_of(frames);
        break;
      }
      case Event::object_end:
      case Event::array_end:
        frames.pop_back();
        element_done();
        break;
      case Event::value:
        element_done();
        break;
    }
    return true;
  };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text, callback);
  } catch (const nlohmann::json::exception& e) {
    // e.g. a syntax error, or out_of_range for a number like 1e999.
    const bool overflow = e.id == 406;  // out_of_range.406: a number beyond a double
    throw ConfigError(
        file, path_of(frames), std::string("is not valid JSON: ") + e.what(),
        overflow ? "a number must fit a double (|x| < 1.8e308)" : "check the text near that place");
  }
  if (!repeated.empty()) {
    throw ConfigError(file, repeated, "is given twice in the same object",
                      "JSON keeps only one of them: remove the other");
  }
  return j;
}

}  // namespace vw::core
