// What `spec init` settles by checking the solution under its draft (spec_settle.h): the values
// of uniforms outside the model, the kinds' selector values, and the conventions a solution's
// text can hide.
#include "cli/internal/spec_settle.h"

#include <algorithm>
#include <functional>
#include <optional>
#include <regex>

#include "spec/spec.h"

namespace fiatlux::cli {
namespace {

check::CheckOptions check_options(gl::BackendKind kind, check::Quality quality) {
  check::CheckOptions copt;
  copt.backend = kind;
  copt.quality = quality;
  copt.cost = false;
  return copt;
}

// The conventions a solution's text may not show (an attenuation inside a helper, an ambient
// returned before the cone test), with every value each may take.
const std::vector<std::pair<std::string, std::vector<nlohmann::ordered_json>>>& settleable() {
  static const std::vector<std::pair<std::string, std::vector<nlohmann::ordered_json>>> k = {
      {"ambient_attenuated", {false, true}},
      {"ambient_cut_by_cone", {false, true}},
      {"directional_dir", {"toward_scene", "toward_light"}},
      {"cutoff_units", {"radians", "degrees", "cosine"}},
      {"attenuation", {"inverse_c_d2", "inverse_c_d"}}};
  return k;
}

// The values worth trying for a uniform outside the model the spec does not set (a mode switch,
// a lighting toggle, a tint): for an int, the numbers the shaders compare it with (largest first:
// the last mode is usually the full lighting), then 1 and 0; a bool true, then false; a float or
// vector all 1s, then 0s.
std::vector<nlohmann::ordered_json> candidate_values(const frontend::DeclaredUniform& u,
                                                     const std::string& text) {
  const std::string t = u.type.name;
  if (t == "bool") return {true, false};
  if (t == "int" || t == "uint") {
    std::vector<long> seen;
    const std::regex compared("\\b" + u.name + "\\s*(?:==|!=|>=|<=|>|<)\\s*(\\d+)");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), compared);
         it != std::sregex_iterator(); ++it)
      seen.push_back(std::stol((*it)[1]));
    for (long k : {1L, 0L}) seen.push_back(k);
    std::vector<nlohmann::ordered_json> out;
    std::sort(seen.begin(), seen.end() - 2, std::greater<long>());
    for (long k : seen)
      if (std::find(out.begin(), out.end(), nlohmann::ordered_json(k)) == out.end() &&
          out.size() < 6)
        out.push_back(k);
    return out;
  }
  const int n = t == "float" ? 1 : t == "vec2" ? 2 : t == "vec3" ? 3 : t == "vec4" ? 4 : 0;
  if (n == 0) return {};
  if (n == 1) return {1, 0};
  return {std::vector<int>(static_cast<size_t>(n), 1), std::vector<int>(static_cast<size_t>(n), 0)};
}

// When the solution fails because a uniform outside the model reads 0 (lint's uniform-unknown),
// the check decides its value: the candidates of every such uniform are tried together (at most
// 64 combinations, at quick quality) and the first the solution passes under goes into "set",
// each printed as a guess. False when none passes.
bool settle_set(draft::DraftResult& result, const frontend::Reflection& reflection,
                const check::CheckResult& failed, const SourceFile& vs, const SourceFile& fs,
                gl::BackendKind kind) {
  std::vector<const frontend::DeclaredUniform*> unknown;
  std::vector<std::vector<nlohmann::ordered_json>> values;
  for (const auto& d : failed.lint.diagnostics.items()) {
    if (d.rule != "uniform-unknown") continue;
    const auto* u = reflection.uniform(d.subject);
    if (u == nullptr || u->is_sampler || u->type.array_size != 0) continue;
    auto v = candidate_values(*u, vs.text + "\n" + fs.text);
    if (v.empty()) continue;
    unknown.push_back(u);
    values.push_back(std::move(v));
  }
  if (unknown.empty()) return false;
  auto passing = [](const check::CheckResult& r) {
    int n = 0;
    for (const auto& t : r.terms) n += t.status == check::TermStatus::Pass;
    return n;
  };
  // The combination under which most terms pass (a convention the text misread may still fail
  // some: settle_conventions comes next); the first of equals.
  int best = passing(failed);
  std::optional<nlohmann::ordered_json> best_spec;
  std::vector<size_t> at(unknown.size(), 0), best_at;
  for (int tried = 0; tried < 64; ++tried) {
    auto trial = result.spec;
    for (size_t k = 0; k < unknown.size(); ++k) trial["set"][unknown[k]->name] = values[k][at[k]];
    if (auto loaded = spec::parse_spec("<draft>", draft::format_spec(trial))) {
      const auto r = check::run_check(*loaded, vs, fs, check_options(kind, check::Quality::Quick));
      if (passing(r) > best) best = passing(r), best_spec = trial, best_at = at;
      if (r.verdict == check::Verdict::Pass) break;
    }
    size_t k = 0;  // the next combination, the first uniform fastest
    while (k < at.size() && ++at[k] == values[k].size()) at[k++] = 0;
    if (k == at.size()) break;
  }
  if (!best_spec) return false;
  for (size_t k = 0; k < unknown.size(); ++k)
    result.guesses.push_back({"set." + unknown[k]->name + " = " + values[k][best_at[k]].dump() +
                                  ": a uniform outside the model; with this value the most terms "
                                  "pass (" +
                                  std::to_string(best) + ", checked)",
                              unknown[k]->where});
  result.spec = *best_spec;
  return true;
}

// A struct of every kind (spec::Selector): the kinds' selector values the draft guessed are tried
// in every order (at quick quality), and the order under which most terms pass is kept.
bool settle_selectors(draft::DraftResult& result, const SourceFile& vs, const SourceFile& fs,
                      gl::BackendKind kind) {
  std::vector<std::string> kinds;
  std::vector<int> values;
  for (auto& [k, l] : result.spec["lights"].items())
    if (l.contains("selector")) {
      kinds.push_back(k);
      values.push_back(l["selector"]["value"].get<int>());
    }
  if (kinds.size() < 2) return false;
  const auto original = values;
  std::sort(values.begin(), values.end());
  int best = -1;
  std::vector<int> best_values;
  do {
    auto trial = result.spec;
    for (size_t i = 0; i < kinds.size(); ++i)
      trial["lights"][kinds[i]]["selector"]["value"] = values[i];
    auto loaded = spec::parse_spec("<draft>", draft::format_spec(trial));
    if (!loaded) continue;
    const auto r = check::run_check(*loaded, vs, fs, check_options(kind, check::Quality::Quick));
    int n = 0;
    for (const auto& t : r.terms) n += t.status == check::TermStatus::Pass;
    if (n > best) best = n, best_values = values;
    if (r.verdict == check::Verdict::Pass) break;
  } while (std::next_permutation(values.begin(), values.end()));
  if (best_values.empty() || best_values == original) return false;
  for (size_t i = 0; i < kinds.size(); ++i) {
    result.spec["lights"][kinds[i]]["selector"]["value"] = best_values[i];
    result.guesses.push_back({"lights." + kinds[i] + ": its selector value is " +
                                  std::to_string(best_values[i]) +
                                  ": with these values the most terms pass (checked)",
                              {}});
  }
  return true;
}

// When the solution fails under the drafted conventions, the evidence decides: each other value of
// one or two settleable conventions is tried (at quick quality), and the first the solution passes
// under is kept, each change printed as a guess with its reason. False when none passes: the draft
// stays as it was.
bool settle_conventions(draft::DraftResult& result, const SourceFile& vs, const SourceFile& fs,
                        gl::BackendKind kind) {
  const auto& keys = settleable();
  const auto original = result.spec["conventions"];
  auto passes = [&](const nlohmann::ordered_json& conventions) {
    auto trial = result.spec;
    trial["conventions"] = conventions;
    auto loaded = spec::parse_spec("<draft>", draft::format_spec(trial));
    if (!loaded) return false;
    return check::run_check(*loaded, vs, fs, check_options(kind, check::Quality::Quick)).verdict ==
           check::Verdict::Pass;
  };
  // Every convention changed to another of its values, alone, then in pairs.
  std::vector<nlohmann::ordered_json> trials;
  auto others = [&](const nlohmann::ordered_json& c, size_t k) {
    std::vector<nlohmann::ordered_json> out;
    if (!c.contains(keys[k].first)) return out;
    for (const auto& v : keys[k].second)
      if (c[keys[k].first] != v) {
        auto t = c;
        t[keys[k].first] = v;
        out.push_back(t);
      }
    return out;
  };
  for (size_t a = 0; a < keys.size(); ++a)
    for (const auto& t : others(original, a)) trials.push_back(t);
  for (size_t a = 0; a < keys.size(); ++a)
    for (const auto& ta : others(original, a))
      for (size_t b = a + 1; b < keys.size(); ++b)
        for (const auto& t : others(ta, b)) trials.push_back(t);
  for (const auto& t : trials) {
    if (!passes(t)) continue;
    for (const auto& [key, values] : keys)
      if (t.contains(key) && t[key] != original[key])
        result.guesses.push_back({"conventions." + key + " = " + t[key].dump() + ", not " +
                                      original[key].dump() +
                                      ": the solution fails under the text's reading and passes "
                                      "under this one (checked)",
                                  {}});
    result.spec["conventions"] = t;
    return true;
  }
  return false;
}

}  // namespace

void settle_draft(gl::BackendKind kind, const frontend::Reflection& reflection,
                  const SourceFile& vs, const SourceFile& fs, draft::DraftResult& result) {
  auto first = spec::parse_spec("<draft>", draft::format_spec(result.spec));
  if (!first) return;
  const auto checked = check::run_check(*first, vs, fs, check_options(kind, check::Quality::Quick));
  if (checked.verdict != check::Verdict::Fail) return;
  settle_set(result, reflection, checked, vs, fs, kind);
  settle_selectors(result, vs, fs, kind);
  auto now = spec::parse_spec("<draft>", draft::format_spec(result.spec));
  if (now && check::run_check(*now, vs, fs, check_options(kind, check::Quality::Quick)).verdict ==
                 check::Verdict::Fail)
    settle_conventions(result, vs, fs, kind);
}

}  // namespace fiatlux::cli
