// Scenes: the stages of an assignment ("part 1: one directional light", "part 2: + a point
// light"). A scene names the lights (and optionally the terms) it uses; selecting one restricts
// the spec to exactly that, so lint requires only its uniforms and check runs only its probes.
#pragma once

#include <nlohmann/json.hpp>

#include "spec/spec.h"
#include "spec/internal/spec_reader.h"

namespace fiatlux::spec {

// Reads the top-level "scenes" object into spec.scenes.
Status load_scenes(const SpecReader& reader, const nlohmann::json& scenes, Spec& spec);

// The spec as the named scene sees it: only its lights (arrays cut to the scene's count), its
// terms, spec.scene set, and the names of the lights left out in spec.out_of_scene (so that a
// uniform belonging to a later stage is not reported as unknown). An unknown scene name is a
// usage error listing the scenes there are.
Expected<Spec> select_scene(const Spec& spec, const std::string& name);

}  // namespace fiatlux::spec
