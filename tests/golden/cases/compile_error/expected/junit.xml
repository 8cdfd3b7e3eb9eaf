<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="fiatlux" tests="12" failures="11" errors="0" skipped="1" time="0">
  <testsuite name="fiatlux check tests/golden/inputs/compile_error/shader.vert tests/golden/inputs/compile_error/shader.frag" tests="12" failures="11" errors="0" skipped="1" time="0">
    <testcase classname="fiatlux.lint" name="lint" time="0"><failure message="1 error" type="lint">tests/golden/inputs/compile_error/shader.frag:50:5: error:  syntax error, unexpected VEC3, expecting COMMA or SEMICOLON [compile-error]
  hint: fix this line; glslang (the GLSL reference compiler) rejects it
</failure></testcase>
    <testcase classname="fiatlux.terms" name="ambient" time="0"><failure message="Ambient: not rendered: the shaders do not compile or link" type="fail">k_a·L_a from every light, not attenuated and not cut by the spot cone
points: charged here (no named mistake explains it): 0 of 1 point
not rendered: the shaders do not compile or link
</failure></testcase>
    <testcase classname="fiatlux.terms" name="diffuse" time="0"><failure message="Diffuse: not rendered: the shaders do not compile or link" type="fail">k_d·L_d·max(0, n·l) under a directional light, n·l from -1 to 1
points: charged here (no named mistake explains it): 0 of 2 points
not rendered: the shaders do not compile or link
</failure></testcase>
    <testcase classname="fiatlux.terms" name="specular" time="0"><failure message="Specular: not rendered: the shaders do not compile or link" type="fail">k_s·L_s·max(0, r·v)^α with r = reflect(-l, n), for shininess 1 to 1000
points: charged here (no named mistake explains it): 0 of 2 points
not rendered: the shaders do not compile or link
</failure></testcase>
    <testcase classname="fiatlux.terms" name="attenuation" time="0"><failure message="Attenuation: not rendered: the shaders do not compile or link" type="fail">1/(c·d²) on a point light&#39;s diffuse and specular, d from 0.1 to 100
points: charged here (no named mistake explains it): 0 of 1 point
not rendered: the shaders do not compile or link
</failure></testcase>
    <testcase classname="fiatlux.terms" name="spot" time="0"><failure message="Spot cone: not rendered: the shaders do not compile or link" type="fail">in the cone when acos(ŝ·(-l)) ≤ cutoff, the cutoff given in radians, then scaled by (ŝ·(-l))^exponent
points: charged here (no named mistake explains it): 0 of 2 points
not rendered: the shaders do not compile or link
</failure></testcase>
    <testcase classname="fiatlux.terms" name="on_flags" time="0"><failure message="Light on flags: not rendered: the shaders do not compile or link" type="fail">a light whose &#39;on&#39; is false adds nothing, ambient included
points: charged here (no named mistake explains it): 0 of 1 point
not rendered: the shaders do not compile or link
</failure></testcase>
    <testcase classname="fiatlux.terms" name="normal_transform" time="0"><failure message="Normal transform: not rendered: the shaders do not compile or link" type="fail">normals mapped by the inverse transpose of the model matrix, then renormalised
points: charged here (no named mistake explains it): 0 of 1 point
not rendered: the shaders do not compile or link
</failure></testcase>
    <testcase classname="fiatlux.terms" name="sum" time="0"><failure message="Sum of the lights: not rendered: the shaders do not compile or link" type="fail">every light on at once: the lights&#39; terms add up
points: charged here (no named mistake explains it): 0 of 1 point
not rendered: the shaders do not compile or link
</failure></testcase>
    <testcase classname="fiatlux.terms" name="interpolation" time="0"><failure message="Per-pixel lighting: not rendered: the shaders do not compile or link" type="fail">lighting evaluated per pixel on real triangles, the interpolated normal renormalised
points: charged here (no named mistake explains it): 0 of 1 point
not rendered: the shaders do not compile or link
</failure></testcase>
    <testcase classname="fiatlux.terms" name="elements" time="0"><skipped message="the spec has no array of lights"/></testcase>
    <testcase classname="fiatlux.terms" name="position" time="0"><failure message="Vertex position: not rendered: the shaders do not compile or link" type="fail">gl_Position = projection·view·model·position: each sample lands on its own pixel
points: charged here (no named mistake explains it): 0 of 1 point
not rendered: the shaders do not compile or link
</failure></testcase>
  </testsuite>
</testsuites>
