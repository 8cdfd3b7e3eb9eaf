// Every rule a diagnostic can carry, as a constant: its stable id and the severity it is reported
// with. The seams that find things (frontend, lint, hostlint, harness) report through these, so a
// misspelt id does not compile and a rule's severity is written once. The catalogues give each its
// summary and description (lint/rule_catalog.cc for the shaders, hostlint/catalog.cc for the host
// code; docs/RULES.md for users).
#pragma once

#include "common/diagnostics.h"

namespace fiatlux::rules {

// The compiler and linker (glslang), remapped to the user's file by the front end.
inline constexpr RuleId kCompileError{"compile-error", Severity::Error};
inline constexpr RuleId kCompileWarning{"compile-warning", Severity::Warning};
inline constexpr RuleId kLinkError{"link-error", Severity::Error};

// The shader lint (lint/rule_*.cc).
inline constexpr RuleId kVersionMissing{"version-missing", Severity::Error};
inline constexpr RuleId kVersionNotAccepted{"version-not-accepted", Severity::Error};
// An error; a warning for a uniform the spec does not mark required.
inline constexpr RuleId kUniformMissing{"uniform-missing", Severity::Error};
inline constexpr RuleId kUniformMisspelled{"uniform-misspelled", Severity::Error};
inline constexpr RuleId kUniformType{"uniform-type", Severity::Error};
inline constexpr RuleId kUniformArraySize{"uniform-array-size", Severity::Error};
// A warning in the catalogue; an error for a uniform with no initialiser that is not a sampler.
inline constexpr RuleId kUniformUnknown{"uniform-unknown", Severity::Warning};
inline constexpr RuleId kUniformUnused{"uniform-unused", Severity::Warning};
inline constexpr RuleId kAttributeMissing{"attribute-missing", Severity::Error};
inline constexpr RuleId kAttributeType{"attribute-type", Severity::Error};
inline constexpr RuleId kAttributeLocation{"attribute-location", Severity::Error};
inline constexpr RuleId kAttributeLocationUnset{"attribute-location-unset", Severity::Warning};
inline constexpr RuleId kVaryingBool{"varying-bool", Severity::Error};
inline constexpr RuleId kVaryingNotFlat{"varying-not-flat", Severity::Error};
inline constexpr RuleId kVaryingMismatch{"varying-mismatch", Severity::Error};
inline constexpr RuleId kVaryingUnfed{"varying-unfed", Severity::Error};
inline constexpr RuleId kFragmentOutput{"fragment-output", Severity::Error};
inline constexpr RuleId kFragmentOutputExtra{"fragment-output-extra", Severity::Warning};
// A GLSL ES fragment shader at mediump computing a term the spec's "highp_terms" lists.
inline constexpr RuleId kHighpTermMediump{"highp-term-mediump", Severity::Warning};

// The host lint (hostlint/check*.cc).
// An error; a warning where the lookup's program is unknown and the name is like nothing declared.
inline constexpr RuleId kHostNameUndeclared{"host-name-undeclared", Severity::Error};
inline constexpr RuleId kHostNameInactive{"host-name-inactive", Severity::Warning};
inline constexpr RuleId kHostUniformNeverSet{"host-uniform-never-set", Severity::Warning};
inline constexpr RuleId kHostUniformType{"host-uniform-type", Severity::Error};
inline constexpr RuleId kHostNameUnresolved{"host-name-unresolved", Severity::Note};
inline constexpr RuleId kHostMacroBudget{"host-macro-budget", Severity::Warning};
inline constexpr RuleId kHostLookupPerFrame{"host-lookup-per-frame", Severity::Note};

// Outside the catalogues: messages passed on as their source words them, each at the severity
// the message itself says.
inline constexpr RuleId kLinkWarning{"link-warning", Severity::Warning};  // glslang's linker
inline constexpr RuleId kDriverCompileError{"driver-compile-error", Severity::Error};  // the GL
inline constexpr RuleId kDriverLinkError{"driver-link-error", Severity::Error};  // driver's own

}  // namespace fiatlux::rules
