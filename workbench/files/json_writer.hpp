#pragma once
// A small JSON object writer for summary.json: flat keys with numbers,
// strings, booleans and arrays of numbers or strings, plus nested objects. Numbers are
// written with shortest round-trip precision.
#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

namespace crater::files {

class JsonObject {
 public:
  JsonObject& add(const std::string& key, double v) { return raw(key, number(v)); }
  JsonObject& add(const std::string& key, int v) { return raw(key, fmt::format("{}", v)); }
  JsonObject& add(const std::string& key, long long v) { return raw(key, fmt::format("{}", v)); }
  JsonObject& add(const std::string& key, unsigned long long v) { return raw(key, fmt::format("{}", v)); }
  JsonObject& add(const std::string& key, bool v) { return raw(key, v ? "true" : "false"); }
  JsonObject& add(const std::string& key, const char* v) { return raw(key, quote(v)); }
  JsonObject& add(const std::string& key, const std::string& v) { return raw(key, quote(v)); }
  JsonObject& add(const std::string& key, const std::vector<double>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + number(v[i]);
    return raw(key, s + "]");
  }
  JsonObject& add(const std::string& key, const std::vector<long long>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt::format("{}", v[i]);
    return raw(key, s + "]");
  }
  JsonObject& add(const std::string& key, const std::vector<std::string>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + quote(v[i]);
    return raw(key, s + "]");
  }
  JsonObject& add(const std::string& key, const JsonObject& o) { return raw(key, o.str(indent_ + 2)); }

  // Embeds an already-formatted JSON value (for example a stored summary).
  JsonObject& add_json(const std::string& key, const std::string& json) {
    if (json.empty()) return raw(key, "null");
    std::string nested;  // indent its lines to sit one level in
    for (char c : json) {
      nested += c;
      if (c == '\n') nested += "  ";
    }
    return raw(key, nested);
  }

  std::string str(int indent = 0) const {
    if (items_.empty()) return "{}";
    const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
    std::string s = "{\n";
    for (std::size_t i = 0; i < items_.size(); ++i)
      s += pad + items_[i] + (i + 1 < items_.size() ? ",\n" : "\n");
    return s + std::string(static_cast<std::size_t>(indent), ' ') + "}";
  }

 private:
  static std::string number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : "null"; }
  static std::string quote(const std::string& v) {
    std::string s = "\"";
    for (char c : v) {
      if (c == '"' || c == '\\') s += '\\';
      if (c == '\n') {
        s += "\\n";
        continue;
      }
      s += c;
    }
    return s + "\"";
  }
  JsonObject& raw(const std::string& key, const std::string& value) {
    items_.push_back(quote(key) + ": " + value);
    return *this;
  }
  std::vector<std::string> items_;
  int indent_ = 0;
};

}  // namespace crater::files
