#pragma once
// The station's HTTP answers and request targets, written once for every endpoint: JSON bodies
// that are never cached, errors as {"error": …}, and the query parameters of a target.
#include <optional>
#include <string>
#include <utility>

#include "web/http_server.h"

namespace vw::web {

HttpResponse answer(boost::beast::http::status status, std::string body,
                    const std::string& content_type = "application/json");
HttpResponse error_answer(boost::beast::http::status status, const std::string& message);

// "/api/state?token=x" → ("/api/state", "token=x").
std::pair<std::string, std::string> split_target(const std::string& target);
// The value of name=value in a query, as given (not percent-decoded); none if absent.
std::optional<std::string> query_value(const std::string& query, const std::string& name);

}  // namespace vw::web
