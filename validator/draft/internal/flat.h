// Flat interfaces for the draft (flat.cc): the material and lights as plain top-level uniforms,
// gathered into groups of their own (DraftState::flat_groups) with an empty instance name, which
// write_spec then writes as a flat material or light (a light's arrays as a flat light array).
#pragma once

#include "draft/internal/spec_writer.h"

namespace fiatlux::draft::detail {

// The material as plain uniforms (`ka`, `kd`, `materialShininess`, ...) when no struct is one:
// true when enough of its quantities are named so.
bool map_flat_material(DraftState& d);
// Each light prefix's plain uniforms (`lightPos`, `lightColor`; `pointLightPositions[4]`, ...) as
// one light, its kind told by the prefix or its members; added to d.lights.
void map_flat_lights(DraftState& d);

}  // namespace fiatlux::draft::detail
