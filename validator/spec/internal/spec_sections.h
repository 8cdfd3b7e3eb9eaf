// Readers of the spec's optional sections (spec_sections.cc), called by the loader.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "spec/spec.h"
#include "spec/internal/spec_reader.h"

namespace fiatlux::spec {

// Which members a light needs depends on the conventions (spec.cc, required_members): for an
// error about a missing or unknown member, the convention that decided it ("" if none did).
std::string convention_reason(const Conventions& conventions, const std::string& message);

Status load_conventions(const SpecReader& r, const nlohmann::json& j, const std::string& ptr,
                        Spec& spec);
// The keys a light's own "conventions" may set (none for a directional light), and the reader of
// that object: `light.conventions` becomes the spec's conventions with the light's overrides.
const std::vector<std::string>& light_convention_keys(LightKind kind);
Status load_light_conventions(const SpecReader& r, const nlohmann::json& j, const std::string& ptr,
                              const Spec& spec, Light& light);
Status load_tolerance(const SpecReader& r, const nlohmann::json& j, const std::string& ptr,
                      Spec& spec);
Status load_variants(const SpecReader& r, const nlohmann::json& j, const std::string& ptr,
                     Spec& spec);
Status load_host(const SpecReader& r, const nlohmann::json& j, const std::string& ptr, Spec& spec);
// The top-level "scoring", "partial", "partial_round_to" and "partial_rounding", when present.
Status load_scoring(const SpecReader& r, const nlohmann::json& root, Spec& spec);
// "set": {"phong": 1, "mode": 3, "tint": [1, 0.5, 0]}: fixed values of uniforms outside the model.
Status load_set(const SpecReader& r, const nlohmann::json& j, const std::string& ptr,
                std::vector<FixedUniform>& out);
Status load_points(const SpecReader& r, const nlohmann::json& j, const std::string& ptr,
                   Spec& spec);
// Two semantics bound to one name (spec_names.cc): each struct's members, the vertex inputs and
// every uniform name (transforms, structs, counts, the global ambient, "set") must be distinct;
// only a struct's colours may share one uniform, with one "times". The first clash, at its place.
Status unique_names(const Spec& spec);

}  // namespace fiatlux::spec
