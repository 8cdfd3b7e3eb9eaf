#include "spec/internal/json_positions.h"

#include <cctype>
#include <cstring>
#include <set>

namespace fiatlux::spec {

std::string json_pointer_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

namespace {

// A minimal walker over text that nlohmann has already accepted as JSON: it only needs to find
// where values and keys start, so it does not re-validate.
class Walker {
 public:
  Walker(const std::string& path, const std::string& text, JsonPositions& out)
      : path_(path), text_(text), out_(out) {}

  Status value(const std::string& ptr, int depth) {
    skip_ws();
    out_.value_offset[ptr] = pos_;
    if (depth > 256) return ok_status();  // nlohmann bounds nesting too; keep positions shallow
    if (pos_ >= text_.size()) return ok_status();
    char c = text_[pos_];
    if (c == '{') return object(ptr, depth);
    if (c == '[') return array(ptr, depth);
    if (c == '"') {
      string_literal();
      return ok_status();
    }
    while (pos_ < text_.size() && !std::strchr(",]} \t\r\n", text_[pos_])) ++pos_;
    return ok_status();
  }

 private:
  Status object(const std::string& ptr, int depth) {
    ++pos_;  // {
    std::set<std::string> seen;
    for (;;) {
      skip_ws();
      if (pos_ >= text_.size()) return ok_status();
      if (text_[pos_] == '}') {
        ++pos_;
        return ok_status();
      }
      if (text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      size_t key_at = pos_;
      std::string key = string_literal();
      std::string child = ptr + "/" + json_pointer_token(key);
      if (!seen.insert(key).second) {
        return make_error(ErrorKind::Input, "duplicate key \"" + key + "\"",
                          location_of_offset(path_, text_, key_at),
                          "remove one of them: JSON readers silently keep only the last");
      }
      out_.key_offset[child] = key_at;
      skip_ws();
      if (pos_ < text_.size() && text_[pos_] == ':') ++pos_;
      if (auto s = value(child, depth + 1); !s) return s;
    }
  }

  Status array(const std::string& ptr, int depth) {
    ++pos_;  // [
    int index = 0;
    for (;;) {
      skip_ws();
      if (pos_ >= text_.size()) return ok_status();
      if (text_[pos_] == ']') {
        ++pos_;
        return ok_status();
      }
      if (text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (auto s = value(ptr + "/" + std::to_string(index++), depth + 1); !s) return s;
    }
  }

  // Decodes the simple escapes; \u sequences are kept raw (keys in specs are ASCII).
  std::string string_literal() {
    std::string s;
    ++pos_;  // opening quote
    while (pos_ < text_.size() && text_[pos_] != '"') {
      if (text_[pos_] == '\\' && pos_ + 1 < text_.size()) {
        char e = text_[pos_ + 1];
        s += (e == 'n') ? '\n' : (e == 't') ? '\t' : e;
        pos_ += 2;
        continue;
      }
      s += text_[pos_++];
    }
    ++pos_;  // closing quote
    return s;
  }

  void skip_ws() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }

  const std::string& path_;
  const std::string& text_;
  JsonPositions& out_;
  size_t pos_ = 0;
};

}  // namespace

Expected<JsonPositions> index_json_positions(const std::string& path, const std::string& text) {
  JsonPositions positions;
  Walker walker(path, text, positions);
  if (auto s = walker.value("", 0); !s) return s.error();
  return positions;
}

}  // namespace fiatlux::spec
