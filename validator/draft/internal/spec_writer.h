// What draft_spec (draft.cc) has mapped, held in one place: the uniforms regrouped, the lights
// and material it chose, the conventions it settled on, and the notes it makes on the way.
// draft_spec owns it and fills it step by step; write_spec (spec_writer.cc) writes the spec from
// it in the bundled specs' order. Missing, unmapped and guessed items go to the result's lists.
#pragma once

#include <list>
#include <map>
#include <string>
#include <vector>

#include "draft/draft.h"
#include "draft/internal/reflected.h"

namespace fiatlux::draft::detail {

struct DraftState {
  DraftState(const frontend::Reflection& r, const DraftOptions& o, DraftResult& result)
      : reflection(r), options(o), out(result) {}
  DraftState(const DraftState&) = delete;  // the pointers below point into `groups`, `lights`
  DraftState& operator=(const DraftState&) = delete;

  const frontend::Reflection& reflection;
  const DraftOptions& options;
  DraftResult& out;

  std::vector<Group> groups;           // `used` is set on what the spec takes
  std::list<Group> flat_groups;        // flat.h: plain uniforms gathered as a material or a light
  std::vector<LightCandidate> lights;  // every struct taken for a light
  std::map<spec::LightKind, LightCandidate*> chosen;  // one per kind, into `lights`
  Group* material = nullptr;
  MemberMap material_map;
  std::map<const Group*, std::string> not_light_reason;  // why a struct is neither
  Group* global_ambient = nullptr;  // a top-level vec3 taken for "ambient": "global"
  nlohmann::ordered_json conv;      // the "conventions" block, in the bundled specs' key order
  spec::Conventions conventions;    // the same, as the spec loader would read it
  // A light whose drafted law differs from the spec-wide one: its own "conventions" object, and
  // the conventions it then follows (the spec loader's Light::conventions).
  std::map<spec::LightKind, nlohmann::ordered_json> light_conv;
  std::map<spec::LightKind, spec::Conventions> light_conventions;
  const spec::Conventions& conventions_for(spec::LightKind k) const {
    auto it = light_conventions.find(k);
    return it == light_conventions.end() ? conventions : it->second;
  }

  void guess(std::string message, Location where = {}) {
    out.guesses.push_back({std::move(message), where});
  }
  void unmapped(std::string message, Location where = {}) {
    out.unmapped.push_back({std::move(message), where});
  }
  void missing(std::string message, Location where = {}) {
    out.missing.push_back({std::move(message), where});
  }
};

// The spec JSON into d.out.spec; what it leaves out or lacks into d.out's lists.
void write_spec(DraftState& d);

// transforms_writer.cc: the products a course passes (and legacy GLSL's fixed-function matrices)
// first, then model, view, projection and the eye where no product stands in for them.
void write_transform_products(DraftState& d);
void write_transforms(DraftState& d);

// A word of `text`, not part of a longer name (`uses(text, "gl_Vertex")`).
bool uses(const std::string& text, const std::string& word);

}  // namespace fiatlux::draft::detail
