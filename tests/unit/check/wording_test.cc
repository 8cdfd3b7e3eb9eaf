// Every sentence fiatlux says about the model is true under the spec it checked: each term's
// description, each mistake's explanation and hint, each substitution rule's sentence and hint and
// the fitted quantities' sentences, rendered (check/wording.h) under every convention option and
// every bundled and test spec (specs/*.json, tests/**/spec.json, found by glob), and checked
// against that spec: the law, exponent, units, specular model and ambient handling a sentence
// states are the spec's; every uniform it quotes (backticked, dotted, or a name some spec binds)
// is one this spec binds; no sentence names a light or an option the spec does not have. The
// checker is shown to catch the sentences fiatlux used to print.
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "check/internal/conventions.h"
#include "check/internal/mistakes.h"
#include "check/internal/substitutions.h"
#include "check/internal/wording.h"
#include "model/reference.h"
#include "spec/spec.h"

namespace fiatlux::check {
namespace {

namespace fs = std::filesystem;
using model::AttenuationLaw;
using spec::CutoffUnits;
using spec::LightKind;

std::vector<std::string> spec_files() {
  std::vector<std::string> out;
  const fs::path src = FIATLUX_SOURCE_DIR;
  for (const auto& e : fs::directory_iterator(src / "specs"))
    if (e.path().extension() == ".json") out.push_back(e.path().string());
  for (const auto& e : fs::recursive_directory_iterator(src / "tests"))
    if (e.is_regular_file() && e.path().filename() == "spec.json") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

// Every name any of the specs binds that reads as an identifier (camelCase, digits, '_', '.'),
// so that a sentence quoting one this spec lacks is caught even unquoted.
const std::set<std::string>& corpus_names() {
  static const std::set<std::string> names = [] {
    std::set<std::string> all;
    for (const auto& f : spec_files())
      if (auto s = spec::load_spec(f))
        for (const auto& n : bound_names(*s)) all.insert(n);
    return all;
  }();
  return names;
}

bool ident_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '[' || c == ']';
}

bool identifier_like(const std::string& t) {
  if (t.empty() || std::isdigit(static_cast<unsigned char>(t[0]))) return false;
  for (size_t i = 1; i < t.size(); ++i)
    if (std::isupper(static_cast<unsigned char>(t[i])) || t[i] == '.' || t[i] == '[') return true;
  return false;
}

// The tokens of a sentence made of identifier characters and dots ("spotLight.cutOff",
// "pointLights[i].position", "n.l"), without a trailing full stop.
std::vector<std::string> dotted_tokens(const std::string& s) {
  std::vector<std::string> out;
  size_t i = 0;
  while (i < s.size()) {
    if (!ident_char(s[i])) {
      ++i;
      continue;
    }
    size_t j = i;
    while (j < s.size() &&
           (ident_char(s[j]) || (s[j] == '.' && j + 1 < s.size() && ident_char(s[j + 1]))))
      ++j;
    out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

std::string normalised(std::string s) {
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"·", " "}, {"²", "^2"}, {"≤", "<="}, {"≥", ">="}})
    for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at))
      s.replace(at, from.size(), to);
  return s;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// What a sentence says about the model that the spec contradicts, one line per finding.
enum class Kind { Description, Mistake };

std::set<std::string> names_of(const spec::Spec& spec) {
  const auto bound = bound_names(spec);
  return {bound.begin(), bound.end()};
}

void check_names(const std::string& s, const std::set<std::string>& mine,
                 std::vector<std::string>& out) {
  for (size_t at = s.find('`'); at != std::string::npos; at = s.find('`', at + 1)) {
    const size_t end = s.find('`', at + 1);
    if (end == std::string::npos) break;
    const std::string q = s.substr(at + 1, end - at - 1);
    if (!mine.count(q)) out.push_back("quotes `" + q + "`, which the spec does not bind");
    at = end;
  }
  for (const auto& t : dotted_tokens(s)) {
    const auto dot = t.find('.');
    const bool math = dot != std::string::npos && dot <= 1 && t.size() - dot - 1 <= 1;
    if (mine.count(t) || math || std::isdigit(static_cast<unsigned char>(t[0]))) continue;
    if (dot != std::string::npos || (identifier_like(t) && corpus_names().count(t)))
      out.push_back("names " + t + ", which the spec does not bind");
  }
}

// Whether the spec's light of the kind falls off (its own law, else the spec's, is not "none").
bool attenuates(const spec::Spec& spec, LightKind k) {
  return spec.light(k) && spec.conventions_for(k).attenuation_law != AttenuationLaw::kNone;
}

// The law the sentences about attenuation state: the point light's (the attenuation probes'),
// the spot's when the point light has none.
AttenuationLaw stated_law(const spec::Spec& spec) {
  if (!attenuates(spec, LightKind::Point) && attenuates(spec, LightKind::Spot))
    return spec.conventions_for(LightKind::Spot).attenuation_law;
  return spec.conventions_for(LightKind::Point).attenuation_law;
}

void check_law(const std::string& s, const spec::Spec& spec, Kind kind,
               std::vector<std::string>& out) {
  const auto law = stated_law(spec);
  const std::string mine = law_formula(law);
  for (const std::string f :
       {"1/(c d^2)", "1/(c d)", "1/(k_c + k_l d + k_q d^2)", "1/(k_c + k_l d + k_q d)"})
    for (size_t at = s.find(f); at != std::string::npos; at = s.find(f, at + 1)) {
      // Only the student's own falloff ("your light falls off as 1/(c d)") may be another law.
      const bool theirs =
          kind == Kind::Mistake && at >= 13 && s.substr(at - 13, 13) == "falls off as ";
      const bool same = s.compare(at, mine.size(), mine) == 0 &&
                        (at + mine.size() == s.size() || s[at + mine.size()] != '^');
      if (!same && !theirs) out.push_back("states the law " + f + " where the spec's is " + mine);
    }
  for (size_t at = s.find("the model says d^"); at != std::string::npos;
       at = s.find("the model says d^", at + 1)) {
    const std::string said = s.substr(at + 17, 2);
    if (law_exponent(law) == 0 || said != std::to_string(law_exponent(law)))
      out.push_back("says the model falls off as d^" + said + " where its law is " + mine);
  }
}

void check_cone(const std::string& s, const spec::Spec& spec, Kind kind,
                std::vector<std::string>& out) {
  const auto& c = spec.conventions;
  const std::string units[] = {"in radians", "in degrees", "as cosines", "as a cosine",
                               "already a cosine"};
  const int mine = c.cutoff_units == CutoffUnits::kRadians   ? 0
                   : c.cutoff_units == CutoffUnits::kDegrees ? 1
                                                             : 2;
  for (size_t at = s.find("cutoff"); at != std::string::npos; at = s.find("cutoff", at + 1))
    for (int u = 0; u < 5; ++u) {
      const size_t w = s.find(units[u], at);
      const bool near = w != std::string::npos && w - at < 28;
      // "compares an angle in radians with the cutoff in degrees": the angle is the student's.
      if (near && (u < 2 ? u : 2) != mine)
        out.push_back("says the cutoff is given " + units[u] + " where the spec gives it " +
                      units[mine == 2 ? 2 : mine]);
    }
  if (c.smooth_cone && contains(s, "the probe's cutoff is"))
    out.push_back("calls the cutoff the cone's edge; a smooth cone ends at its outer cutoff");
  if (!c.smooth_cone && (contains(s, "smooth") || contains(s, "outer")))
    out.push_back("speaks of a smooth cone; the spec's cone is hard");
  if (kind == Kind::Description && c.smooth_cone && contains(s, "in the cone when"))
    out.push_back("describes a hard cone; the spec's is smooth");
}

void check_ambient(const std::string& s, const spec::Spec& spec, std::vector<std::string>& out) {
  const auto& c = spec.conventions;
  // Each light that falls off attenuates its ambient by its own conventions.
  int falling = 0, attenuated = 0;
  for (auto k : {LightKind::Point, LightKind::Spot}) {
    if (!attenuates(spec, k)) continue;
    ++falling;
    attenuated += spec.conventions_for(k).ambient_attenuated;
  }
  const bool all = falling > 0 && attenuated == falling, none = attenuated == 0;
  if (all && (contains(s, "not attenuated") || contains(s, "unattenuated")))
    out.push_back("says the ambient is not attenuated; the spec attenuates it");
  if (none && contains(s, "ambient") && contains(s, "attenuated like"))
    out.push_back("says the ambient is attenuated; the spec does not attenuate it");
  if (!all && !none && contains(s, "attenuated like") && !contains(s, "point light's") &&
      !contains(s, "spot light's"))
    out.push_back("says every ambient is attenuated; only one light's is");
  if (c.ambient_cut_by_cone && contains(s, "not cut by the spot cone"))
    out.push_back("says the ambient is not cut by the cone; the spec cuts it");
  for (size_t at = s.find("cut by the spot cone"); at != std::string::npos;
       at = s.find("cut by the spot cone", at + 1))
    if (!c.ambient_cut_by_cone && (at < 4 || s.substr(at - 4, 4) != "not "))
      out.push_back("says the ambient is cut by the cone; the spec does not cut it");
  if (c.global_ambient &&
      (contains(s, "every light that is on") || contains(s, "from every light")))
    out.push_back("gives every light an ambient; the spec has one global ambient");
}

void check_options(const std::string& s, const spec::Spec& spec, const std::string& term, Kind kind,
                   std::vector<std::string>& out) {
  const auto& c = spec.conventions;
  const bool spot = spec.light(LightKind::Spot), point = spec.light(LightKind::Point);
  if (!spot && term != "spot" && contains(s, "spot"))
    out.push_back("speaks of a spot light; the spec has none");
  if (!spot && !point && term != "attenuation" && contains(s, "attenuat"))
    out.push_back("speaks of attenuation; the spec has no point or spot light");
  else if (!attenuates(spec, LightKind::Point) && !attenuates(spec, LightKind::Spot) &&
           term != "attenuation" && contains(s, "attenuated"))
    out.push_back("speaks of attenuation; no light of the spec falls off");
  if (term == "spot" && spot && !attenuates(spec, LightKind::Spot) && contains(s, "attenuated"))
    out.push_back("says the spot light is attenuated; its law is none");
  if (kind == Kind::Description && !spec.light(LightKind::Directional) &&
      contains(s, "directional light"))
    out.push_back("speaks of a directional light; the spec has none");
  if (contains(s, "the model asks for Phong") && c.blinn_phong)
    out.push_back("says the model is Phong's; the spec's is Blinn-Phong");
  if (contains(s, "the model asks for Blinn") && !c.blinn_phong)
    out.push_back("says the model is Blinn-Phong; the spec's is Phong");
  if (kind == Kind::Description && term == "specular" &&
      contains(s, c.blinn_phong ? "reflect(" : "normalize(l + v)"))
    out.push_back("describes the other specular model");
  bool counted = false;
  for (const auto& l : spec.lights) counted = counted || l.uniform.count.has_value();
  if (!counted && contains(s, "count uniform"))
    out.push_back("speaks of a count uniform; the spec binds none");
}

// `names`: the spec's bound_names, when the caller has them.
std::vector<std::string> contradictions(const std::string& raw, const spec::Spec& spec,
                                        const std::string& term, Kind kind,
                                        const std::set<std::string>* names = nullptr) {
  const std::string s = normalised(raw);
  std::vector<std::string> out;
  check_names(s, names ? *names : names_of(spec), out);
  check_law(s, spec, kind, out);
  check_cone(s, spec, kind, out);
  check_ambient(s, spec, out);
  check_options(s, spec, term, kind, out);
  if (contains(s, "{")) {
    const auto open = s.find('{');
    if (s.find_first_of(" }", open + 1) != std::string::npos &&
        s[s.find_first_of(" }", open + 1)] == '}')
      out.push_back("keeps a template's placeholder");
  }
  return out;
}

// Every convention the model knows, over one spec's interface.
std::vector<spec::Conventions> every_convention(const spec::Conventions& base) {
  std::vector<spec::Conventions> out;
  for (auto law : {AttenuationLaw::kInverseCD2, AttenuationLaw::kInverseCD,
                   AttenuationLaw::kQuadratic, AttenuationLaw::kNone})
    for (bool blinn : {false, true})
      for (bool smooth : {false, true})
        for (auto units : {CutoffUnits::kRadians, CutoffUnits::kDegrees, CutoffUnits::kCosine})
          for (int ambient = 0; ambient < 5; ++ambient)
            for (bool toward : {true, false}) {
              spec::Conventions c = base;
              c.set_attenuation(law);
              c.blinn_phong = blinn;
              c.smooth_cone = smooth;
              c.cutoff_units = units;
              c.ambient_attenuated = ambient == 1 || ambient == 3;
              c.ambient_cut_by_cone = ambient == 2 || ambient == 3;
              c.global_ambient = ambient == 4;
              c.dir_light_dir_toward_scene = toward;
              out.push_back(c);
            }
  return out;
}

// Per-light laws laid over a spec's conventions: each light's own law and ambient handling
// (unset: the light keeps what the spec gives it).
struct LightLaws {
  std::optional<std::pair<AttenuationLaw, bool>> point, spot;
  std::string words() const {
    std::string w;
    for (auto [name, l] : {std::pair{"point", point}, std::pair{"spot", spot}})
      if (l)
        w += std::string(", ") + name + " " + spec::attenuation_law_name(l->first) +
             (l->second ? " with ambient" : "");
    return w;
  }
};

// The spec under spec-wide `c`: a light with its own conventions keeps the keys it overrides
// (as the loader merges them), then `laws` sets a light's own law.
spec::Spec under(const spec::Spec& loaded, const spec::Conventions& c, const LightLaws& laws) {
  spec::Spec s = loaded;
  s.conventions = c;
  for (auto& l : s.lights) {
    const auto& own = l.kind == LightKind::Point ? laws.point : laws.spot;
    if (!l.conventions && !own) continue;
    spec::Conventions merged = c;
    if (l.conventions) {
      for (const auto& key : l.own_conventions) {
        if (key == "attenuation") merged.set_attenuation(l.conventions->attenuation_law);
        if (key == "ambient_attenuated")
          merged.ambient_attenuated = l.conventions->ambient_attenuated;
      }
    }
    if (own) {
      merged.set_attenuation(own->first);
      merged.ambient_attenuated = own->second;
    }
    l.conventions = merged;
  }
  return s;
}

// Every convention, then, for a spec with a point and a spot light, every pair of different laws
// for the two (their ambient attenuated or not, each), under each cone.
std::vector<std::pair<spec::Conventions, LightLaws>> with_laws_per_light(const spec::Spec& s) {
  std::vector<std::pair<spec::Conventions, LightLaws>> out;
  for (const auto& c : every_convention(s.conventions)) out.push_back({c, {}});
  if (!s.light(LightKind::Point) || !s.light(LightKind::Spot)) return out;
  const AttenuationLaw laws[] = {AttenuationLaw::kInverseCD2, AttenuationLaw::kInverseCD,
                                 AttenuationLaw::kQuadratic, AttenuationLaw::kNone};
  for (auto p : laws)
    for (auto q : laws)
      for (int ambient = 0; ambient < 4; ++ambient)
        for (bool smooth : {false, true}) {
          if (p == q && ambient != 1 && ambient != 2)
            continue;  // the same law: only mixed ambients
          spec::Conventions c = s.conventions;
          c.smooth_cone = smooth;
          c.global_ambient = false;
          out.push_back({c, LightLaws{{{p, (ambient & 1) != 0}}, {{q, (ambient & 2) != 0}}}});
        }
  return out;
}

bool rule_applies(const SubstitutionRule& r, const model::Conventions& c) {
  for (auto d : r.variant.deviations())
    if (!model::deviation_applies(d, c)) return false;
  return true;
}

// Every sentence the spec can make fiatlux say, with the term it is about.
std::vector<std::tuple<std::string, std::string, Kind>> sentences(const spec::Spec& spec) {
  std::vector<std::tuple<std::string, std::string, Kind>> out;
  for (const auto& id : spec::scored_term_ids())
    out.emplace_back(term_description(id, spec), id, Kind::Description);
  const auto conv = model_conventions(spec);
  for (const auto& e : mistake_catalogue()) {
    if (!mistake_applies(e, conv)) continue;
    out.emplace_back(mistake_explanation(e, spec), e.term, Kind::Mistake);
    out.emplace_back(mistake_hint(e, spec), e.term, Kind::Mistake);
  }
  for (const auto& r : substitution_rules()) {
    if (!rule_applies(r, conv)) continue;
    // The fitted numbers are put in before the spec's words (substitutions.cc).
    std::string sentence = r.sentence;
    for (const auto& [k, v] : std::vector<std::pair<std::string, std::string>>{
             {"{k-1}", "1"}, {"{k}", "2"}, {"{n}", "3"}})
      for (size_t at = sentence.find(k); at != std::string::npos; at = sentence.find(k))
        sentence.replace(at, k.size(), v);
    out.emplace_back(expand(sentence, spec), r.term, Kind::Mistake);
    out.emplace_back(expand(r.hint, spec), r.term, Kind::Mistake);
  }
  out.emplace_back(falloff_sentence(-1.0, -1.4, spec), "attenuation", Kind::Mistake);
  out.emplace_back(cone_edge_sentence(0.9, 0.5, 0.6, spec), "spot", Kind::Mistake);
  out.emplace_back(cone_edge_sentence(std::acos(0.5), 0.5, 0.6, spec), "spot", Kind::Mistake);
  return out;
}

TEST(Wording, EverySentenceIsTrueUnderEverySpecAndConvention) {
  const auto files = spec_files();
  ASSERT_GE(files.size(), 10u) << "the glob found too few specs";
  int checked = 0, failures = 0;
  for (const auto& file : files) {
    auto loaded = spec::load_spec(file);
    ASSERT_TRUE(loaded) << file << ": " << loaded.error().message;
    for (const auto& [conventions, laws] : with_laws_per_light(*loaded)) {
      const spec::Spec s = under(*loaded, conventions, laws);
      const auto names = names_of(s);
      for (const auto& [text, term, kind] : sentences(s)) {
        ++checked;
        for (const auto& why : contradictions(text, s, term, kind, &names))
          if (++failures <= 20)
            ADD_FAILURE() << file << " (" << spec::attenuation_law_name(conventions.attenuation_law)
                          << (conventions.blinn_phong ? ", blinn" : ", phong")
                          << (conventions.smooth_cone ? ", smooth " : ", hard ")
                          << spec::cutoff_units_name(conventions.cutoff_units)
                          << (conventions.ambient_attenuated ? ", ambient attenuated" : "")
                          << (conventions.ambient_cut_by_cone ? ", ambient in cone" : "")
                          << (conventions.global_ambient ? ", global ambient" : "") << laws.words()
                          << "): \"" << text << "\" " << why;
      }
    }
  }
  EXPECT_EQ(failures, 0);
  EXPECT_GT(checked, 100000);
}

spec::Spec default_spec() {
  auto s = spec::load_spec(std::string(FIATLUX_SOURCE_DIR) + "/specs/cse167.json");
  EXPECT_TRUE(s);
  return *s;
}

// The sentences fiatlux printed before its words came from the spec: the checker finds each.
TEST(Wording, TheCheckerCatchesTheOldSentences) {
  spec::Spec s = default_spec();
  s.conventions.ambient_attenuated = true;
  EXPECT_FALSE(
      contradictions("k_a·L_a from every light, not attenuated and not cut by the spot cone", s,
                     "ambient", Kind::Description)
          .empty());
  s = default_spec();
  s.conventions.set_attenuation(AttenuationLaw::kInverseCD);
  EXPECT_FALSE(contradictions("your light falls off as 1/(c d^2), the model's as 1/(c d^2)", s,
                              "attenuation", Kind::Mistake)
                   .empty());
  EXPECT_FALSE(contradictions("; your light falls off as d^-1.00, the model says d^-2", s,
                              "attenuation", Kind::Mistake)
                   .empty());
  EXPECT_FALSE(contradictions("1/(c·d²) on a point light's diffuse and specular", s, "attenuation",
                              Kind::Description)
                   .empty());
  s = default_spec();
  s.conventions.smooth_cone = true;
  EXPECT_FALSE(contradictions("; your cone ends at about 0.6 rad, the probe's cutoff is 0.5 rad", s,
                              "spot", Kind::Mistake)
                   .empty());
  s = default_spec();
  s.conventions.cutoff_units = CutoffUnits::kDegrees;
  EXPECT_FALSE(contradictions("in the cone when acos(ŝ·(-l)) ≤ cutoff, the cutoff given in radians",
                              s, "spot", Kind::Description)
                   .empty());
  auto flat =
      spec::load_spec(std::string(FIATLUX_SOURCE_DIR) + "/tests/conventions/flat/spec.json");
  ASSERT_TRUE(flat);
  EXPECT_FALSE(contradictions("dirLight.dir is the direction the light travels", *flat, "diffuse",
                              Kind::Mistake)
                   .empty());
  EXPECT_FALSE(
      contradictions("divide by `pointLight.attenuation`", *flat, "attenuation", Kind::Mistake)
          .empty());
}

// The words follow the spec: its names, its constants, its law.
// Under laws per light the checker holds each sentence to the light it is about: the spec-wide
// law is not the point light's, the spot's "none" has no attenuation, and an ambient attenuated
// for one light only must say which.
TEST(Wording, TheCheckerFollowsEachLightsLaw) {
  auto s = spec::load_spec(std::string(FIATLUX_SOURCE_DIR) +
                           "/tests/conventions/laws_per_light/spec.json");
  ASSERT_TRUE(s) << s.error().format();
  EXPECT_FALSE(contradictions("1/(c·d²) on a point light's diffuse and specular", *s, "attenuation",
                              Kind::Description)
                   .empty());
  EXPECT_TRUE(
      contradictions(term_description("attenuation", *s), *s, "attenuation", Kind::Description)
          .empty())
      << term_description("attenuation", *s);
  EXPECT_NE(term_description("attenuation", *s).find("1/(k_c + k_l·d + k_q·d²)"),
            std::string::npos);
  EXPECT_FALSE(contradictions("add the light's diffuse + specular, attenuated, to the result", *s,
                              "spot", Kind::Mistake)
                   .empty());
  spec::Spec mixed = *s;
  mixed.lights[2].conventions->set_attenuation(AttenuationLaw::kInverseCD);  // the spot falls off
  EXPECT_FALSE(contradictions("add material.ambient * light.ambient for every light that is on, "
                              "attenuated like its diffuse and specular",
                              mixed, "ambient", Kind::Mistake)
                   .empty());
  const std::string said = term_description("ambient", mixed);
  EXPECT_TRUE(contradictions(said, mixed, "ambient", Kind::Description).empty()) << said;
  EXPECT_NE(said.find("the point light's attenuated"), std::string::npos) << said;
  // The spec-wide law of a spec whose lights both have none: nothing is said to fall off.
  spec::Spec none = *s;
  none.lights[1].conventions->set_attenuation(AttenuationLaw::kNone);
  EXPECT_NE(term_description("attenuation", none).find("no attenuation"), std::string::npos);
  EXPECT_FALSE(contradictions("your ambient term is attenuated too", none, "ambient", Kind::Mistake)
                   .empty());
}

TEST(Wording, SentencesQuoteTheSpecsNames) {
  auto lo = spec::load_spec(std::string(FIATLUX_SOURCE_DIR) + "/specs/learnopengl.json");
  ASSERT_TRUE(lo);
  const MistakeEntry* swapped = find_mistake("attenuation_terms_swapped");
  ASSERT_TRUE(swapped);
  EXPECT_EQ(mistake_hint(*swapped, *lo),
            "1.0 / (pointLights[i].constant + pointLights[i].linear * d + "
            "pointLights[i].quadratic * (d * d))");
  auto constants =
      spec::load_spec(std::string(FIATLUX_SOURCE_DIR) + "/tests/conventions/constants/spec.json");
  ASSERT_TRUE(constants);
  EXPECT_EQ(term_description("specular", *constants),
            "k_s·L_s·max(0, r·v)^α with r = reflect(-l, n), for the constant shininess 32");
  EXPECT_NE(term_description("attenuation", *constants).find("k_c = 1, k_l = 0, k_q = 0"),
            std::string::npos);
  spec::Spec s = default_spec();
  s.conventions.set_attenuation(AttenuationLaw::kInverseCD);
  EXPECT_EQ(falloff_sentence(-2.0, -1.0, s),
            "; your light falls off as d^-2.00, the model says d^-1");
}

}  // namespace
}  // namespace fiatlux::check
