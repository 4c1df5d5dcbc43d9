#include "hv/core/Json.h"

#include <cmath>
#include <set>
#include <vector>

namespace hv {

std::string jsonMessage(const nlohmann::json::exception& e) {
  const std::string message = e.what();
  const size_t tag = message.rfind("[json.exception.", 0) == 0 ? message.find("] ") : std::string::npos;
  return tag == std::string::npos ? message : message.substr(tag + 2);
}

Json parseJson(const std::string& text, const std::string& what) {
  // Deeper documents are no HandView file's, and dump() recurses once per level. A repeated key is an
  // error, as the safetensors format says, rather than nlohmann's last-one-wins.
  constexpr int kMaxDepth = 64;
  std::vector<std::set<std::string>> keys;
  const Json::parser_callback_t check = [&](int level, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
      case Json::parse_event_t::array_start:
        if (level >= kMaxDepth) throw Error(what + ": nested deeper than " + std::to_string(kMaxDepth) + " levels");
        if (event == Json::parse_event_t::object_start) keys.emplace_back();
        break;
      case Json::parse_event_t::object_end:
        keys.pop_back();
        break;
      case Json::parse_event_t::key:
        if (!keys.back().insert(parsed.get<std::string>()).second) {
          throw Error(what + ": the key '" + parsed.get<std::string>() + "' appears twice in one object");
        }
        break;
      default:
        break;
    }
    return true;
  };
  try {
    return Json::parse(text, check);
  } catch (const Json::parse_error& e) {
    throw Error(what + ": " + jsonMessage(e) + " (byte " + std::to_string(e.byte) + ")");
  } catch (const Json::exception& e) {  // out_of_range: a number too large for a double, such as 1e999
    throw Error(what + ": " + jsonMessage(e));
  }
}

std::int64_t jsonInteger(const Json& value) {
  if (value.is_number_integer()) return value.get<std::int64_t>();
  if (value.is_number_float()) {
    const double n = value.get<double>();
    if (n == std::floor(n) && std::abs(n) < 9.007e15) return static_cast<std::int64_t>(n);
  }
  throw Json::type_error::create(302, std::string("type must be a whole number, but is ") + value.type_name(), &value);
}

}  // namespace hv
