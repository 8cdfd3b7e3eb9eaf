// The spec's conventions (spec/spec.h, what the host sends) as the reference model's (model/
// scene.h, what the formula computes). available_lights() (check.h) carries them to the probes,
// whose scenes carry them to the model and the tolerance.
#pragma once

#include "model/scene.h"
#include "spec/spec.h"

namespace fiatlux::check {

model::Conventions model_conventions(const spec::Conventions& conventions);

}  // namespace fiatlux::check
