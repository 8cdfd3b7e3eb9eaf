<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="fiatlux" tests="12" failures="5" errors="0" skipped="1" time="0">
  <testsuite name="fiatlux check shaders/examples/student/shader.vert shaders/examples/student/shader.frag" tests="12" failures="5" errors="0" skipped="1" time="0">
    <testcase classname="fiatlux.lint" name="lint" time="0"/>
    <testcase classname="fiatlux.terms" name="ambient" time="0"/>
    <testcase classname="fiatlux.terms" name="diffuse" time="0"/>
    <testcase classname="fiatlux.terms" name="specular" time="0"/>
    <testcase classname="fiatlux.terms" name="attenuation" time="0"><failure message="Attenuation: 2048 of 2048 samples failed; max error 191 (mistake attenuation_linear)" type="attenuation_linear">1/(c·d²) on a point light&#39;s diffuse and specular, d from 0.1 to 100
points: mistake `attenuation_linear` charged here: 0 of 1 point
mistake attenuation_linear: your light falls off as 1/(c d), the model&#39;s as 1/(c d^2) (in the point light only), to within 0.018 of the tolerance at every sample; your light falls off as d^-1.00, the model says d^-2
hint: divide by (pointLight.attenuation * d * d), not (pointLight.attenuation * d)
2048 of 2048 samples failed; max error 191
worst sample: probe attenuation.c_0.25, at 7.034 units from the point light, at 31° from the normal: expected (0.05919, 0.06384, 0.03712), got (0.2655, 0.268, 0.1706), 1.141e+05 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="spot" time="0"/>
    <testcase classname="fiatlux.terms" name="on_flags" time="0"><failure message="Light on flags: 1104 of 3068 samples failed, 4 undecidable; max error 0.65 (mistake attenuation_linear)" type="attenuation_linear">a light whose &#39;on&#39; is false adds nothing, ambient included
points: fails because of `attenuation_linear`, charged under Attenuation: keeps its 1 point
mistake attenuation_linear: your light falls off as 1/(c d), the model&#39;s as 1/(c d^2) (in the point light only), to within 0.021 of the tolerance at every sample
hint: divide by (pointLight.attenuation * d * d), not (pointLight.attenuation * d)
1104 of 3068 samples failed, 4 undecidable; max error 0.65
worst sample: probe on_flags.directional_off, at 5.142 units from the point light, at 16° from the normal; at 5.038 units from the spot light, 24.1° from its axis, at 51° from the normal: expected (0.1098, 0.1084, 0.06252), got (0.4403, 0.4764, 0.2428), 1.263e+05 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="normal_transform" time="0"><failure message="Normal transform: 550 of 1022 samples failed, 2 undecidable; max error 0.65 (mistake attenuation_linear)" type="attenuation_linear">normals mapped by the inverse transpose of the model matrix, then renormalised
points: fails because of `attenuation_linear`, charged under Attenuation: keeps its 1 point
mistake attenuation_linear: your light falls off as 1/(c d), the model&#39;s as 1/(c d^2) (in the point light only), to within 0.015 of the tolerance at every sample
hint: divide by (pointLight.attenuation * d * d), not (pointLight.attenuation * d)
550 of 1022 samples failed, 2 undecidable; max error 0.65
worst sample: probe normal_transform.nonuniform_scale, under the directional light at 43° from the normal; at 5.142 units from the point light, at 16° from the normal; and one more light: expected (0.3372, 0.3324, 0.203), got (0.6677, 0.7005, 0.3833), 7.482e+04 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="sum" time="0"><failure message="Sum of the lights: 550 of 1022 samples failed, 2 undecidable; max error 0.65 (mistake attenuation_linear)" type="attenuation_linear">every light on at once: the lights&#39; terms add up
points: fails because of `attenuation_linear`, charged under Attenuation: keeps its 1 point
mistake attenuation_linear: your light falls off as 1/(c d), the model&#39;s as 1/(c d^2) (in the point light only), to within 0.019 of the tolerance at every sample
hint: divide by (pointLight.attenuation * d * d), not (pointLight.attenuation * d)
550 of 1022 samples failed, 2 undecidable; max error 0.65
worst sample: probe sum.all_lights, under the directional light at 43° from the normal; at 5.142 units from the point light, at 16° from the normal; and one more light: expected (0.3372, 0.3324, 0.203), got (0.6677, 0.7005, 0.3833), 7.482e+04 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="interpolation" time="0"><failure message="Per-pixel lighting: 1808 of 3658 samples failed; max error 0.618 (mistake attenuation_linear)" type="attenuation_linear">lighting evaluated per pixel on real triangles, the interpolated normal renormalised
points: fails because of `attenuation_linear`, charged under Attenuation: keeps its 1 point
mistake attenuation_linear: your light falls off as 1/(c d), the model&#39;s as 1/(c d^2) (in the point light only), to within 0.058 of the tolerance at every sample
hint: divide by (pointLight.attenuation * d * d), not (pointLight.attenuation * d)
1808 of 3658 samples failed; max error 0.618
worst sample: probe interpolation.plane, at 2.309 units from the point light, at 74° from the normal: expected (0.02939, 0.029, 0.01524), got (0.05151, 0.05715, 0.02864), 1.154e+04 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="elements" time="0"><skipped message="the spec has no array of lights"/></testcase>
    <testcase classname="fiatlux.terms" name="position" time="0"/>
  </testsuite>
</testsuites>
