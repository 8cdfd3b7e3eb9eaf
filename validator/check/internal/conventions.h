// The spec's conventions (spec/spec.h, what the host sends) as the reference model's (model/
// scene.h, what the formula computes). available_lights() (check.h) carries them to the probes,
// whose scenes carry them to the model and the tolerance.
#pragma once

#include "model/scene.h"
#include "spec/spec.h"

namespace fiatlux::check {

// One set of conventions for every light.
model::Conventions model_conventions(const spec::Conventions& conventions);
// The spec's, each positional light's law from its own conventions (Spec::conventions_for); a
// kind the spec lacks takes the other's law, so that "some light's law" means a light it has.
model::Conventions model_conventions(const spec::Spec& spec);

}  // namespace fiatlux::check
