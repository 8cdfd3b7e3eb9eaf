#include "spec/scenes.h"

#include <algorithm>

#include "common/strings.h"
#include "spec/internal/spec_sections.h"

namespace fiatlux::spec {

Status load_scenes(const SpecReader& r, const nlohmann::json& scenes, Spec& spec) {
  const std::string ptr = "/scenes";
  if (auto s = r.expect_object(scenes, ptr); !s) return s;
  for (auto it = scenes.begin(); it != scenes.end(); ++it) {
    if (SpecReader::is_note_key(it.key())) continue;
    const std::string sp = SpecReader::child(ptr, it.key());
    const auto& j = it.value();
    if (auto s = r.check_keys(j, sp, {"description", "lights", "terms", "set"}, {"lights"}); !s)
      return s;
    Scene scene;
    scene.name = it.key();
    scene.where = r.key_location(sp);
    if (j.contains("description")) {
      auto d = r.get_string(j, sp, "description");
      if (!d) return d.error();
      scene.description = *d;
    }
    const std::string lp = SpecReader::child(sp, "lights");
    const auto& lights = j.at("lights");
    if (auto s = r.check_keys(lights, lp, {"directional", "point", "spot"}, {}); !s) return s;
    if (lights.empty()) return r.error_at(lp, "a scene needs at least one light");
    for (auto kind : {LightKind::Directional, LightKind::Point, LightKind::Spot}) {
      const char* key = light_kind_name(kind);
      if (!lights.contains(key)) continue;
      const Light* light = spec.light(kind);
      if (!light) {
        return r.error_at(SpecReader::child(lp, key),
                          std::string("the scene uses a ") + key +
                              " light, but the spec's \"lights\" declares none",
                          std::string("declare \"") + key + "\" under \"lights\"");
      }
      const int max = light->uniform.array_size.value_or(1);
      auto n = r.get_int(lights, lp, key, 1, max);
      if (!n) return n.error();
      scene.lights.emplace_back(kind, *n);
    }
    if (j.contains("terms")) {
      const std::string tp = SpecReader::child(sp, "terms");
      const auto& terms = j.at("terms");
      if (!terms.is_array()) return r.error_at(tp, "\"terms\" must be an array of term ids");
      for (size_t i = 0; i < terms.size(); ++i) {
        const auto& ids = scored_term_ids();
        if (!terms[i].is_string() ||
            std::find(ids.begin(), ids.end(), terms[i].get<std::string>()) == ids.end()) {
          std::string list;
          for (const auto& id : ids) list += (list.empty() ? "" : ", ") + id;
          return r.error_at(tp + "/" + std::to_string(i), "unknown term " + terms[i].dump(),
                            "terms: " + list);
        }
        scene.terms.push_back(terms[i].get<std::string>());
      }
    }
    if (j.contains("set")) {
      if (auto s = load_set(r, j.at("set"), SpecReader::child(sp, "set"), scene.set); !s) return s;
    }
    spec.scenes.push_back(std::move(scene));
  }
  return ok_status();
}

Expected<Spec> select_scene(const Spec& spec, const std::string& name) {
  const Scene* scene = nullptr;
  for (const auto& s : spec.scenes)
    if (s.name == name) scene = &s;
  if (!scene) {
    std::vector<std::string> names;
    std::string list;
    for (const auto& s : spec.scenes) {
      names.push_back(s.name);
      list += (list.empty() ? "" : ", ") + s.name;
    }
    auto near = closest_names(name, names, 1);
    return make_error(ErrorKind::Usage,
                      "the spec " + spec.path + " has no scene '" + name + "'" +
                          (near.empty() ? "" : "; did you mean '" + near[0] + "'?"),
                      {}, list.empty() ? "this spec defines no scenes" : "its scenes: " + list);
  }
  Spec out = spec;
  out.scene = scene->name;
  out.scene_terms = scene->terms;
  out.lights.clear();
  for (const auto& f : scene->set) {  // the scene's values override the spec's
    auto same = [&](const FixedUniform& g) { return g.name == f.name; };
    out.set.erase(std::remove_if(out.set.begin(), out.set.end(), same), out.set.end());
    out.set.push_back(f);
  }
  for (const auto& light : spec.lights) {
    int count = 0;
    for (const auto& [kind, n] : scene->lights)
      if (kind == light.kind) count = n;
    if (count == 0) {
      if (!light.uniform.flat()) out.out_of_scene.push_back(light.uniform.name);
      for (const auto& m : light.uniform.members) {  // flat: top-level uniforms of their own
        if (m.is_constant()) continue;
        if (light.uniform.flat()) out.out_of_scene.push_back(m.name);
        if (!m.times.empty()) out.out_of_scene.push_back(m.times);
      }
      if (light.uniform.count) out.out_of_scene.push_back(light.uniform.count->name);
      continue;
    }
    Light l = light;
    if (l.uniform.array_size) l.uniform.active = count;
    out.lights.push_back(std::move(l));
  }
  return out;
}

}  // namespace fiatlux::spec
