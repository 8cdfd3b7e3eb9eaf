// The drafted spec written out in the bundled specs' order (spec_writer.cc), from what
// draft_spec (draft.cc) mapped: the uniforms regrouped, the lights and material it chose, the
// conventions it settled on. Missing, unmapped and guessed items go to the DraftResult's lists.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "draft/draft.h"
#include "draft/reflected.h"

namespace fiatlux::draft::detail {

struct Mapping {
  std::vector<Group>& groups;  // `used` is set on what the spec takes
  std::map<spec::LightKind, LightCandidate*>& chosen;
  Group* material;
  const MemberMap& material_map;
  const std::map<const Group*, std::string>& not_light_reason;
  const nlohmann::ordered_json& conv;
  const spec::Conventions& conventions;
  Group* global_ambient;
};

void write_spec(Mapping& mapped, const frontend::Reflection& reflection, const DraftOptions& options,
                DraftResult& out);

}  // namespace fiatlux::draft::detail
