#include "workbench/files/json_reader.hpp"

#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <sstream>

namespace crater::files {

namespace {

class Parser {
 public:
  Parser(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  JsonValue document() {
    JsonValue v = value(0);
    skip_space();
    if (at_ < text_.size()) fail("unexpected text after the value");
    return v;
  }

 private:
  static constexpr int kMaxDepth = 64;

  [[noreturn]] void fail(const std::string& what) const {
    std::size_t line = 1;
    for (std::size_t k = 0; k < at_ && k < text_.size(); ++k) line += text_[k] == '\n';
    throw JsonError(fmt::format("{}:{}: {}", source_, line, what));
  }
  void skip_space() {
    while (at_ < text_.size() && (text_[at_] == ' ' || text_[at_] == '\n' || text_[at_] == '\r' || text_[at_] == '\t'))
      ++at_;
  }
  bool consume(char c) {
    skip_space();
    if (at_ < text_.size() && text_[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!consume(c)) fail(fmt::format("expected '{}'", c));
  }
  bool literal(std::string_view word) {
    if (text_.substr(at_, word.size()) != word) return false;
    at_ += word.size();
    return true;
  }

  JsonValue value(int depth) {
    if (depth > kMaxDepth) fail("nested too deeply");
    skip_space();
    if (at_ >= text_.size()) fail("unexpected end of the text");
    JsonValue v;
    const char c = text_[at_];
    if (c == '{') {
      ++at_;
      v.type = JsonValue::Type::Object;
      if (consume('}')) return v;
      do {
        skip_space();
        if (at_ >= text_.size() || text_[at_] != '"') fail("expected a key in quotes");
        v.keys.push_back(string_literal());
        expect(':');
        v.items.push_back(value(depth + 1));
      } while (consume(','));
      expect('}');
    } else if (c == '[') {
      ++at_;
      v.type = JsonValue::Type::Array;
      if (consume(']')) return v;
      do v.items.push_back(value(depth + 1));
      while (consume(','));
      expect(']');
    } else if (c == '"') {
      v.type = JsonValue::Type::String;
      v.string = string_literal();
    } else if (literal("true") || literal("false")) {
      v.type = JsonValue::Type::Boolean;
      v.boolean = c == 't';
    } else if (literal("null")) {
      v.type = JsonValue::Type::Null;
    } else {
      v.type = JsonValue::Type::Number;
      const char* begin = text_.data() + at_;
      const auto [end, ec] = std::from_chars(begin, text_.data() + text_.size(), v.number);
      if (ec != std::errc() || end == begin) fail("expected a value");
      at_ += static_cast<std::size_t>(end - begin);
    }
    return v;
  }

  std::string string_literal() {
    ++at_;  // the opening quote
    std::string s;
    while (at_ < text_.size() && text_[at_] != '"') {
      char c = text_[at_++];
      if (c == '\\') {
        if (at_ >= text_.size()) break;
        const char e = text_[at_++];
        switch (e) {
          case 'n': c = '\n'; break;
          case 't': c = '\t'; break;
          case 'r': c = '\r'; break;
          case 'b': c = '\b'; break;
          case 'f': c = '\f'; break;
          case 'u': fail("\\u escapes are not supported");
          default: c = e;  // \" \\ \/
        }
      }
      s += c;
    }
    if (at_ >= text_.size()) fail("unterminated string");
    ++at_;  // the closing quote
    return s;
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t at_ = 0;
};

}  // namespace

const JsonValue* JsonValue::find(std::string_view key) const {
  if (type != Type::Object) return nullptr;
  for (std::size_t k = 0; k < keys.size(); ++k)
    if (keys[k] == key) return &items[k];
  return nullptr;
}

double JsonValue::number_or(std::string_view key, double fallback) const {
  const JsonValue* v = find(key);
  return v && v->is_number() ? v->number : fallback;
}

std::string JsonValue::string_or(std::string_view key, const std::string& fallback) const {
  const JsonValue* v = find(key);
  return v && v->type == Type::String ? v->string : fallback;
}

JsonValue parse_json(std::string_view text, const std::string& source) { return Parser(text, source).document(); }

JsonValue read_json_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw JsonError(file.string() + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_json(s.str(), file.string());
}

}  // namespace crater::files
