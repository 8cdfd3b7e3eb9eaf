// Readers of the spec's optional sections (spec_sections.cc), called by the loader.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "spec/spec.h"
#include "spec/spec_reader.h"

namespace fiatlux::spec {

Status load_conventions(const SpecReader& r, const nlohmann::json& j, const std::string& ptr,
                        Spec& spec);
Status load_tolerance(const SpecReader& r, const nlohmann::json& j, const std::string& ptr,
                      Spec& spec);
Status load_variants(const SpecReader& r, const nlohmann::json& j, const std::string& ptr,
                     Spec& spec);
Status load_host(const SpecReader& r, const nlohmann::json& j, const std::string& ptr, Spec& spec);
Status load_points(const SpecReader& r, const nlohmann::json& j, const std::string& ptr,
                   Spec& spec);

}  // namespace fiatlux::spec
