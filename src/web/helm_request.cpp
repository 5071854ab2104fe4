#include "web/helm_request.h"

#include <nlohmann/json.hpp>

#include "pilot/external_helm.h"

namespace vw::web {
namespace {

// A JSON value as the text a TraCI client would have sent: numbers in their shortest form.
std::optional<std::string> parameter_text(const nlohmann::json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number()) return value.dump();
  return std::nullopt;
}

std::string known_keys() {
  std::string known = "control";
  for (const char* key : pilot::helm_keys::kOrderKeys) known += std::string(", ") + (key + 3);
  return known;
}

}  // namespace

HelmRequest parse_helm_request(const std::string& body, const vessel::VesselType& type) {
  HelmRequest request;
  const nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.empty()) {
    request.error = "the body must be a JSON object of helm keys (" + known_keys() +
                    "), e.g. {\"control\": \"external\", \"rudder_deg\": 20}";
    return request;
  }
  std::vector<std::pair<std::string, std::string>> parameters;
  for (const auto& [name, value] : j.items()) {
    const auto text = parameter_text(value);
    if (!text) {
      request.error = name + ": must be a number or a string";
      return request;
    }
    const std::string key = "vw." + name;
    bool known = key == pilot::helm_keys::kControl;
    for (const char* order : pilot::helm_keys::kOrderKeys) known = known || key == order;
    if (!known) {
      request.error = "unknown key " + name + " (the helm keys: " + known_keys() + ")";
      return request;
    }
    if (auto error = pilot::check_helm_parameter(&type, key, *text)) {
      request.error = *error;
      return request;
    }
    if (key == pilot::helm_keys::kControl) {
      parameters.insert(parameters.begin(), {key, *text});
    } else {
      parameters.emplace_back(key, *text);
    }
  }
  request.parameters = std::move(parameters);
  return request;
}

}  // namespace vw::web
