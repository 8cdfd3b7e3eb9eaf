#include "report/sarif.h"

#include "common/strings.h"

#include <cstdio>

namespace fiatlux::report {
namespace {

const char* level(Severity s) {
  switch (s) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "warning";
}

// "uniform-misspelled" → "UniformMisspelled" (SARIF's rule name is a readable identifier).
std::string rule_name(const std::string& id) {
  std::string out;
  bool upper = true;
  for (char c : id) {
    if (c == '-' || c == '_') {
      upper = true;
      continue;
    }
    out += upper && c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c;
    upper = false;
  }
  return out;
}

nlohmann::json rule_json(const std::string& id, const std::string& summary,
                         const std::string& description, Severity severity) {
  return {{"id", id},
          {"name", rule_name(id)},
          {"shortDescription", {{"text", summary}}},
          {"fullDescription", {{"text", description}}},
          {"help", {{"text", description + " (fiatlux rule " + id + ", docs/RULES.md)"}}},
          {"defaultConfiguration", {{"level", level(severity)}}}};
}

std::string escape_data(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '%') out += "%25";
    else if (c == '\r') out += "%0D";
    else if (c == '\n') out += "%0A";
    else out += c;
  }
  return out;
}

std::string escape_property(const std::string& s) {
  std::string out;
  for (char c : escape_data(s)) {
    if (c == ':') out += "%3A";
    else if (c == ',') out += "%2C";
    else out += c;
  }
  return out;
}

// Messages echo the user's source: their control characters are made visible (common/strings.h).
std::string message_text(const Diagnostic& d) {
  return visible_text(d.hint.empty() ? d.message : d.message + "\nhint: " + d.hint);
}

}  // namespace

std::string artifact_uri(const std::string& path) {
  std::string out = !path.empty() && path[0] == '/' ? "file://" : "";
  for (unsigned char c : path) {
    const bool plain = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                       c == '/' || c == '-' || c == '_' || c == '.' || c == '~';
    if (plain) {
      out += static_cast<char>(c);
    } else {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      out += buf;
    }
  }
  return out;
}

nlohmann::json sarif_json(const DiagnosticSink& diagnostics, const SarifOptions& options) {
  nlohmann::json rules = nlohmann::json::array();
  std::vector<std::string> ids;
  for (const auto& r : options.rules) {
    rules.push_back(rule_json(r.id, r.summary, r.description, r.severity));
    ids.push_back(r.id);
  }
  nlohmann::json results = nlohmann::json::array();
  for (const auto& d : diagnostics.items()) {
    size_t index = 0;
    while (index < ids.size() && ids[index] != d.rule) ++index;
    if (index == ids.size()) {  // a rule outside the catalogues (the GL driver's, say)
      rules.push_back(
          rule_json(d.rule, d.rule, "Reported by fiatlux as " + d.rule + ".", d.severity));
      ids.push_back(d.rule);
    }
    nlohmann::json result = {{"ruleId", d.rule},
                             {"ruleIndex", index},
                             {"level", level(d.severity)},
                             {"message", {{"text", message_text(d)}}}};
    const std::string file = d.where.known() ? d.where.file : options.fallback_file;
    if (!file.empty()) {
      nlohmann::json physical = {{"artifactLocation", {{"uri", artifact_uri(file)}}}};
      if (d.where.known() && d.where.line >= 1) {
        physical["region"] = {{"startLine", d.where.line}};
        if (d.where.column >= 1) physical["region"]["startColumn"] = d.where.column;
      }
      result["locations"] = nlohmann::json::array({{{"physicalLocation", physical}}});
    }
    results.push_back(std::move(result));
  }
  nlohmann::json driver = {{"name", "fiatlux"}, {"rules", rules}};
  if (!options.version.empty()) driver["version"] = options.version;
  return {
      {"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
      {"version", "2.1.0"},
      {"runs", nlohmann::json::array({{{"tool", {{"driver", driver}}}, {"results", results}}})}};
}

std::string github_annotations(const DiagnosticSink& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics.items()) {
    const char* cmd = d.severity == Severity::Error     ? "error"
                      : d.severity == Severity::Warning ? "warning"
                                                        : "notice";
    std::string props;
    auto add = [&](const std::string& key, const std::string& value) {
      props += (props.empty() ? " " : ",") + key + "=" + escape_property(value);
    };
    if (d.where.known()) {
      add("file", visible_text(d.where.file, false));
      if (d.where.line >= 1) add("line", std::to_string(d.where.line));
      if (d.where.line >= 1 && d.where.column >= 1) add("col", std::to_string(d.where.column));
    }
    add("title", visible_text(d.rule, false));
    out += std::string("::") + cmd + props + "::" + escape_data(message_text(d)) + "\n";
  }
  return out;
}

}  // namespace fiatlux::report
