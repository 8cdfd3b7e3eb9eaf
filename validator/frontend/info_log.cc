#include "frontend/info_log.h"

#include <regex>

#include "common/rule_ids.h"
#include "common/source.h"
#include "common/strings.h"

namespace fiatlux::frontend {

int column_of_token(const std::string& text, int line, const std::string& token) {
  auto lines = split_lines(text);
  if (line < 1 || line > static_cast<int>(lines.size())) return 1;
  const std::string& l = lines[static_cast<size_t>(line - 1)];
  if (!token.empty()) {
    auto at = l.find(token);
    if (at != std::string::npos) return static_cast<int>(at) + 1;
  }
  auto first = l.find_first_not_of(" \t");
  return first == std::string::npos ? 1 : static_cast<int>(first) + 1;
}

void remap_info_log(const std::string& raw_log, const SourceFile& file, const RuleId& error_rule,
                    const RuleId& warning_rule, DiagnosticSink& sink) {
  // glslang quotes a lone byte of a multi-byte character ("'\xdd' : unexpected token"): each byte
  // that is not UTF-8 becomes U+FFFD, or the JSON writers refuse the message (found by fuzz_lint).
  std::string log = raw_log;
  for (size_t bad; (bad = first_invalid_utf8(log)) != std::string::npos;)
    log.replace(bad, 1, "\xEF\xBF\xBD");
  // "ERROR: 0:12: 'token' : message" or "WARNING: 0:3: message".
  // glslang names the string (our file path) or its number: "ERROR: path:12: ..." / "0:12:".
  static const std::regex located(R"(^(ERROR|WARNING): (.+?):(\d+): (.*)$)");
  static const std::regex quoted(R"(^'([^']*)' : (.*)$)");
  const auto lines = split_lines(log);
  for (size_t li = 0; li < lines.size(); ++li) {
    const std::string& raw = lines[li];
    std::string line = raw;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (line.empty()) continue;
    std::smatch m;
    if (std::regex_match(line, m, located)) {
      const bool error = m[1] == "ERROR";
      const int lineno = std::stoi(m[3]);
      std::string rest = m[4];
      std::string token;
      std::smatch q;
      std::string message = rest;
      std::string text = rest;
      if (std::regex_match(rest, q, quoted)) {
        token = q[1];
        text = q[2];
        message = token.empty() ? std::string(q[2]) : "'" + token + "': " + std::string(q[2]);
      }
      while (!message.empty() && message.back() == ' ') message.pop_back();
      // glslang closes each failed stage with this line; it adds nothing.
      if (token.empty() && message.find("compilation terminated") != std::string::npos) continue;
      Location where{file.path, lineno, column_of_token(file.text, lineno, token)};
      const RuleId& rule = error ? error_rule : warning_rule;
      Diagnostic d{rule.severity, rule.id, where, message,
                   error ? "fix this line; glslang (the GLSL reference compiler) rejects it" : ""};
      // glslang's terse wording for a rule students trip on, said plainly.
      if (text.find("must be qualified as flat") != std::string::npos) {
        d.rule = rules::kVaryingNotFlat.id;
        d.message = "a fragment input of type '" + token +
                    "' must be qualified flat: integer and double values cannot be interpolated";
        d.hint = "write 'flat in' here and 'flat out' on the vertex output";
      }
      sink.report(std::move(d));
      continue;
    }
    if (line.rfind("ERROR: ", 0) == 0) {
      std::string msg = line.substr(7);
      // Summary lines repeat what was already reported.
      if (msg.find("compilation errors") != std::string::npos ||
          msg.find("No code generated") != std::string::npos)
        continue;
      if (msg.rfind("Linking ", 0) == 0) {
        auto colon = msg.find(": ");
        if (colon != std::string::npos) msg = msg.substr(colon + 2);
      }
      // Continuation lines ("    vertex stage: ...") belong to this message.
      while (li + 1 < lines.size() && !lines[li + 1].empty() && lines[li + 1][0] == ' ') {
        std::string more = lines[++li];
        more.erase(0, more.find_first_not_of(' '));
        while (!more.empty() && (more.back() == ' ' || more.back() == '\r')) more.pop_back();
        msg += (msg.back() == ':' ? " " : "; ") + more;
      }
      sink.report(error_rule, Location{file.path}, msg,
                  "the stages do not fit together; see the message");
    }
  }
}

}  // namespace fiatlux::frontend
