#pragma once
// Reads back the JSON crater writes (summary.json and the figures' .json):
// objects, arrays, numbers, strings, booleans and null. The figures of a
// sweep read each run's summary.json through this, by key, so a key a run
// did not write (an output switched off) is simply absent, not an error.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace crater::files {

struct JsonError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct JsonValue {
  enum class Type { Null, Boolean, Number, String, Array, Object };
  Type type = Type::Null;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<JsonValue> items;   // an array's elements, or an object's values
  std::vector<std::string> keys;  // an object's keys, in file order (items[k] is keys[k]'s value)

  bool is_number() const { return type == Type::Number; }
  bool is_object() const { return type == Type::Object; }
  // An object's member, or nullptr if this is no object or has no such key.
  const JsonValue* find(std::string_view key) const;
  // The member's number; `fallback` if absent or not a number (null included).
  double number_or(std::string_view key, double fallback) const;
  // The member's string; `fallback` if absent or not a string.
  std::string string_or(std::string_view key, const std::string& fallback) const;
};

// Parses one JSON value (the whole text); throws JsonError naming `source`
// and the line of what does not parse.
JsonValue parse_json(std::string_view text, const std::string& source = "JSON");
// Reads and parses a file; throws JsonError naming it when it cannot be read.
JsonValue read_json_file(const std::filesystem::path& file);

}  // namespace crater::files
