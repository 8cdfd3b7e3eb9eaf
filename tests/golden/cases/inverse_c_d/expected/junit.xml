<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="fiatlux" tests="12" failures="6" errors="0" skipped="1" time="0">
  <testsuite name="fiatlux check tests/conventions/inverse_c_d/attenuation_squared/shader.vert tests/conventions/inverse_c_d/attenuation_squared/shader.frag" tests="12" failures="6" errors="0" skipped="1" time="0">
    <testcase classname="fiatlux.lint" name="lint" time="0"/>
    <testcase classname="fiatlux.terms" name="ambient" time="0"/>
    <testcase classname="fiatlux.terms" name="diffuse" time="0"/>
    <testcase classname="fiatlux.terms" name="specular" time="0"/>
    <testcase classname="fiatlux.terms" name="attenuation" time="0"><failure message="Attenuation: 2048 of 2048 samples failed; max error 191 (mistake attenuation_squared)" type="attenuation_squared">1/(c·d) on a point light&#39;s diffuse and specular, d from 0.1 to 100
points: mistake `attenuation_squared` charged here: 0 of 1 point
mistake attenuation_squared: your light falls off as 1/(c d^2), the model&#39;s as 1/(c d), to within 0.019 of the tolerance at every sample; your light falls off as d^-2.00, the model says d^-1
hint: divide by (pointLight.attenuation * d), not (pointLight.attenuation * d * d)
2048 of 2048 samples failed; max error 191
worst sample: probe attenuation.c_0.25, at 6.713 units from the point light, at 33° from the normal: expected (0.2712, 0.2737, 0.1742), got (0.06167, 0.0663, 0.03871), 3.863e+04 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="spot" time="0"><failure message="Spot cone: 2201 of 6021 samples failed, 123 undecidable; max error 3.2 (mistake attenuation_squared)" type="attenuation_squared">in the cone when acos(ŝ·(-l)) ≤ cutoff, the cutoff given in radians, then scaled by (ŝ·(-l))^exponent
points: fails because of `attenuation_squared`, charged under Attenuation: keeps its 2 points
mistake attenuation_squared: your light falls off as 1/(c d^2), the model&#39;s as 1/(c d), to within 0.021 of the tolerance at every sample
hint: divide by (pointLight.attenuation * d), not (pointLight.attenuation * d * d)
2201 of 6021 samples failed, 123 undecidable; max error 3.2
worst sample: probe spot.cutoff_0.3_exp_1, at 4.482 units from the spot light, 14° from its axis, at 30° from the normal: expected (1.894, 2.378, 1.07), got (0.4517, 0.5422, 0.2543), 2.443e+04 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="on_flags" time="0"><failure message="Light on flags: 1253 of 3068 samples failed, 4 undecidable; max error 1.21 (mistake attenuation_squared)" type="attenuation_squared">a light whose &#39;on&#39; is false adds nothing, ambient included
points: fails because of `attenuation_squared`, charged under Attenuation: keeps its 1 point
mistake attenuation_squared: your light falls off as 1/(c d^2), the model&#39;s as 1/(c d), to within 0.024 of the tolerance at every sample
hint: divide by (pointLight.attenuation * d), not (pointLight.attenuation * d * d)
1253 of 3068 samples failed, 4 undecidable; max error 1.21
worst sample: probe on_flags.directional_off, at 5.142 units from the point light, at 16° from the normal; at 5.038 units from the spot light, 24.1° from its axis, at 51° from the normal: expected (0.4403, 0.4764, 0.2428), got (0.1098, 0.1084, 0.06252), 4.213e+04 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="normal_transform" time="0"><failure message="Normal transform: 590 of 1022 samples failed, 2 undecidable; max error 1.21 (mistake attenuation_squared)" type="attenuation_squared">normals mapped by the inverse transpose of the model matrix, then renormalised
points: fails because of `attenuation_squared`, charged under Attenuation: keeps its 1 point
mistake attenuation_squared: your light falls off as 1/(c d^2), the model&#39;s as 1/(c d), to within 0.018 of the tolerance at every sample
hint: divide by (pointLight.attenuation * d), not (pointLight.attenuation * d * d)
590 of 1022 samples failed, 2 undecidable; max error 1.21
worst sample: probe normal_transform.nonuniform_scale, under the directional light at 43° from the normal; at 5.142 units from the point light, at 16° from the normal; and one more light: expected (0.6677, 0.7005, 0.3833), got (0.3372, 0.3324, 0.203), 3.344e+04 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="sum" time="0"><failure message="Sum of the lights: 590 of 1022 samples failed, 2 undecidable; max error 1.21 (mistake attenuation_squared)" type="attenuation_squared">every light on at once: the lights&#39; terms add up
points: fails because of `attenuation_squared`, charged under Attenuation: keeps its 1 point
mistake attenuation_squared: your light falls off as 1/(c d^2), the model&#39;s as 1/(c d), to within 0.023 of the tolerance at every sample
hint: divide by (pointLight.attenuation * d), not (pointLight.attenuation * d * d)
590 of 1022 samples failed, 2 undecidable; max error 1.21
worst sample: probe sum.all_lights, under the directional light at 43° from the normal; at 5.142 units from the point light, at 16° from the normal; and one more light: expected (0.6677, 0.7005, 0.3833), got (0.3372, 0.3324, 0.203), 3.344e+04 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="interpolation" time="0"><failure message="Per-pixel lighting: 1808 of 3658 samples failed; max error 0.619 (mistake attenuation_squared)" type="attenuation_squared">lighting evaluated per pixel on real triangles, the interpolated normal renormalised
points: fails because of `attenuation_squared`, charged under Attenuation: keeps its 1 point
mistake attenuation_squared: your light falls off as 1/(c d^2), the model&#39;s as 1/(c d), to within 0.074 of the tolerance at every sample
hint: divide by (pointLight.attenuation * d), not (pointLight.attenuation * d * d)
1808 of 3658 samples failed; max error 0.619
worst sample: probe interpolation.plane, at 2.309 units from the point light, at 74° from the normal: expected (0.05151, 0.05715, 0.02864), got (0.02939, 0.029, 0.01524), 7266 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="elements" time="0"><skipped message="the spec has no array of lights"/></testcase>
    <testcase classname="fiatlux.terms" name="position" time="0"/>
  </testsuite>
</testsuites>
