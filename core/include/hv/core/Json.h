// JSON through nlohmann-json, with HandView's errors: whatever goes wrong reading a document is an
// hv::Error that names the file (`what`) and, for malformed text, the line, column and byte; for a missing
// key or a value of the wrong type, the key.
#pragma once

#include "hv/core/Error.h"

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>
#include <utility>

namespace hv {

using Json = nlohmann::json;

// nlohmann's message without its "[json.exception.type_error.302] " tag.
std::string jsonMessage(const nlohmann::json::exception& e);

// Parses one JSON document; malformed text, trailing text or nesting deeper than 64 is an hv::Error
// "<what>: ... (byte N)".
Json parseJson(const std::string& text, const std::string& what);

// Runs `read`, which reads a document through nlohmann's API and jsonField(), and turns the exceptions
// nlohmann throws for a missing key or a wrong type into hv::Error "<what>: ...".
template <class Read>
decltype(auto) readJson(const std::string& what, Read&& read) {
  try {
    return std::forward<Read>(read)();
  } catch (const nlohmann::json::exception& e) {
    throw Error(what + ": " + jsonMessage(e));
  }
}

// A whole number: get<int>() would truncate 2.5 without a word. Throws nlohmann's type_error otherwise.
std::int64_t jsonInteger(const Json& value);

// object.at(key).get<T>(), whose type error names the key ("views: type must be a whole number, but is
// string"; nlohmann's own names only the types); integers must be whole numbers. The second form gives
// `fallback` when the key is absent. Throws nlohmann's exceptions: call it inside readJson.
template <class T>
T jsonField(const Json& object, const std::string& key) {
  const Json& value = object.at(key);
  try {
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
      return static_cast<T>(jsonInteger(value));
    } else {
      return value.template get<T>();
    }
  } catch (const nlohmann::json::type_error& e) {
    throw nlohmann::json::type_error::create(e.id, key + ": " + jsonMessage(e), &value);
  }
}
template <class T>
T jsonField(const Json& object, const std::string& key, T fallback) {
  return object.contains(key) ? jsonField<T>(object, key) : std::move(fallback);
}

}  // namespace hv
