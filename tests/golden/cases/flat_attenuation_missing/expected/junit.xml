<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="fiatlux" tests="12" failures="4" errors="0" skipped="3" time="0">
  <testsuite name="fiatlux check tests/conventions/flat/attenuation_missing/shader.vert tests/conventions/flat/attenuation_missing/shader.frag" tests="12" failures="4" errors="0" skipped="3" time="0">
    <testcase classname="fiatlux.lint" name="lint" time="0"><system-out>tests/conventions/flat/attenuation_missing/shader.frag:21:15: warning: &#39;lightAtten&#39; (the point light&#39;s attenuation) is declared but never reaches the output: glGetUniformLocation can return -1 for it and the host&#39;s glUniform call then does nothing [uniform-unused]
  hint: use it where the model needs it; a term that should use it is probably missing, or its result is overwritten
</system-out></testcase>
    <testcase classname="fiatlux.terms" name="ambient" time="0"/>
    <testcase classname="fiatlux.terms" name="diffuse" time="0"/>
    <testcase classname="fiatlux.terms" name="specular" time="0"/>
    <testcase classname="fiatlux.terms" name="attenuation" time="0"><failure message="Attenuation: 2038 of 2048 samples failed; max error 195 (mistake attenuation_missing)" type="attenuation_missing">1/(c·d²) on a point light&#39;s diffuse and specular, d from 0.1 to 100
points: mistake `attenuation_missing` charged here: 0 of 1 point
mistake attenuation_missing: your point light does not fall off with distance: the model&#39;s 1/(c d^2) is missing, to within 0.023 of the tolerance at every sample; your light falls off as d^0.00, the model says d^-2
hint: divide diffuse + specular by (lightAtten * d * d), d = length(lightPos - p) from the surface point p
2038 of 2048 samples failed; max error 195
worst sample: probe attenuation.c_1, at 70.86 units from the point light, straight above the surface: expected (0.02515, 0.03015, 0.01512), got (0.789, 0.7619, 0.6226), 7.211e+05 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="spot" time="0"><skipped message="the spec has no spot light"/></testcase>
    <testcase classname="fiatlux.terms" name="on_flags" time="0"><skipped message="the spec&#39;s lights have no `on` flags"/></testcase>
    <testcase classname="fiatlux.terms" name="normal_transform" time="0"><failure message="Normal transform: 561 of 1024 samples failed; max error 3.53 (mistake attenuation_missing)" type="attenuation_missing">normals mapped by the inverse transpose of the model matrix, then renormalised
points: fails because of `attenuation_missing`, charged under Attenuation: keeps its 1 point
mistake attenuation_missing: your point light does not fall off with distance: the model&#39;s 1/(c d^2) is missing, to within 0.02 of the tolerance at every sample
hint: divide diffuse + specular by (lightAtten * d * d), d = length(lightPos - p) from the surface point p
561 of 1024 samples failed; max error 3.53
worst sample: probe normal_transform.nonuniform_scale, under the directional light at 43° from the normal; at 5.142 units from the point light, at 16° from the normal: expected (0.3197, 0.3249, 0.194), got (2.35, 2.586, 1.301), 4.849e+05 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="sum" time="0"><failure message="Sum of the lights: 561 of 1024 samples failed; max error 3.53 (mistake attenuation_missing)" type="attenuation_missing">every light on at once: the lights&#39; terms add up
points: fails because of `attenuation_missing`, charged under Attenuation: keeps its 1 point
mistake attenuation_missing: your point light does not fall off with distance: the model&#39;s 1/(c d^2) is missing, to within 0.024 of the tolerance at every sample
hint: divide diffuse + specular by (lightAtten * d * d), d = length(lightPos - p) from the surface point p
561 of 1024 samples failed; max error 3.53
worst sample: probe sum.all_lights, under the directional light at 43° from the normal; at 5.142 units from the point light, at 16° from the normal: expected (0.3197, 0.3249, 0.194), got (2.35, 2.586, 1.301), 4.849e+05 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="interpolation" time="0"><failure message="Per-pixel lighting: 1808 of 3658 samples failed; max error 1.03 (mistake attenuation_missing)" type="attenuation_missing">lighting evaluated per pixel on real triangles, the interpolated normal renormalised
points: fails because of `attenuation_missing`, charged under Attenuation: keeps its 1 point
mistake attenuation_missing: your point light does not fall off with distance: the model&#39;s 1/(c d^2) is missing, to within 0.074 of the tolerance at every sample
hint: divide diffuse + specular by (lightAtten * d * d), d = length(lightPos - p) from the surface point p
1808 of 3658 samples failed; max error 1.03
worst sample: probe interpolation.plane, at 2.309 units from the point light, at 74° from the normal: expected (0.02939, 0.029, 0.01524), got (0.1026, 0.1222, 0.0596), 3.819e+04 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="elements" time="0"><skipped message="the spec has no array of lights"/></testcase>
    <testcase classname="fiatlux.terms" name="position" time="0"/>
  </testsuite>
</testsuites>
