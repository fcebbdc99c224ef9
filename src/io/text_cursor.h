// boundlod — a cursor over ASCII mesh text (OBJ, PLY ascii, OFF, STL ascii) that knows its line.
#pragma once

#include <charconv>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace boundlod::detail {

class TextCursor {
 public:
  TextCursor(const char* begin, const char* end, size_t first_line = 1) : p_(begin), end_(end), line_(first_line) {}

  size_t line() const { return line_; }
  const char* position() const { return p_; }
  std::string where() const { return "line " + std::to_string(line_); }
  bool at_end() {
    skip_blank(true);
    return p_ == end_;
  }

  // True when only spaces (and a `comment_char` comment) remain on the current line.
  bool at_line_end() {
    skip_blank(false);
    return p_ == end_ || *p_ == '\n' || *p_ == '\r';
  }

  // The next whitespace-separated token, crossing line breaks; empty at the end of the text.
  std::string_view token() {
    skip_blank(true);
    const char* start = p_;
    while (p_ != end_ && !is_space(*p_)) ++p_;
    return {start, static_cast<size_t>(p_ - start)};
  }

  // The next token on the current line only; empty when the line has no more tokens.
  std::string_view token_on_line() {
    if (at_line_end()) return {};
    return token();
  }

  // Skips the rest of the current line, including its line break.
  void skip_line() {
    while (p_ != end_ && *p_ != '\n') ++p_;
    if (p_ != end_) {
      ++p_;
      ++line_;
    }
  }

  void set_comment_char(char c) { comment_ = c; }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

  void skip_blank(bool cross_lines) {
    while (p_ != end_) {
      char c = *p_;
      if (c == '\n') {
        if (!cross_lines) return;
        ++line_;
        ++p_;
      } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
        ++p_;
      } else if (comment_ && c == comment_) {
        while (p_ != end_ && *p_ != '\n') ++p_;
      } else {
        return;
      }
    }
  }

  const char* p_;
  const char* end_;
  size_t line_;
  char comment_ = 0;
};

// The length of a UTF-8 byte order mark at the start of `text` (3, or 0 when there is none). Editors
// on Windows write one before OBJ, OFF or STL text; read as text it would glue onto the first
// keyword ("\xEF\xBB\xBFv" is not "v") and silently drop that line, shifting every later index.
inline size_t utf8_bom_length(std::string_view text) { return text.starts_with("\xEF\xBB\xBF") ? 3 : 0; }

// Parses a whole token as a double ("nan" and "inf" parse; callers check finiteness).
inline std::optional<double> parse_double(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

// Parses a whole token as a signed integer.
inline std::optional<long long> parse_integer(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  long long v = 0;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

}  // namespace boundlod::detail
