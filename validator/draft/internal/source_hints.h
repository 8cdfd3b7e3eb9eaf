// Conventions that a fragment shader's text can reveal and its names cannot: whether the ambient
// term is multiplied by the attenuation or the spot factor, the directional light's sign, the
// cutoff's units, Phong or Blinn-Phong. A small tokenizer and expression parser over each
// statement (no preprocessor, no types): every answer is a guess, and "unknown" when the text
// shows nothing either way.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fiatlux::draft {

// The names the scan looks for, from the reflection mapping.
struct HintNames {
  std::vector<std::string> ambient;      // member/uniform names of ambient light colours
  std::vector<std::string> attenuation;  // attenuation member names: "attenuation", "constant", ...
  std::vector<std::string> cone;         // cutoff, outer cutoff, exponent member names
  std::vector<std::string> cutoff;       // the spot's cutoff (and outer cutoff) member names
  std::string directional;               // the directional light's instance name
  std::string direction;                 // its direction member's name
  std::vector<std::string> other_lights;  // the other lights' instance names
};

struct SourceHints {
  std::optional<bool> ambient_attenuated;   // an ambient colour multiplied by the attenuation
  std::optional<bool> ambient_cut_by_cone;  // ... by the spot factor, or inside the cone's if
  std::optional<bool> dir_toward_scene;     // the direction negated (l = -dir) or not
  std::optional<std::string> cutoff_units;  // "radians", "degrees", "cosine"
  std::optional<bool> blinn_phong;          // a half vector in a dot, or reflect()
  // What in the text said so, per answer: "directional_dir", "cutoff_units", "ambient_attenuated",
  // "ambient_cut_by_cone", "specular" → "line 66 negates the directional light's 'direction'".
  std::map<std::string, std::string> evidence;
};

SourceHints read_source_hints(const std::string& fragment_source, const HintNames& names);

}  // namespace fiatlux::draft
