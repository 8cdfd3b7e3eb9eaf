# pre-commit hooks (https://pre-commit.com) for fiatlux: lint every changed GLSL shader pair.
# Use from a project's .pre-commit-config.yaml (docs/INTEGRATIONS.md):
#   - repo: https://github.com/OWNER/fiatlux
#     rev: v0.1.0
#     hooks:
#       - id: fiatlux-lint
#         args: [--spec, specs/course.json]   # optional; --scene NAME, --host src/ too
# Needs fiatlux installed (on PATH, or FIATLUX=/path/to/fiatlux).
- id: fiatlux-lint
  name: fiatlux lint (GLSL shader pairs)
  description: Checks each changed vertex/fragment shader pair against a fiatlux spec (uniform names and types, the stage interface)
  entry: integrations/pre-commit/fiatlux-lint-pairs
  language: script
  files: \.(vert|frag)$
  require_serial: true
