// The draft's transforms (spec_writer.h): the model, view and projection matrices and the eye,
// the products a course passes instead (modelview, MVP, view-projection, a normal matrix), and
// legacy GLSL's fixed-function matrices.
#include <string>
#include <vector>

#include "draft/internal/spec_writer.h"

namespace fiatlux::draft::detail {

using nlohmann::ordered_json;

namespace {

// The uniform standing for transform `semantic` (of type `want`, or `alt`), the best named.
Group* pick_transform(DraftState& d, const char* semantic, const std::string& want,
                      const std::string& alt, int* score, std::vector<std::string>& also) {
  Group* best = nullptr;
  int best_score = 0;
  for (auto& g : d.groups) {
    if (g.is_struct || g.used) continue;
    const int sc = match_score(g.name, transform_synonyms().at(semantic));
    if (sc == 0) continue;
    if ((g.type.name != want && g.type.name != alt) || g.type.array_size != 0)
      continue;  // reported as unmapped
    if (sc > best_score) {
      if (best) also.push_back(best->name);
      best = &g, best_score = sc;
    } else {
      also.push_back(g.name);
    }
  }
  *score = best_score;
  return best;
}

// Legacy GLSL's fixed-function matrices, where the shaders read them: the modelview and the
// projection (gl_ModelViewProjectionMatrix and ftransform() follow from them), and the normal
// matrix of the modelview. The shaders then light in eye space.
void legacy_transforms(DraftState& d) {
  const std::string both = d.options.vertex_source + "\n" + d.options.fragment_source;
  auto& t = d.out.spec["transforms"];
  if (uses(both, "gl_ModelViewMatrix") || uses(both, "gl_ModelViewProjectionMatrix") ||
      uses(both, "ftransform")) {
    t["modelview"] = field_json("gl_ModelViewMatrix", "mat4");
    t["projection"] = field_json("gl_ProjectionMatrix", "mat4");
    d.guess(
        "transforms.modelview is the built-in gl_ModelViewMatrix, and the projection "
        "gl_ProjectionMatrix: the host loads them with glLoadMatrix");
  }
  if (uses(both, "gl_NormalMatrix"))
    t["view_normal_matrix"] = field_json("gl_NormalMatrix", "mat3");
}

// The products a course passes instead of (or beside) model, view and projection: modelview,
// mvp, view_projection and a normal matrix (of the modelview when the program has no model
// matrix, which then lights in view space: a guess, printed).
}  // namespace

void write_transform_products(DraftState& d) {
  std::vector<std::string> unused;
  int unused_score = 0;
  const bool has_model = pick_transform(d, "model", "mat4", "mat4", &unused_score, unused);
  d.out.spec["transforms"] = ordered_json::object();
  legacy_transforms(d);
  for (const char* semantic : {"modelview", "mvp", "view_projection", "normal_matrix"}) {
    const bool normal = std::string(semantic) == "normal_matrix";
    std::vector<std::string> also;
    int score = 0;
    Group* g = pick_transform(d, semantic, normal ? "mat3" : "mat4", "mat4", &score, also);
    if (!g) continue;
    g->used = true;
    std::string key = semantic;
    if (normal && !has_model) key = "view_normal_matrix";
    d.out.spec["transforms"][key] = field_json(g->name, g->type.name);
    if (score == 1 || normal)
      d.guess("transforms." + key + " is '" + g->name + "'" +
                  (normal ? " (the inverse transpose of the " +
                                std::string(key == "normal_matrix" ? "model" : "modelview") +
                                " matrix's upper 3x3)"
                          : " (a loose synonym)"),
              g->where);
  }
  auto& t = d.out.spec["transforms"];
  if (!has_model && t.contains("modelview") && d.conv.value("light_space", "") != "view") {
    d.conv["light_space"] = "view";
    d.conventions.lights_in_view_space = true;
    d.guess(
        "conventions.light_space = view: the program takes a modelview and no model matrix, so "
        "it lights in view space (lights given in view space)");
  }
}

namespace {

// Whether the program's products (written already) stand in for the missing `semantic` (model,
// view, projection): an mvp, or a modelview with a projection, reaches clip space without it.
bool products_cover(const DraftState& d, const std::string& semantic) {
  const auto& t = d.out.spec["transforms"];
  if (t.contains("mvp")) return true;
  if (t.contains("modelview") && semantic != "projection") return true;
  return t.contains("view_projection") && semantic != "model";
}

}  // namespace

// Transforms and the eye: top-level uniforms.
void write_transforms(DraftState& d) {
  for (const char* semantic : {"model", "view", "projection", "eye"}) {
    if (d.out.spec["transforms"].contains(semantic)) continue;  // a built-in (legacy_transforms)
    const bool eye = std::string(semantic) == "eye";
    const std::string want = eye ? "vec3" : "mat4";
    Group* best = nullptr;
    int best_score = 0;
    std::vector<std::string> also;
    for (auto& g : d.groups) {
      if (g.is_struct || g.used) continue;
      const int sc = match_score(g.name, transform_synonyms().at(semantic));
      if (sc == 0) continue;
      if ((g.type.name != want && !(eye && g.type.name == "vec4")) || g.type.array_size != 0)
        continue;  // reported below as unmapped
      if (sc > best_score) {
        if (best) also.push_back(best->name);
        best = &g, best_score = sc;
      } else {
        also.push_back(g.name);
      }
    }
    if (!best) {
      if (eye && d.conventions.lights_in_view_space) continue;
      if (eye && d.out.spec["transforms"].contains("view") && d.options.like.empty()) {
        // No camera position: the shaders light in view space, where the eye is the origin.
        d.conv["light_space"] = "view";
        d.conventions.lights_in_view_space = true;
        d.guess(
            "conventions.light_space = view: the program takes no camera position, so it lights "
            "in view space (lights given in view space)");
        continue;
      }
      if (!eye && products_cover(d, semantic)) continue;
      d.missing(std::string("transforms.") + semantic + ": no " + want +
                " uniform named like the " +
                (eye ? "camera position (eye, viewPos, cameraPos, camPos, eyePos, ...)"
                     : std::string(semantic) + " matrix (" + semantic + ", " +
                           std::string(1, static_cast<char>(std::toupper(semantic[0]))) + ", " +
                           semantic + "Matrix, u" + static_cast<char>(std::toupper(semantic[0])) +
                           (semantic + 1) + ", ...)"));
      continue;
    }
    best->used = true;
    if (best_score == 1)
      d.guess(std::string("transforms.") + semantic + " is '" + best->name + "' (a loose synonym)",
              best->where);
    for (const auto& a : also)
      d.guess(std::string("transforms.") + semantic + " is '" + best->name + "', not '" + a +
                  "' (both are named like it)",
              best->where);
    d.out.spec["transforms"][semantic] = field_json(best->name, best->type.name);
  }
}

}  // namespace fiatlux::draft::detail
