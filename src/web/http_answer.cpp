#include "web/http_answer.h"

#include <nlohmann/json.hpp>
#include <sstream>

namespace vw::web {

namespace http = boost::beast::http;

HttpResponse answer(http::status status, std::string body, const std::string& content_type) {
  HttpResponse r(status, 11);
  r.set(http::field::content_type, content_type);
  r.set(http::field::cache_control, "no-store");
  r.body() = std::move(body);
  return r;
}

HttpResponse error_answer(http::status status, const std::string& message) {
  return answer(status, nlohmann::json{{"error", message}}.dump());
}

std::pair<std::string, std::string> split_target(const std::string& target) {
  const auto q = target.find('?');
  if (q == std::string::npos) return {target, ""};
  return {target.substr(0, q), target.substr(q + 1)};
}

std::optional<std::string> query_value(const std::string& query, const std::string& name) {
  std::istringstream parts(query);
  std::string part;
  while (std::getline(parts, part, '&')) {
    if (part.rfind(name + "=", 0) == 0) return part.substr(name.size() + 1);
  }
  return std::nullopt;
}

}  // namespace vw::web
