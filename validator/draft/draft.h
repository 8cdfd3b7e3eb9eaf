// `fiatlux spec init --from VERT FRAG`: drafts a spec from an instructor's reference solution.
// The reflection's uniforms and vertex inputs are mapped onto the model's semantics by name and
// type (synonym lists, no questions asked); whatever was chosen among several candidates, or
// could not be read from a name at all (most conventions), is a guess, and the draft says so.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/location.h"
#include "frontend/frontend.h"

namespace fiatlux::draft {

struct DraftOptions {
  std::string like;            // "", "cse167" or "learnopengl": whose conventions block to take
  std::string name = "draft";  // the spec's "name"
  std::string description;     // empty: a sentence naming the solution's files
  std::string vertex_file = "shader.vert";  // "files": a submission folder's file names
  std::string fragment_file = "shader.frag";
  // The fragment shader's text, read for conventions that names cannot tell (source_hints.h);
  // empty: the conventions are the defaults (or --like's), each a guess.
  std::string fragment_source;
  // The vertex shader's text, read for the legacy built-ins it uses (gl_Vertex, gl_Normal,
  // gl_ModelViewMatrix, ftransform()); empty: none.
  std::string vertex_source;
};

struct Note {
  std::string message;  // "eye is 'viewPos' (vec3), a synonym", "uniform fog.color (vec3) — ..."
  Location where;       // the declaration it is about, when there is one
};

struct DraftResult {
  // The spec, in the bundled specs' key order (ordered_json keeps insertion order).
  nlohmann::ordered_json spec;
  std::vector<Note> guesses;   // mappings and conventions chosen without certainty
  std::vector<Note> unmapped;  // declared uniforms (and inputs) the draft leaves out, and why
  std::vector<Note> missing;   // what a valid spec needs and the solution did not give
  bool complete() const { return missing.empty(); }
};

// Pure: the reflection of the solution in, the draft out. Never fails; what it could not map is
// in `unmapped`, what a spec cannot do without is in `missing` (the draft then does not load).
DraftResult draft_spec(const frontend::Reflection& reflection, const DraftOptions& options);

// How sure a guess is, from what it rests on: "checked" (the check settled it on the solution's
// output), "low" (a loose synonym, a default, a value the text does not show), "medium" (a
// listed synonym, the text's own reading).
const char* guess_confidence(const Note& guess);

// Marks every guessed entry of result.spec with a "$guess" key holding the guess's sentence
// (several, joined by "; "): the entry a guess concerns is the path its message opens with
// ("lights.point.diffuse is ...", "conventions.cutoff_units = ...", "set.mode = 3: ..."). Marks
// made before are replaced, so it may run again after more guesses. The loader ignores "$guess".
void mark_guesses(DraftResult& result);

// The spec as text in the bundled specs' style: an object of plain values (a member's name and
// type) and an array of plain values on one line, the rest indented by two.
std::string format_spec(const nlohmann::ordered_json& spec);

// "ka", "uKa", "u_ka", "Ka" → "ka"; "modelMatrix" → "model"; "aPos", "inPosition" → "pos",
// "position": the forms the synonym lists compare against (exposed for the tests).
std::string normalize_name(const std::string& name);

}  // namespace fiatlux::draft
