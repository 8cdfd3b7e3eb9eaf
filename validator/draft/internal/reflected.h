// The reflected uniforms gathered again by declaration (struct members, array elements) and their
// names matched to the model's semantics through synonym lists: what draft_spec (draft.cc) maps.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/location.h"
#include "frontend/frontend.h"
#include "spec/spec.h"

namespace fiatlux::draft::detail {

std::string lower(std::string s);
bool contains(const std::string& s, const std::string& part);

// A synonym list: exact forms (a sure mapping when the name is the semantic itself, a named
// synonym otherwise) and weak forms (single letters, loose words): always a guess.
struct Synonyms {
  std::vector<std::string> exact;
  std::vector<std::string> weak;
};

// 0 no match, 1 a weak match (a guess), 2 a listed synonym, 3 the semantic's own name.
int match_score(const std::string& name, const Synonyms& syn);

// The semantics of struct members, by role, with their synonyms (normalized forms).
const std::map<std::string, Synonyms>& light_member_synonyms();
const std::map<std::string, Synonyms>& material_member_synonyms();
const std::map<std::string, Synonyms>& transform_synonyms();
extern const Synonyms kPositionAttr;
extern const Synonyms kNormalAttr;
extern const Synonyms kGlobalAmbient;

spec::GlslType to_model_type(const frontend::TypeInfo& t, bool* ok);
std::string type_str(const frontend::TypeInfo& t);

struct Member {
  std::string name;  // as declared ("cutOff")
  frontend::TypeInfo type;
  Location where;
  bool nested = false;  // a member of a member ("atten.c"): nothing the model can name
};

// A declared uniform, its struct members and array elements gathered again.
struct Group {
  std::string name;
  bool is_struct = false;
  int array_size = 0;       // struct arrays: distinct elements seen
  frontend::TypeInfo type;  // plain uniforms
  std::vector<Member> members;
  Location where;
  bool used = false;
};
std::vector<Group> group_uniforms(const frontend::Reflection& r);

struct MemberMap {
  std::map<std::string, const Member*> by_semantic;
  std::map<std::string, int> score;
  std::map<std::string, std::string> mismatch;  // member name → why its type does not fit
};
// Each member of g to its best-matching semantic of `table` whose type fits.
// A member may have any type spec::declarable_types allows (a vec4 colour, an int shininess,
// in the material a sampler2D colour).
MemberMap map_members(const Group& g, const std::map<std::string, Synonyms>& table,
                      const std::map<std::string, spec::GlslType>& types, bool material = false);

// Every member semantic a light of any kind may have, with the model's type; the material's.
const std::map<std::string, spec::GlslType>& all_light_types();
std::map<std::string, spec::GlslType> material_types();

// A struct uniform taken for a light of `kind`.
struct LightCandidate {
  spec::LightKind kind;
  Group* group;
  MemberMap members;
  bool by_name_only = false;  // the kind read from the instance name, not the members
  // A struct of every kind: its int member saying which kind (spec::Selector), and this kind's
  // value of it; empty otherwise.
  std::string selector;
  int selector_value = 0;
};

// {"name": ..., "type": ...}, as the bundled specs write a field.
nlohmann::ordered_json field_json(const std::string& name, const std::string& type);
// The word an instance name of that kind contains ("dir", "point", "spot").
const char* kind_word(spec::LightKind k);

}  // namespace fiatlux::draft::detail
