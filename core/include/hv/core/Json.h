// A small strict JSON value with a parser and a writer: the safetensors headers and model.json need no more,
// and hv_core must build where no JSON package is installed.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace hv {

class JsonValue {
 public:
  enum class Type { Null, Bool, Number, String, Array, Object };
  using Array = std::vector<JsonValue>;
  using Object = std::map<std::string, JsonValue>;

  JsonValue() = default;
  JsonValue(bool b) : type_(Type::Bool), bool_(b) {}
  JsonValue(double n) : type_(Type::Number), number_(n) {}
  JsonValue(int n) : type_(Type::Number), number_(n) {}
  JsonValue(std::int64_t n) : type_(Type::Number), number_(static_cast<double>(n)) {}
  JsonValue(const char* s) : type_(Type::String), string_(s) {}
  JsonValue(std::string s) : type_(Type::String), string_(std::move(s)) {}
  JsonValue(Array a) : type_(Type::Array), array_(std::move(a)) {}
  JsonValue(Object o) : type_(Type::Object), object_(std::move(o)) {}

  // Throws hv::Error("<what>: ... at offset N") on malformed text, trailing garbage or depth > 64.
  static JsonValue parse(const std::string& text, const std::string& what = "JSON");
  std::string dump(int indent = -1) const;

  Type type() const { return type_; }
  bool isNull() const { return type_ == Type::Null; }
  bool isNumber() const { return type_ == Type::Number; }
  bool isString() const { return type_ == Type::String; }
  bool isArray() const { return type_ == Type::Array; }
  bool isObject() const { return type_ == Type::Object; }

  // Typed access; each throws hv::Error naming `what` (e.g. "model.json: key 'views'") on a type mismatch.
  bool asBool(const std::string& what) const;
  double asNumber(const std::string& what) const;
  std::int64_t asInteger(const std::string& what) const;  // a number with no fractional part
  const std::string& asString(const std::string& what) const;
  const Array& asArray(const std::string& what) const;
  const Object& asObject(const std::string& what) const;

  bool contains(const std::string& key) const { return isObject() && object_.count(key) > 0; }
  // Object member; throws hv::Error naming `what` and the key when it is missing.
  const JsonValue& at(const std::string& key, const std::string& what) const;
  JsonValue& operator[](const std::string& key);  // makes this an object when null

 private:
  Type type_ = Type::Null;
  bool bool_ = false;
  double number_ = 0;
  std::string string_;
  Array array_;
  Object object_;
};

}  // namespace hv
