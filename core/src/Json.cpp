// Recursive-descent JSON (RFC 8259) parser and writer.
#include "hv/core/Json.h"

#include "hv/core/Error.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace hv {
namespace {

class Parser {
 public:
  Parser(const std::string& text, const std::string& what) : s_(text), what_(what) {}

  JsonValue document() {
    JsonValue v = value(0);
    skipSpace();
    if (pos_ != s_.size()) fail("unexpected text after the JSON value");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw Error(what_ + ": " + message + " at offset " + std::to_string(pos_));
  }
  void skipSpace() {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r')) ++pos_;
  }
  char peek() {
    skipSpace();
    if (pos_ >= s_.size()) fail("unexpected end");
    return s_[pos_];
  }
  void expect(const char* word) {
    for (const char* c = word; *c; ++c, ++pos_) {
      if (pos_ >= s_.size() || s_[pos_] != *c) fail(std::string("expected '") + word + "'");
    }
  }

  JsonValue value(int depth) {
    if (depth > 64) fail("nesting too deep");
    const char c = peek();
    if (c == '{') return object(depth);
    if (c == '[') return array(depth);
    if (c == '"') return JsonValue(string());
    if (c == 't') return expect("true"), JsonValue(true);
    if (c == 'f') return expect("false"), JsonValue(false);
    if (c == 'n') return expect("null"), JsonValue();
    if (c == '-' || (c >= '0' && c <= '9')) return JsonValue(number());
    fail(std::string("unexpected character '") + c + "'");
  }

  JsonValue object(int depth) {
    ++pos_;
    JsonValue::Object members;
    if (peek() == '}') return ++pos_, JsonValue(std::move(members));
    while (true) {
      if (peek() != '"') fail("expected a key");
      std::string key = string();
      if (peek() != ':') fail("expected ':'");
      ++pos_;
      if (members.count(key)) fail("duplicate key '" + key + "'");
      members.emplace(std::move(key), value(depth + 1));
      const char c = peek();
      ++pos_;
      if (c == '}') return JsonValue(std::move(members));
      if (c != ',') fail("expected ',' or '}'");
    }
  }

  JsonValue array(int depth) {
    ++pos_;
    JsonValue::Array items;
    if (peek() == ']') return ++pos_, JsonValue(std::move(items));
    while (true) {
      items.push_back(value(depth + 1));
      const char c = peek();
      ++pos_;
      if (c == ']') return JsonValue(std::move(items));
      if (c != ',') fail("expected ',' or ']'");
    }
  }

  double number() {
    const size_t start = pos_;
    if (s_[pos_] == '-') ++pos_;
    auto digits = [&] {
      const size_t from = pos_;
      while (pos_ < s_.size() && s_[pos_] >= '0' && s_[pos_] <= '9') ++pos_;
      if (pos_ == from) fail("malformed number");
    };
    if (pos_ < s_.size() && s_[pos_] == '0') {
      ++pos_;
    } else {
      digits();
    }
    if (pos_ < s_.size() && s_[pos_] == '.') ++pos_, digits();
    if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
      ++pos_;
      if (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-')) ++pos_;
      digits();
    }
    std::istringstream in(s_.substr(start, pos_ - start));
    in.imbue(std::locale::classic());
    double v = 0;
    in >> v;
    if (!in || !std::isfinite(v)) fail("number out of range");
    return v;
  }

  static void appendUtf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
      out += char(cp);
    } else if (cp < 0x800) {
      out += char(0xC0 | (cp >> 6)), out += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += char(0xE0 | (cp >> 12)), out += char(0x80 | ((cp >> 6) & 0x3F)), out += char(0x80 | (cp & 0x3F));
    } else {
      out += char(0xF0 | (cp >> 18)), out += char(0x80 | ((cp >> 12) & 0x3F));
      out += char(0x80 | ((cp >> 6) & 0x3F)), out += char(0x80 | (cp & 0x3F));
    }
  }

  unsigned hex4() {
    if (pos_ + 4 > s_.size()) fail("truncated \\u escape");
    unsigned v = 0;
    for (int i = 0; i < 4; ++i) {
      const char c = s_[pos_++];
      v <<= 4;
      if (c >= '0' && c <= '9') v |= c - '0';
      else if (c >= 'a' && c <= 'f') v |= c - 'a' + 10;
      else if (c >= 'A' && c <= 'F') v |= c - 'A' + 10;
      else fail("bad \\u escape");
    }
    return v;
  }

  std::string string() {
    ++pos_;  // opening quote
    std::string out;
    while (true) {
      if (pos_ >= s_.size()) fail("unterminated string");
      const char c = s_[pos_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (pos_ >= s_.size()) fail("unterminated string");
      const char e = s_[pos_++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned cp = hex4();
          if (cp >= 0xD800 && cp < 0xDC00) {
            if (pos_ + 2 > s_.size() || s_[pos_] != '\\' || s_[pos_ + 1] != 'u') fail("lone surrogate");
            pos_ += 2;
            const unsigned low = hex4();
            if (low < 0xDC00 || low >= 0xE000) fail("bad surrogate pair");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          }
          appendUtf8(out, cp);
          break;
        }
        default: fail("bad escape");
      }
    }
  }

  const std::string& s_;
  const std::string& what_;
  size_t pos_ = 0;
};

void dumpString(std::ostringstream& out, const std::string& s) {
  out << '"';
  for (unsigned char c : s) {
    switch (c) {
      case '"': out << "\\\""; break;
      case '\\': out << "\\\\"; break;
      case '\n': out << "\\n"; break;
      case '\r': out << "\\r"; break;
      case '\t': out << "\\t"; break;
      default:
        if (c < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out << buffer;
        } else {
          out << c;
        }
    }
  }
  out << '"';
}

void dumpValue(std::ostringstream& out, const JsonValue& v, int indent, int level) {
  const std::string pad = indent < 0 ? "" : "\n" + std::string(static_cast<size_t>(indent) * (level + 1), ' ');
  const std::string close = indent < 0 ? "" : "\n" + std::string(static_cast<size_t>(indent) * level, ' ');
  switch (v.type()) {
    case JsonValue::Type::Null: out << "null"; break;
    case JsonValue::Type::Bool: out << (v.asBool("") ? "true" : "false"); break;
    case JsonValue::Type::Number: {
      const double n = v.asNumber("");
      if (n == std::floor(n) && std::abs(n) < 9e15) {
        out << static_cast<long long>(n);
      } else {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.17g", n);
        out << buffer;
      }
      break;
    }
    case JsonValue::Type::String: dumpString(out, v.asString("")); break;
    case JsonValue::Type::Array: {
      const auto& a = v.asArray("");
      out << '[';
      for (size_t i = 0; i < a.size(); ++i) {
        out << (i ? "," : "") << pad;
        dumpValue(out, a[i], indent, level + 1);
      }
      out << (a.empty() ? "" : close) << ']';
      break;
    }
    case JsonValue::Type::Object: {
      const auto& o = v.asObject("");
      out << '{';
      bool first = true;
      for (const auto& [key, value] : o) {
        out << (first ? "" : ",") << pad;
        first = false;
        dumpString(out, key);
        out << (indent < 0 ? ":" : ": ");
        dumpValue(out, value, indent, level + 1);
      }
      out << (o.empty() ? "" : close) << '}';
      break;
    }
  }
}

const char* typeName(JsonValue::Type t) {
  switch (t) {
    case JsonValue::Type::Null: return "null";
    case JsonValue::Type::Bool: return "a boolean";
    case JsonValue::Type::Number: return "a number";
    case JsonValue::Type::String: return "a string";
    case JsonValue::Type::Array: return "an array";
    case JsonValue::Type::Object: return "an object";
  }
  return "?";
}

}  // namespace

JsonValue JsonValue::parse(const std::string& text, const std::string& what) { return Parser(text, what).document(); }

std::string JsonValue::dump(int indent) const {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  dumpValue(out, *this, indent, 0);
  return out.str();
}

#define HV_JSON_CHECK(expected, name)                                                           \
  if (type_ != expected) {                                                                      \
    throw Error(what + " must be " + typeName(expected) + ", not " + typeName(type_));         \
  }

bool JsonValue::asBool(const std::string& what) const {
  HV_JSON_CHECK(Type::Bool, "boolean");
  return bool_;
}
double JsonValue::asNumber(const std::string& what) const {
  HV_JSON_CHECK(Type::Number, "number");
  return number_;
}
std::int64_t JsonValue::asInteger(const std::string& what) const {
  HV_JSON_CHECK(Type::Number, "number");
  if (number_ != std::floor(number_) || std::abs(number_) > 9.007e15) throw Error(what + " must be a whole number");
  return static_cast<std::int64_t>(number_);
}
const std::string& JsonValue::asString(const std::string& what) const {
  HV_JSON_CHECK(Type::String, "string");
  return string_;
}
const JsonValue::Array& JsonValue::asArray(const std::string& what) const {
  HV_JSON_CHECK(Type::Array, "array");
  return array_;
}
const JsonValue::Object& JsonValue::asObject(const std::string& what) const {
  HV_JSON_CHECK(Type::Object, "object");
  return object_;
}
#undef HV_JSON_CHECK

const JsonValue& JsonValue::at(const std::string& key, const std::string& what) const {
  const auto& o = asObject(what);
  const auto it = o.find(key);
  if (it == o.end()) throw Error(what + " has no key '" + key + "'");
  return it->second;
}

JsonValue& JsonValue::operator[](const std::string& key) {
  if (type_ == Type::Null) type_ = Type::Object;
  if (type_ != Type::Object) throw Error("JSON value is not an object");
  return object_[key];
}

}  // namespace hv
