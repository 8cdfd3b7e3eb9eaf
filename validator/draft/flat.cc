// Flat interfaces (draft.h): the material and the lights as plain top-level uniforms (`uniform
// vec3 kd; uniform vec3 lightPos;`, or parallel arrays `uniform vec3 lightPositions[4];`),
// gathered into groups of their own that the rest of the draft maps like structs.
#include <algorithm>
#include <optional>
#include <set>

#include "draft/internal/flat.h"

namespace fiatlux::draft::detail {
namespace {

// The words that open a flat light's uniform names, and the kind each says (none: the members
// decide).
struct Prefix {
  const char* word;
  std::optional<spec::LightKind> kind;
};
const std::vector<Prefix>& light_prefixes() {
  using K = spec::LightKind;
  static const std::vector<Prefix> p = {{"directionallight", K::Directional},
                                        {"dirlight", K::Directional},
                                        {"sunlight", K::Directional},
                                        {"sun", K::Directional},
                                        {"pointlight", K::Point},
                                        {"lamp", K::Point},
                                        {"spotlight", K::Spot},
                                        {"spot", K::Spot},
                                        {"light", std::nullopt}};
  return p;
}
const std::vector<std::string>& material_prefixes() {
  static const std::vector<std::string> p = {"material", "mtl", "mat", "object", "surface", ""};
  return p;
}

// `name` (normalized) split into a known prefix and the member word after it; the word also
// without a plural "s" ("positions").
bool split(const std::string& n, const std::string& prefix, std::string* rest) {
  if (n.size() <= prefix.size() || n.compare(0, prefix.size(), prefix) != 0) return false;
  *rest = n.substr(prefix.size());
  return true;
}
int best_match(const std::string& word, const std::map<std::string, Synonyms>& table,
               std::string* semantic) {
  int best = 0;
  for (const std::string& w :
       {word, word.size() > 1 && word.back() == 's' ? word.substr(0, word.size() - 1) : word}) {
    for (const auto& [sem, syn] : table) {
      const int sc = match_score(w, syn);
      if (sc > best) best = sc, *semantic = sem;
    }
  }
  return best;
}

// The member word of each flat uniform, singular where only the singular is a known name.
std::string member_word(const std::string& rest, const std::map<std::string, Synonyms>& table) {
  std::string semantic;
  if (best_match(rest, table, &semantic) > 0 && rest.size() > 1 && rest.back() == 's') {
    const std::string one = rest.substr(0, rest.size() - 1);
    std::string with_s;
    int plural = 0;
    for (const auto& [sem, syn] : table) plural = std::max(plural, match_score(rest, syn));
    if (plural == 0) return one;
  }
  return rest;
}

// map_members over the member words (the names without their prefix), its answers pointing into
// g's members, which keep the uniforms' own names.
MemberMap map_words(const Group& g, const std::vector<std::string>& words,
                    const std::map<std::string, Synonyms>& table,
                    const std::map<std::string, spec::GlslType>& types, bool material) {
  Group renamed = g;
  for (size_t i = 0; i < words.size(); ++i) renamed.members[i].name = words[i];
  const MemberMap m = map_members(renamed, table, types, material);
  MemberMap out;
  auto index = [&](const Member* p) { return static_cast<size_t>(p - renamed.members.data()); };
  for (const auto& [sem, p] : m.by_semantic) out.by_semantic[sem] = &g.members[index(p)];
  out.score = m.score;
  for (const auto& [word, why] : m.mismatch)
    for (size_t i = 0; i < words.size(); ++i)
      if (words[i] == word) out.mismatch[g.members[i].name] = why;
  return out;
}

Member as_member(const Group& g) {
  Member m;
  m.name = g.name;
  m.type = g.type;
  m.type.array_size = 0;  // a flat array's element: the group holds the size
  m.where = g.where;
  return m;
}

}  // namespace

bool map_flat_material(DraftState& d) {
  if (d.material) return false;
  Group flat;
  std::vector<Group*> taken;
  std::vector<std::string> words;
  std::set<std::string> semantics;
  for (auto& g : d.groups) {
    if (g.is_struct || g.used || g.type.array_size != 0) continue;
    const std::string n = normalize_name(g.name);
    for (const auto& p : material_prefixes()) {
      std::string rest, semantic;
      if (!split(p.empty() ? " " + n : n, p.empty() ? " " : p, &rest)) continue;
      // Without a prefix only the material's own short names (ka, kd, ks, shininess) count.
      const int sc = best_match(rest, material_member_synonyms(), &semantic);
      if (sc < (p.empty() ? 2 : 1) || semantics.count(semantic)) continue;
      semantics.insert(semantic);
      flat.members.push_back(as_member(g));
      words.push_back(rest);
      taken.push_back(&g);
      break;
    }
  }
  // A material needs its diffuse colour and its shininess, or three of its four quantities; or
  // it is one colour (`objectColor`), every term's, the shininess hard-coded.
  const bool enough =
      (semantics.count("diffuse") && semantics.count("shininess")) || semantics.size() >= 3;
  if (!enough) {
    flat = Group{};
    taken.clear();
    words.clear();
    for (auto& g : d.groups) {
      if (g.is_struct || g.used || g.type.array_size != 0 || g.type.name != "vec3") continue;
      const std::string n = normalize_name(g.name);
      for (const char* c : {"objectcolor", "objectcolour", "objcolor", "surfacecolor", "albedo",
                            "basecolor", "materialcolor", "modelcolor", "meshcolor"})
        if (n == c && taken.empty()) {
          flat.members.push_back(as_member(g));
          words.push_back("diffuse");
          taken.push_back(&g);
        }
    }
    if (taken.empty()) return false;
  }
  d.flat_groups.push_back(std::move(flat));
  Group& g = d.flat_groups.back();
  d.material = &g;
  d.material_map = map_words(g, words, material_member_synonyms(), material_types(), true);
  g.used = true;
  for (Group* t : taken) t->used = true;
  d.guess("material: flat, as plain uniforms (" + std::to_string(taken.size()) +
          " named like the material's quantities)");
  return true;
}

void map_flat_lights(DraftState& d) {
  // The plain uniforms under each light prefix, in the order met.
  std::map<std::string, std::vector<Group*>> by_prefix;
  std::map<std::string, std::vector<std::string>> words;
  std::vector<std::string> order;
  for (auto& g : d.groups) {
    if (g.is_struct || g.used) continue;
    const std::string n = normalize_name(g.name);
    for (const auto& p : light_prefixes()) {
      std::string rest, semantic;
      if (!split(n, p.word, &rest)) continue;
      if (best_match(rest, light_member_synonyms(), &semantic) == 0) continue;
      if (!by_prefix.count(p.word)) order.push_back(p.word);
      by_prefix[p.word].push_back(&g);
      words[p.word].push_back(member_word(rest, light_member_synonyms()));
      break;
    }
  }
  for (const auto& word : order) {
    auto& members = by_prefix[word];
    Group flat;
    int size = members.front()->type.array_size;
    for (Group* m : members) {
      if (m->type.array_size != size) size = -1;
      flat.members.push_back(as_member(*m));
    }
    if (size < 0) {
      d.unmapped("uniforms " + members.front()->name +
                     ", ... — a flat light's uniforms are arrays "
                     "of different sizes",
                 members.front()->where);
      continue;
    }
    flat.array_size = size;
    flat.where = members.front()->where;
    d.flat_groups.push_back(std::move(flat));
    Group& g = d.flat_groups.back();
    MemberMap lm = map_words(g, words[word], light_member_synonyms(), all_light_types(), false);
    std::optional<spec::LightKind> kind;
    for (const auto& p : light_prefixes())
      if (word == p.word) kind = p.kind;
    const bool cut = lm.by_semantic.count("cutoff") || lm.by_semantic.count("outer_cutoff");
    const bool pos = lm.by_semantic.count("position") > 0;
    const bool dir = lm.by_semantic.count("direction") > 0;
    if (!kind)
      kind = cut           ? spec::LightKind::Spot
             : pos && !dir ? std::optional(spec::LightKind::Point)
             : dir && !pos ? std::optional(spec::LightKind::Directional)
                           : std::nullopt;
    if (!kind) continue;
    for (Group* m : members) m->used = true;
    d.lights.push_back({*kind, &g, lm, false, {}, 0});
    d.guess(std::string("lights.") + spec::light_kind_name(*kind) + ": flat, the plain uniforms " +
                "named '" + word + "...'" +
                (size > 0 ? " (arrays of " + std::to_string(size) + ")" : ""),
            g.where);
  }
}

}  // namespace fiatlux::draft::detail
