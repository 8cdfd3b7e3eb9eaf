# GitLab CI template for fiatlux: lints a GLSL shader pair (and its host C++ code), then checks it
# term by term in Mesa's software GL and publishes a JUnit report (a test per term, plus lint) that
# GitLab shows in the merge request and the pipeline's Tests tab. Use (docs/INTEGRATIONS.md):
#   include:
#     - remote: https://raw.githubusercontent.com/OWNER/fiatlux/v0.1.0/integrations/gitlab/fiatlux-lint.gitlab-ci.yml
#   fiatlux:
#     variables: {FIATLUX_VERT: shaders/shader.vert, FIATLUX_FRAG: shaders/shader.frag}
# fiatlux must be on PATH (an image that has it) or FIATLUX_DEB must name its .deb (a path in the
# repository or an https URL), which is installed with apt on the Debian 12 image.
.fiatlux:
  image: debian:12
  variables:
    FIATLUX_VERT: shader.vert       # the vertex shader
    FIATLUX_FRAG: shader.frag       # the fragment shader
    FIATLUX_SPEC: ""                # the spec (JSON); empty: the bundled cse167.json
    FIATLUX_SCENE: ""               # a scene of the spec (a stage of the assignment); empty: all
    FIATLUX_HOST: ""                # C++ files or folders (space-separated) to lint too
    FIATLUX_QUALITY: quick          # fiatlux check --quality: quick, standard or thorough
    FIATLUX_DEB: ""                 # a fiatlux .deb (path or https URL) when the image lacks fiatlux
  before_script:
    - |
      if ! command -v fiatlux >/dev/null 2>&1; then
        if [ -z "$FIATLUX_DEB" ]; then echo "fiatlux is not installed and FIATLUX_DEB is empty" >&2; exit 2; fi
        deb="$FIATLUX_DEB"
        apt-get update -qq
        case "$deb" in
          https://*) apt-get install -y -qq --no-install-recommends ca-certificates curl
                     curl -fsSL --retry 3 -o /tmp/fiatlux.deb "$deb"; deb=/tmp/fiatlux.deb ;;
          /*) ;;
          *) deb="$PWD/$deb" ;;
        esac
        apt-get install -y -qq --no-install-recommends "$deb"
      fi
    - fiatlux --version
  script:
    - status=0
    - fiatlux lint "$FIATLUX_VERT" "$FIATLUX_FRAG" ${FIATLUX_SPEC:+--spec "$FIATLUX_SPEC"} ${FIATLUX_SCENE:+--scene "$FIATLUX_SCENE"} ${FIATLUX_HOST:+--host $FIATLUX_HOST} || status=$?
    - if [ "$status" -ge 2 ]; then exit "$status"; fi
    - fiatlux check "$FIATLUX_VERT" "$FIATLUX_FRAG" ${FIATLUX_SPEC:+--spec "$FIATLUX_SPEC"} ${FIATLUX_SCENE:+--scene "$FIATLUX_SCENE"} --quality "$FIATLUX_QUALITY" --junit fiatlux-junit.xml --html fiatlux-report.html || status=$?
    - exit "$status"
  artifacts:
    when: always
    paths:
      - fiatlux-junit.xml
      - fiatlux-report.html
    reports:
      junit: fiatlux-junit.xml

fiatlux:
  extends: .fiatlux
  stage: test
