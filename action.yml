# GitHub Actions composite action: lints a GLSL shader pair (and its host C++ code) with fiatlux.
# Errors and warnings appear inline on the pull request (--format github); a SARIF file is written
# for code scanning (upload it with github/codeql-action/upload-sarif, or set upload-sarif: true).
# Usage (docs/INTEGRATIONS.md):
#   - uses: OWNER/fiatlux@v1
#     with: {vertex: shaders/shader.vert, fragment: shaders/shader.frag}
name: fiatlux lint
description: Lint a Phong-lighting GLSL shader pair against a fiatlux spec, with inline annotations and SARIF
author: fiatlux
branding:
  icon: sun
  color: yellow
inputs:
  vertex:
    description: The vertex shader
    required: true
  fragment:
    description: The fragment shader
    required: true
  spec:
    description: The light-model spec (JSON); empty for the bundled cse167.json
    required: false
    default: ''
  scene:
    description: A scene of the spec (a stage of the assignment); empty for the whole spec
    required: false
    default: ''
  host:
    description: C++ files or folders, separated by spaces, whose uniform lookups are checked too
    required: false
    default: ''
  sarif:
    description: Where to write the SARIF file
    required: false
    default: fiatlux.sarif
  upload-sarif:
    description: Upload the SARIF file to code scanning (needs permissions security-events write)
    required: false
    default: 'false'
  deb:
    description: A fiatlux .deb (a path or an https URL) to install when fiatlux is not on PATH; empty to build fiatlux from this action's source (Debian 12 package names)
    required: false
    default: ''
outputs:
  sarif:
    description: The SARIF file written
    value: ${{ steps.lint.outputs.sarif }}
  status:
    description: fiatlux lint's exit status (0 no errors, 1 errors, 2 bad input)
    value: ${{ steps.lint.outputs.status }}
runs:
  using: composite
  steps:
    - name: Install fiatlux
      shell: bash
      env:
        FIATLUX_DEB: ${{ inputs.deb }}
        FIATLUX_SOURCE: ${{ github.action_path }}
      run: '"$FIATLUX_SOURCE/integrations/github/install-fiatlux"'
    - name: fiatlux lint
      id: lint
      shell: bash
      env:
        FIATLUX_VERTEX: ${{ inputs.vertex }}
        FIATLUX_FRAGMENT: ${{ inputs.fragment }}
        FIATLUX_SPEC: ${{ inputs.spec }}
        FIATLUX_SCENE: ${{ inputs.scene }}
        FIATLUX_HOST: ${{ inputs.host }}
        FIATLUX_SARIF: ${{ inputs.sarif }}
      run: |
        args=("$FIATLUX_VERTEX" "$FIATLUX_FRAGMENT")
        if [[ -n $FIATLUX_SPEC ]]; then args+=(--spec "$FIATLUX_SPEC"); fi
        if [[ -n $FIATLUX_SCENE ]]; then args+=(--scene "$FIATLUX_SCENE"); fi
        read -r -a host <<<"$FIATLUX_HOST"
        if ((${#host[@]})); then args+=(--host "${host[@]}"); fi
        status=0
        fiatlux lint "${args[@]}" --format github || status=$?
        if ((status >= 2)); then
          echo "::error::fiatlux lint could not run (exit $status): see the message above"
          exit "$status"
        fi
        mkdir -p "$(dirname -- "$FIATLUX_SARIF")"
        fiatlux lint "${args[@]}" --format sarif >"$FIATLUX_SARIF" || true
        echo "sarif=$FIATLUX_SARIF" >>"$GITHUB_OUTPUT"
        echo "status=$status" >>"$GITHUB_OUTPUT"
    - name: Upload SARIF
      if: ${{ always() && inputs.upload-sarif == 'true' && steps.lint.outputs.sarif != '' }}
      uses: github/codeql-action/upload-sarif@v3
      with:
        sarif_file: ${{ steps.lint.outputs.sarif }}
        category: fiatlux
    - name: Verdict
      shell: bash
      env:
        FIATLUX_STATUS: ${{ steps.lint.outputs.status }}
      run: |
        if [[ $FIATLUX_STATUS == 0 ]]; then echo "fiatlux lint: no errors"; exit 0; fi
        echo "fiatlux lint: errors in the shaders or the host code (exit $FIATLUX_STATUS)"
        exit "${FIATLUX_STATUS:-1}"
