// Lint findings for code-scanning platforms: SARIF 2.1.0 (what GitHub code scanning uploads) and
// GitHub Actions workflow commands (::error file=...,line=...::message annotations).
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "common/diagnostics.h"
#include "lint/lint.h"

namespace fiatlux::report {

struct SarifOptions {
  std::string version;  // the tool's
  // The rules the run knows (lint::rule_catalog(), and the host lint's); a diagnostic whose rule is
  // in none of them gets a rule entry of its own.
  std::vector<lint::RuleInfo> rules;
  // Where a diagnostic without a file is reported (SARIF results need a location): usually the
  // fragment shader. Empty: such a result has no location.
  std::string fallback_file;
};

// One run: tool.driver {name, version, informationUri?, rules[] {id, name, shortDescription,
// fullDescription, help, defaultConfiguration.level}}, results[] {ruleId, ruleIndex, level,
// message.text, locations[].physicalLocation {artifactLocation.uri, region.startLine,
// startColumn}}. A diagnostic without a line gets no region (SARIF lines start at 1).
nlohmann::json sarif_json(const DiagnosticSink& diagnostics, const SarifOptions& options);

// A path as a SARIF artifact URI: relative paths stay relative (percent-encoded), absolute ones
// become file:// URIs.
std::string artifact_uri(const std::string& path);

// "::error file=F,line=L,col=C,title=RULE::message" per diagnostic (warning → ::warning, note →
// ::notice), escaped per GitHub's workflow-command rules (% CR LF in the message; also : and , in
// properties).
std::string github_annotations(const DiagnosticSink& diagnostics);

}  // namespace fiatlux::report
