// The reflected uniforms regrouped and matched to the model's semantics (reflected.h).
#include "draft/internal/reflected.h"

#include <algorithm>
#include <cctype>

#include "draft/draft.h"

namespace fiatlux::draft::detail {

using spec::GlslType;

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// 0 no match, 1 a weak match (a guess), 2 a listed synonym, 3 the semantic's own name.
int match_score(const std::string& name, const Synonyms& syn) {
  // A uniform block's member ("Camera.view") is matched by its member name.
  const size_t dot = name.rfind('.');
  const std::string n = normalize_name(dot == std::string::npos ? name : name.substr(dot + 1));
  for (size_t i = 0; i < syn.exact.size(); ++i)
    if (n == syn.exact[i]) return i == 0 ? 3 : 2;
  for (const auto& w : syn.weak)
    if (n == w) return 1;
  return 0;
}

// The semantics of struct members, by role, with their synonyms (normalized forms).
const std::map<std::string, Synonyms>& light_member_synonyms() {
  static const std::map<std::string, Synonyms> m = {
      {"on",
       {{"on", "enabled", "enable", "ison", "lighton", "active", "isenabled"},
        {"switch", "state"}}},
      {"position",
       {{"pos", "position", "lightpos", "lightposition", "location"},
        {"loc", "p", "origin", "center"}}},
      {"direction",
       {{"dir", "direction", "lightdir", "lightdirection", "spotdir", "spotdirection"},
        {"axis", "d", "to", "ray"}}},
      {"ambient",
       {{"ambient", "ka", "la", "amb", "ambientcolor", "ambientcolour", "ambientintensity"},
        {"a"}}},
      {"diffuse",
       {{"diffuse", "kd", "ld", "diff", "diffusecolor", "diffusecolour", "diffuseintensity"},
        {"color", "colour", "intensity"}}},
      {"specular",
       {{"specular", "ks", "ls", "spec", "specularcolor", "specularcolour", "specularintensity"},
        {}}},
      {"attenuation",
       {{"attenuation", "atten", "att", "attenuationconstant"}, {"c", "k", "falloffconstant"}}},
      {"constant",
       {{"constant", "kc", "constantattenuation", "attconstant", "attenuationconstant0", "const"},
        {"c0"}}},
      {"linear", {{"linear", "kl", "linearattenuation", "attlinear"}, {"c1"}}},
      {"quadratic", {{"quadratic", "kq", "quadraticattenuation", "attquadratic", "quad"}, {"c2"}}},
      {"cutoff",
       {{"cutoff", "coscutoff", "cutoffangle", "spotcutoff", "innercutoff", "cutoffcos",
         "cosinecutoff"},
        {"angle", "inner", "innerangle", "cone", "coneangle", "halfangle", "theta", "phi",
         "spotangle"}}},
      {"outer_cutoff",
       {{"outercutoff", "outercutoffcos", "cosoutercutoff", "outercutoffangle"},
        {"outer", "outerangle", "outercone", "outercos"}}},
      {"exponent",
       {{"exponent", "spotexponent", "spotexp", "exp", "falloff", "concentration"},
        {"focus", "power", "sharpness"}}},
  };
  return m;
}
const std::map<std::string, Synonyms>& material_member_synonyms() {
  static const std::map<std::string, Synonyms> m = {
      {"ambient",
       {{"ambient", "ka", "amb", "ambientcolor", "ambientcolour", "ambientreflectance"}, {}}},
      {"diffuse",
       {{"diffuse", "kd", "diff", "diffusecolor", "diffusecolour", "albedo", "diffusereflectance"},
        {"color", "colour", "basecolor"}}},
      {"specular",
       {{"specular", "ks", "spec", "specularcolor", "specularcolour", "specularreflectance"}, {}}},
      {"shininess",
       {{"shininess", "shine", "ns", "specularexponent", "specpower", "specularpower",
         "shininessexponent", "glossiness"},
        {"alpha", "exponent", "power", "exp", "gloss", "n", "s"}}},
  };
  return m;
}

const Synonyms kPositionAttr{{"position", "pos", "vertex", "vertexposition", "vpos", "vertpos",
                              "vertexpos", "objectposition", "modelposition", "p"},
                             {"point", "coord", "v"}};
const Synonyms kNormalAttr{
    {"normal", "norm", "vertexnormal", "vnormal", "vertnormal", "objectnormal", "n"}, {}};
const std::map<std::string, Synonyms>& transform_synonyms() {
  static const std::map<std::string, Synonyms> m = {
      {"model",
       {{"model", "modelworld", "objecttoworld", "modeltoworld", "modelmatrix"},
        {"m", "world", "object"}}},
      {"view", {{"view", "lookat", "worldtoview", "worldtocamera", "camera"}, {"v", "cam"}}},
      {"projection", {{"projection", "proj", "perspective", "persp", "projmatrix"}, {"p", "clip"}}},
      {"modelview", {{"modelview", "mv", "modelviewmatrix", "mvmatrix", "worldview"}, {}}},
      {"mvp",
       {{"mvp", "modelviewprojection", "pvm", "wvp", "worldviewprojection", "mvpmatrix"},
        {"transform", "matrix"}}},
      {"view_projection",
       {{"viewprojection", "viewproj", "vp", "projview", "projectionview", "pv", "camerapv"}, {}}},
      {"normal_matrix",
       {{"normal", "normalmatrix", "nm", "normaltransform", "modelnormal", "normalmodel",
         "normalworld", "normalmodelview", "normalmv", "mvnormal", "modelviewnormal", "n"},
        {"it", "invtranspose", "inversetranspose"}}},
      {"eye",
       {{"eye", "viewpos", "camerapos", "campos", "eyepos", "cameraposition", "viewposition",
         "eyeposition", "viewerpos", "viewer", "cameraeye", "eyepoint", "wseye", "eyeworld"},
        {"camera", "cam", "e", "vieworigin"}}},
  };
  return m;
}
const Synonyms kGlobalAmbient{
    {"ambient", "globalambient", "ambientlight", "ambientcolor", "ambientcolour", "sceneambient",
     "lightambient", "la", "ambientintensity", "worldambient"},
    {"ia", "amb"}};

spec::GlslType to_model_type(const frontend::TypeInfo& t, bool* ok) {
  *ok = t.array_size == 0;
  if (auto g = spec::parse_glsl_type(t.name)) return *g;
  *ok = false;
  return spec::GlslType::Float;
}

std::vector<Group> group_uniforms(const frontend::Reflection& r) {
  std::vector<Group> groups;
  std::map<std::string, size_t> index;
  for (const auto& u : r.uniforms) {
    size_t cut = u.name.find_first_of(".[");
    // A uniform block's member ("Camera.view") is a plain uniform of that name.
    if (cut != std::string::npos &&
        std::find(r.uniform_blocks.begin(), r.uniform_blocks.end(), u.name.substr(0, cut)) !=
            r.uniform_blocks.end() &&
        u.name.find_first_of(".[", cut + 1) == std::string::npos)
      cut = std::string::npos;
    const std::string top = u.name.substr(0, cut);
    auto it = index.find(top);
    if (it == index.end()) {
      it = index.emplace(top, groups.size()).first;
      Group g;
      g.name = top;
      g.where = u.instance_where.known() ? u.instance_where : u.where;
      groups.push_back(g);
    }
    Group& g = groups[it->second];
    if (cut == std::string::npos) {
      g.type = u.type;
      continue;
    }
    g.is_struct = true;
    std::string rest = u.name.substr(cut);
    if (rest[0] == '[') {
      const size_t close = rest.find(']');
      const int element = std::atoi(rest.substr(1, close - 1).c_str());
      g.array_size = std::max(g.array_size, element + 1);
      rest = rest.substr(close + 1);
      if (element != 0) continue;  // the members are element 0's
    }
    if (rest.empty() || rest[0] != '.') continue;
    rest = rest.substr(1);
    Member m;
    m.nested = rest.find_first_of(".[") != std::string::npos;
    m.name = m.nested ? rest.substr(0, rest.find_first_of(".[")) : rest;
    m.type = u.type;
    m.where = u.where;
    bool seen = false;
    for (const auto& e : g.members) seen = seen || e.name == m.name;
    if (!seen) g.members.push_back(m);
    else if (m.nested)
      for (auto& e : g.members)
        if (e.name == m.name) e.nested = true;
  }
  return groups;
}

// "a float", "an int".
std::string type_str(const frontend::TypeInfo& t) {
  const std::string s = t.str();
  return (std::string("aeiou").find(s[0]) != std::string::npos ? "an " : "a ") + s;
}

// Which member of a struct stands for which semantic, among `semantics` (with their types).

MemberMap map_members(const Group& g, const std::map<std::string, Synonyms>& table,
                      const std::map<std::string, GlslType>& types, bool material) {
  MemberMap out;
  for (const auto& m : g.members) {
    if (m.nested) continue;
    std::string best;
    int best_score = 0;
    for (const auto& [semantic, syn] : table) {
      if (!types.count(semantic)) continue;
      const int s = match_score(m.name, syn);
      if (s > best_score) best_score = s, best = semantic;
    }
    if (best_score == 0) continue;
    bool ok = false;
    const GlslType t = to_model_type(m.type, &ok);
    if (best == "attenuation" && ok && t == GlslType::Vec3) {  // (k_c, k_l, k_q) in one vec3
      out.by_semantic["attenuation_vec3"] = &m;
      out.score["attenuation_vec3"] = best_score;
      continue;
    }
    const auto declarable = spec::declarable_types(best, types.at(best), material);
    if (!ok || std::find(declarable.begin(), declarable.end(), t) == declarable.end()) {
      out.mismatch[m.name] = "named like the " + best + " member, but the model needs a " +
                             spec::glsl_type_name(types.at(best)) + ", not " + type_str(m.type);
      continue;
    }
    auto have = out.score.find(best);
    if (have == out.score.end() || best_score > have->second) {
      out.by_semantic[best] = &m;
      out.score[best] = best_score;
    }
  }
  return out;
}

// Every member semantic a light of any kind may have, with the model's type.
const std::map<std::string, GlslType>& all_light_types() {
  static const std::map<std::string, GlslType> m = {
      {"on", GlslType::Bool},           {"position", GlslType::Vec3},
      {"direction", GlslType::Vec3},    {"ambient", GlslType::Vec3},
      {"diffuse", GlslType::Vec3},      {"specular", GlslType::Vec3},
      {"attenuation", GlslType::Float}, {"constant", GlslType::Float},
      {"linear", GlslType::Float},      {"quadratic", GlslType::Float},
      {"cutoff", GlslType::Float},      {"outer_cutoff", GlslType::Float},
      {"exponent", GlslType::Float}};
  return m;
}

std::map<std::string, GlslType> material_types() {
  std::map<std::string, GlslType> m;
  for (const auto& r : spec::required_material_members()) m[r.semantic] = r.type;
  return m;
}

nlohmann::ordered_json field_json(const std::string& name, const std::string& type) {
  nlohmann::ordered_json f;
  f["name"] = name;
  f["type"] = type;
  return f;
}

const char* kind_word(spec::LightKind k) {
  return k == spec::LightKind::Directional ? "dir" : k == spec::LightKind::Point ? "point" : "spot";
}

}  // namespace fiatlux::draft::detail
