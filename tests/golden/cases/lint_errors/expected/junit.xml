<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="fiatlux" tests="12" failures="11" errors="0" skipped="1" time="0">
  <testsuite name="fiatlux check shaders/examples/seed-slides/shader.vert shaders/examples/seed-slides/shader.frag" tests="12" failures="11" errors="0" skipped="1" time="0">
    <testcase classname="fiatlux.lint" name="lint" time="0"><failure message="3 errors" type="lint">shaders/examples/seed-slides/shader.frag:1:1: warning: the spec provides uniform struct &#39;material&#39; (the material), which the shaders never declare [uniform-missing]
  hint: the host sets it as &#39;uniform struct { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; } material;&#39; with exactly these member names
shaders/examples/seed-slides/shader.frag:1:1: warning: the spec provides uniform struct &#39;pointLight&#39; (the point light), which the shaders never declare [uniform-missing]
  hint: the host sets it as &#39;uniform struct { bool on; vec3 pos; vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; } pointLight;&#39; with exactly these member names
shaders/examples/seed-slides/shader.frag:1:1: warning: the spec provides uniform struct &#39;spotLight&#39; (the spot light), which the shaders never declare [uniform-missing]
  hint: the host sets it as &#39;uniform struct { bool on; vec3 pos; vec3 dir; float cutoff; float exponent; vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; } spotLight;&#39; with exactly these member names
shaders/examples/seed-slides/shader.frag:1:1: warning: the spec provides uniform &#39;vec3 eye&#39; (the camera position), which the shaders never declare [uniform-missing]
  hint: fine if the shaders do not need it; if a term fails, this may be why: the host sets it by this exact name
shaders/examples/seed-slides/shader.frag:5:3: error: fragment input &#39;fragDirLight&#39; is a struct holding a bool: GLSL forbids bool, and structs containing bool, as vertex outputs and fragment inputs (GLSL 4.60 sections 4.3.4 and 4.3.6); glslang accepts it and Mesa&#39;s message (&#39;must be qualified with flat&#39;) misleads [varying-bool]
  hint: do not forward the light struct: declare the same &#39;uniform struct ... name;&#39; in the fragment shader instead; uniforms are visible to every stage
shaders/examples/seed-slides/shader.vert:14:3: warning: the spec provides uniform &#39;vec3 dirLight.ambient&#39; (the directional light&#39;s ambient), which the shaders never declare [uniform-missing]
  hint: fine if the shaders do not need it; if a term fails, this may be why: the host sets it by this exact name
shaders/examples/seed-slides/shader.vert:14:3: warning: the spec provides uniform &#39;vec3 dirLight.diffuse&#39; (the directional light&#39;s diffuse), which the shaders never declare [uniform-missing]
  hint: fine if the shaders do not need it; if a term fails, this may be why: the host sets it by this exact name
shaders/examples/seed-slides/shader.vert:14:3: warning: the spec provides uniform &#39;vec3 dirLight.specular&#39; (the directional light&#39;s specular), which the shaders never declare [uniform-missing]
  hint: fine if the shaders do not need it; if a term fails, this may be why: the host sets it by this exact name
shaders/examples/seed-slides/shader.vert:16:14: error: vertex output &#39;fragDirLight&#39; is a struct holding a bool: GLSL forbids bool, and structs containing bool, as vertex outputs and fragment inputs (GLSL 4.60 sections 4.3.4 and 4.3.6); glslang accepts it and Mesa&#39;s message (&#39;must be qualified with flat&#39;) misleads [varying-bool]
  hint: do not forward the light struct: declare the same &#39;uniform struct ... name;&#39; in the fragment shader instead; uniforms are visible to every stage
shaders/examples/seed-slides/shader.frag:2:1: error: if a fragment input is (or contains) an integer, then it must be qualified with &#39;flat&#39; [driver-compile-error]
  hint: the GL driver rejects this line
</failure></testcase>
    <testcase classname="fiatlux.terms" name="ambient" time="0"><failure message="Ambient: not rendered: the GL driver rejects the shaders" type="fail">k_a·L_a from every light, not attenuated and not cut by the spot cone
points: charged here (no named mistake explains it): 0 of 1 point
not rendered: the GL driver rejects the shaders
</failure></testcase>
    <testcase classname="fiatlux.terms" name="diffuse" time="0"><failure message="Diffuse: not rendered: the GL driver rejects the shaders" type="fail">k_d·L_d·max(0, n·l) under a directional light, n·l from -1 to 1
points: charged here (no named mistake explains it): 0 of 2 points
not rendered: the GL driver rejects the shaders
</failure></testcase>
    <testcase classname="fiatlux.terms" name="specular" time="0"><failure message="Specular: not rendered: the GL driver rejects the shaders" type="fail">k_s·L_s·max(0, r·v)^α with r = reflect(-l, n), for shininess 1 to 1000
points: charged here (no named mistake explains it): 0 of 2 points
not rendered: the GL driver rejects the shaders
</failure></testcase>
    <testcase classname="fiatlux.terms" name="attenuation" time="0"><failure message="Attenuation: not rendered: the GL driver rejects the shaders" type="fail">1/(c·d²) on a point light&#39;s diffuse and specular, d from 0.1 to 100
points: charged here (no named mistake explains it): 0 of 1 point
not rendered: the GL driver rejects the shaders
</failure></testcase>
    <testcase classname="fiatlux.terms" name="spot" time="0"><failure message="Spot cone: not rendered: the GL driver rejects the shaders" type="fail">in the cone when acos(ŝ·(-l)) ≤ cutoff, the cutoff given in radians, then scaled by (ŝ·(-l))^exponent
points: charged here (no named mistake explains it): 0 of 2 points
not rendered: the GL driver rejects the shaders
</failure></testcase>
    <testcase classname="fiatlux.terms" name="on_flags" time="0"><failure message="Light on flags: not rendered: the GL driver rejects the shaders" type="fail">a light whose &#39;on&#39; is false adds nothing, ambient included
points: charged here (no named mistake explains it): 0 of 1 point
not rendered: the GL driver rejects the shaders
</failure></testcase>
    <testcase classname="fiatlux.terms" name="normal_transform" time="0"><failure message="Normal transform: not rendered: the GL driver rejects the shaders" type="fail">normals mapped by the inverse transpose of the model matrix, then renormalised
points: charged here (no named mistake explains it): 0 of 1 point
not rendered: the GL driver rejects the shaders
</failure></testcase>
    <testcase classname="fiatlux.terms" name="sum" time="0"><failure message="Sum of the lights: not rendered: the GL driver rejects the shaders" type="fail">every light on at once: the lights&#39; terms add up
points: charged here (no named mistake explains it): 0 of 1 point
not rendered: the GL driver rejects the shaders
</failure></testcase>
    <testcase classname="fiatlux.terms" name="interpolation" time="0"><failure message="Per-pixel lighting: not rendered: the GL driver rejects the shaders" type="fail">lighting evaluated per pixel on real triangles, the interpolated normal renormalised
points: charged here (no named mistake explains it): 0 of 1 point
not rendered: the GL driver rejects the shaders
</failure></testcase>
    <testcase classname="fiatlux.terms" name="elements" time="0"><skipped message="the spec has no array of lights"/></testcase>
    <testcase classname="fiatlux.terms" name="position" time="0"><failure message="Vertex position: not rendered: the GL driver rejects the shaders" type="fail">gl_Position = projection·view·model·position: each sample lands on its own pixel
points: charged here (no named mistake explains it): 0 of 1 point
not rendered: the GL driver rejects the shaders
</failure></testcase>
  </testsuite>
</testsuites>
