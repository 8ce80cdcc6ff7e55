#include "json_line.hpp"

#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <optional>

namespace accel::cli {
namespace {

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
      if (!key) return fail("expected a key in double quotes");
      skip_space();
      if (!consume(':')) return fail("expected ':'");
      skip_space();
      auto value = scalar();
      if (!value) return fail("expected a number, true, false or a string");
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

  // JSON's number grammar, then std::from_chars for the correctly rounded value.
  std::optional<double> number() {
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
    double value = 0;
    const char* first = text_.data() + start;
    const char* last = text_.data() + pos_;
    const auto parsed = std::from_chars(first, last, value);
    // Out of range is overflow (strtod gives infinity, which the core then
    // reports as non-finite) or underflow (strtod gives the subnormal or zero).
    if (parsed.ec == std::errc::result_out_of_range) {
      return std::strtod(std::string(first, last).c_str(), nullptr);
    }
    if (parsed.ec != std::errc{} || parsed.ptr != last) return reject(start);
    return value;
  }

  std::optional<double> reject(std::size_t start) {
    pos_ = start;
    return std::nullopt;
  }

  std::optional<std::string> string() {
    if (!consume('"')) return std::nullopt;
    std::string out;
    while (pos_ < text_.size()) {
      const char c = text_[pos_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) return std::nullopt;
      if (c != '\\') {
        out += c;
        continue;
      }
      if (pos_ >= text_.size()) return std::nullopt;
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
          // Keys and texts here are ASCII; other code points are kept as '?'.
          std::uint32_t code = 0;
          const auto hex = text_.substr(pos_, 4);
          const auto parsed = std::from_chars(hex.data(), hex.data() + hex.size(), code, 16);
          if (hex.size() != 4 || parsed.ptr != hex.data() + 4) return std::nullopt;
          pos_ += 4;
          out += code < 0x80 ? static_cast<char>(code) : '?';
          break;
        }
        default:
          return std::nullopt;
      }
    }
    return std::nullopt;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

}  // namespace

Result<std::vector<JsonField>> parse_flat_object(std::string_view text) {
  return Reader(text).object();
}

}  // namespace accel::cli
