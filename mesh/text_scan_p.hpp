// Whitespace tokenizer with line numbers, and exact number parsing, for the text mesh formats.
#pragma once

#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

namespace sightline {

// A text file (a mesh, a camera file) without its UTF-8 byte order mark (editors on Windows write one): read with it,
// the mark would be taken for the first keyword and that line skipped. Text in UTF-16 or UTF-32
// (its mark, or a zero byte among the first) is refused by the caller through `encoding_error`.
inline std::string_view without_utf8_bom(std::string_view text) {
  return text.substr(0, 3) == "\xEF\xBB\xBF" ? text.substr(3) : text;
}

// Why the text cannot be read as ASCII or UTF-8 lines, or empty when it can.
inline const char* encoding_error(std::string_view text) {
  if (text.substr(0, 2) == "\xFF\xFE" || text.substr(0, 2) == "\xFE\xFF")
    return "the file is UTF-16 (or UTF-32) text; save it as ASCII or UTF-8";
  if (text.substr(0, 64).find('\0') != std::string_view::npos) return "the file holds NUL (0x00) bytes: it is binary, not text";
  // Lines ended by CR alone (classic Mac OS) would read as one line.
  const std::string_view head = text.substr(0, 4096);
  if (head.find('\n') == std::string_view::npos && head.find('\r') != std::string_view::npos && head.find('\r') + 1 < head.size())
    return "the file's lines end in CR alone (classic Mac OS); save it with LF or CRLF line ends";
  return "";
}

class TextScanner {
 public:
  struct Options {
    char comment = '\0';             // a token starting with this character comments out the line
    bool line_continuation = false;  // a backslash before a newline joins the two lines (OBJ)
  };

  explicit TextScanner(std::string_view text) : text_(text) {}
  TextScanner(std::string_view text, Options options) : text_(text), options_(options) {}

  // The next token, crossing line ends; empty at the end of the text.
  std::string_view next() {
    for (;;) {
      skip_blanks();
      if (pos_ >= text_.size()) return {};
      if (text_[pos_] == '\n') {
        ++pos_;
        ++line_;
        continue;
      }
      return take_token();
    }
  }

  // The next token on the current line; empty at the line's end (the newline is not consumed).
  std::string_view next_on_line() {
    skip_blanks();
    if (pos_ >= text_.size() || text_[pos_] == '\n') return {};
    return take_token();
  }

  // Moves to the start of the next line (past continued lines too).
  void skip_line() {
    while (!next_on_line().empty()) {
    }
    if (pos_ < text_.size()) {  // at the newline
      ++pos_;
      ++line_;
    }
  }

  // True when only blanks, comments and newlines remain.
  bool at_end() {
    for (;;) {
      skip_blanks();
      if (pos_ >= text_.size()) return true;
      if (text_[pos_] != '\n') return false;
      ++pos_;
      ++line_;
    }
  }

  std::size_t line() const { return line_; }   // 1-based line of the scan position
  std::size_t offset() const { return pos_; }  // byte offset of the scan position

 private:
  static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

  // Skips blanks, comments and (for OBJ) escaped newlines; stops at a newline or a token.
  void skip_blanks() {
    for (;;) {
      while (pos_ < text_.size() && is_blank(text_[pos_])) ++pos_;
      if (pos_ >= text_.size()) return;
      const char c = text_[pos_];
      if (options_.comment != '\0' && c == options_.comment) {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
        return;
      }
      if (options_.line_continuation && c == '\\' && continuation_ends_at(pos_ + 1)) {
        while (text_[pos_] != '\n') ++pos_;
        ++pos_;
        ++line_;
        continue;
      }
      return;
    }
  }

  // True when only blanks separate position p from a newline.
  bool continuation_ends_at(std::size_t p) const {
    while (p < text_.size() && (text_[p] == '\r' || text_[p] == ' ' || text_[p] == '\t')) ++p;
    return p < text_.size() && text_[p] == '\n';
  }

  std::string_view take_token() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_blank(text_[pos_]) && text_[pos_] != '\n' &&
           !(options_.comment != '\0' && text_[pos_] == options_.comment))
      ++pos_;
    return text_.substr(start, pos_ - start);
  }

  std::string_view text_;
  Options options_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

// Parses a whole token as a decimal number (a leading '+' allowed; "nan" and "inf" accepted, so
// the caller can name them). Overflow gives +-inf, underflow gives 0. False for anything else.
inline bool parse_double(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty() || token.front() == '+') return false;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value, std::chars_format::general);
  if (ptr != end) return false;
  if (ec == std::errc::result_out_of_range) {
    // from_chars leaves the value unset here; strtod gives the IEEE answer (+-HUGE_VAL or 0).
    const std::string copy(token);
    value = std::strtod(copy.c_str(), nullptr);
    return true;
  }
  return ec == std::errc();
}

// Parses a whole token as a decimal integer (a leading '+' allowed).
inline bool parse_int64(std::string_view token, std::int64_t& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty() || token.front() == '+') return false;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value);
  return ec == std::errc() && ptr == end;
}

// A token for an error message: quoted, cut short if long, unprintable bytes shown as '?'.
inline std::string quote_token(std::string_view token) {
  std::string s = "'";
  for (const char c : token.substr(0, 40)) s += (c >= 0x20 && c < 0x7f) ? c : '?';
  if (token.size() > 40) s += "...";
  s += "'";
  return s;
}

}  // namespace sightline
