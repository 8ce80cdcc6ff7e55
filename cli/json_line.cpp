#include "json_line.hpp"

#include <charconv>
#include <cstdint>
#include <optional>

#include "number.hpp"

namespace accel::cli {
namespace {

// The length of the valid UTF-8 sequence at the start of text, or 0.
std::size_t utf8_length(std::string_view text) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(0);
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;  // the allowed range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;   // no overlong forms
    if (lead == 0xED) high = 0x9F;  // no surrogates
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;
    if (lead == 0xF4) high = 0x8F;  // nothing above U+10FFFF
  }
  if (length == 0 || text.size() < length || byte(1) < low || byte(1) > high) return 0;
  for (std::size_t i = 2; i < length; ++i) {
    if (byte(i) < 0x80 || byte(i) > 0xBF) return 0;
  }
  return length;
}

void append_utf8(std::string& out, std::uint32_t code) {
  if (code < 0x80) {
    out += static_cast<char>(code);
  } else if (code < 0x800) {
    out += static_cast<char>(0xC0 | (code >> 6));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else if (code < 0x10000) {
    out += static_cast<char>(0xE0 | (code >> 12));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (code >> 18));
    out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
}

bool is_high_surrogate(std::uint32_t code) { return code >= 0xD800 && code <= 0xDBFF; }
bool is_low_surrogate(std::uint32_t code) { return code >= 0xDC00 && code <= 0xDFFF; }

class Reader {
 public:
  explicit Reader(std::string_view text) : text_(text) {}

  Result<std::vector<JsonField>> object() {
    std::vector<JsonField> fields;
    skip_space();
    if (!consume('{')) return fail("expected '{'");
    skip_space();
    if (consume('}')) return finish(std::move(fields));
    while (true) {
      skip_space();
      auto key = string();
      if (!key) return fail(in_string_.empty() ? "expected a key in double quotes" : in_string_);
      skip_space();
      if (!consume(':')) return fail("expected ':'");
      skip_space();
      auto value = scalar();
      if (!value) {
        return fail(in_string_.empty() ? "expected a number, true, false or a string" : in_string_);
      }
      fields.push_back({std::move(*key), std::move(*value)});
      skip_space();
      if (consume('}')) return finish(std::move(fields));
      if (!consume(',')) return fail("expected ',' or '}'");
    }
  }

 private:
  Result<std::vector<JsonField>> finish(std::vector<JsonField> fields) {
    skip_space();
    if (pos_ != text_.size()) return fail("unexpected text after the object");
    return fields;
  }

  InputError fail(const std::string& what) const {
    return InputError{"malformed JSON line: " + what + " at column " + std::to_string(pos_ + 1)};
  }

  void skip_space() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' ||
                                   text_[pos_] == '\r' || text_[pos_] == '\n')) {
      ++pos_;
    }
  }

  bool consume(char c) {
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }

  bool consume(std::string_view word) {
    if (text_.substr(pos_, word.size()) != word) return false;
    pos_ += word.size();
    return true;
  }

  std::optional<JsonScalar> scalar() {
    if (consume("true")) return JsonScalar{true};
    if (consume("false")) return JsonScalar{false};
    if (auto text = string()) return JsonScalar{std::move(*text)};
    if (auto number = this->number()) return JsonScalar{*number};
    return std::nullopt;
  }

  // JSON's number grammar, then the nearest double as every reader of text
  // takes it (number.hpp).
  std::optional<JsonNumber> number() {
    const std::size_t start = pos_;
    const auto digits = [&] {
      const std::size_t from = pos_;
      while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9') ++pos_;
      return pos_ > from;
    };
    consume('-');
    if (consume('0')) {
      // A leading zero stands alone.
    } else if (!digits()) {
      pos_ = start;
      return std::nullopt;
    }
    if (consume('.') && !digits()) return reject(start);
    if (consume('e') || consume('E')) {
      if (!consume('+')) consume('-');
      if (!digits()) return reject(start);
    }
    const std::string_view text = text_.substr(start, pos_ - start);
    const auto value = cli::number(text);
    if (!value) return reject(start);
    return JsonNumber{value->value, value->underflows, text};
  }

  std::nullopt_t reject(std::size_t start) {
    pos_ = start;
    return std::nullopt;
  }

  std::optional<std::string> string() {
    if (!consume('"')) return std::nullopt;
    std::string out;
    while (pos_ < text_.size()) {
      const std::size_t at = pos_;  // where a bad byte is reported
      const char c = text_[pos_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) {
        return bad_string("a control character in a string", at);
      }
      if (static_cast<unsigned char>(c) >= 0x80) {
        // JSON text is UTF-8, and answers quote keys back: pass on only valid UTF-8.
        const std::size_t length = utf8_length(text_.substr(at));
        if (length == 0) return bad_string("invalid UTF-8 in a string", at);
        out.append(text_.substr(at, length));
        pos_ = at + length;
        continue;
      }
      if (c != '\\') {
        out += c;
        continue;
      }
      if (pos_ >= text_.size()) break;
      const char escaped = text_[pos_++];
      switch (escaped) {
        case '"':
        case '\\':
        case '/':
          out += escaped;
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          auto code = hex4();
          if (!code) return bad_string("a bad \\u escape", at);
          // A pair of surrogate escapes spells one code point above U+FFFF.
          if (is_high_surrogate(*code) && text_.substr(pos_, 2) == "\\u") {
            const std::size_t low_at = pos_;
            pos_ += 2;
            const auto low = hex4();
            if (!low) return bad_string("a bad \\u escape", low_at);
            if (!is_low_surrogate(*low)) return bad_string("a lone surrogate \\u escape", at);
            code = 0x10000 + ((*code - 0xD800) << 10) + (*low - 0xDC00);
          } else if (is_high_surrogate(*code) || is_low_surrogate(*code)) {
            return bad_string("a lone surrogate \\u escape", at);
          }
          append_utf8(out, *code);
          break;
        }
        default:
          return bad_string("a bad escape in a string", at);
      }
    }
    return bad_string("an unterminated string", text_.size());
  }

  // The four hex digits after "\\u", consumed.
  std::optional<std::uint32_t> hex4() {
    std::uint32_t code = 0;
    const auto hex = text_.substr(pos_, 4);
    const auto parsed = std::from_chars(hex.data(), hex.data() + hex.size(), code, 16);
    if (hex.size() != 4 || parsed.ptr != hex.data() + 4) return std::nullopt;
    pos_ += 4;
    return code;
  }

  // Stops reading a string: what was wrong and where, for the message.
  std::nullopt_t bad_string(const char* what, std::size_t at) {
    in_string_ = what;
    pos_ = at;
    return std::nullopt;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  std::string in_string_;  // why the last string could not be read
};

}  // namespace

Result<std::vector<JsonField>> parse_flat_object(std::string_view text) {
  return Reader(text).object();
}

}  // namespace accel::cli
