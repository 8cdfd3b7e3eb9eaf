<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="fiatlux" tests="12" failures="6" errors="0" skipped="1" time="0">
  <testsuite name="fiatlux check tests/conventions/learnopengl/ambient_not_attenuated/shader.vert tests/conventions/learnopengl/ambient_not_attenuated/shader.frag" tests="12" failures="6" errors="0" skipped="1" time="0">
    <testcase classname="fiatlux.lint" name="lint" time="0"/>
    <testcase classname="fiatlux.terms" name="ambient" time="0"><failure message="Ambient: 1024 of 1024 samples failed; max error 0.0125 (mistake ambient_not_attenuated)" type="ambient_not_attenuated">k_a·L_a from every light, attenuated like the diffuse and specular and cut by the spot cone
points: fails because of `ambient_not_attenuated`, charged under Attenuation: keeps its 1 point
mistake ambient_not_attenuated: your ambient term does not fall off with distance; the spec attenuates it with the diffuse and specular terms (in the point light only), to within 0.0013 of the tolerance at every sample
hint: multiply the light&#39;s ambient term by the attenuation too
1024 of 1024 samples failed; max error 0.0125
worst sample: probe ambient.far_and_outside, under the directional light at 44° from the normal; at 29.87 units from the point light, at 38° from the normal; and one more light: expected (0.02501, 0.01801, 0.008011), got (0.0375, 0.03, 0.018), 1.159e+04 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="diffuse" time="0"/>
    <testcase classname="fiatlux.terms" name="specular" time="0"/>
    <testcase classname="fiatlux.terms" name="attenuation" time="0"><failure message="Attenuation: 2047 of 2048 samples failed; max error 0.082 (mistake ambient_not_attenuated)" type="ambient_not_attenuated">1/(k_c + k_l·d + k_q·d²) on a point light&#39;s diffuse and specular and its ambient, d from 0.1 to 100
points: mistake `ambient_not_attenuated` charged here: 0 of 1 point
mistake ambient_not_attenuated: your ambient term does not fall off with distance; the spec attenuates it with the diffuse and specular terms (in the point light only), to within 0.013 of the tolerance at every sample
hint: multiply the light&#39;s ambient term by the attenuation too
2047 of 2048 samples failed; max error 0.082
worst sample: probe attenuation.c_1, at 99.99 units from the point light, at 34° from the normal: expected (4.325e-05, 4.333e-05, 2.785e-05), got (0.02504, 0.03004, 0.01503), 2.997e+04 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="spot" time="0"/>
    <testcase classname="fiatlux.terms" name="on_flags" time="0"><skipped message="the spec&#39;s lights have no `on` flags"/></testcase>
    <testcase classname="fiatlux.terms" name="normal_transform" time="0"><failure message="Normal transform: 1024 of 1024 samples failed; max error 0.0121 (mistake ambient_not_attenuated)" type="ambient_not_attenuated">normals mapped by the inverse transpose of the model matrix, then renormalised
points: fails because of `ambient_not_attenuated`, charged under Attenuation: keeps its 1 point
mistake ambient_not_attenuated: your ambient term does not fall off with distance; the spec attenuates it with the diffuse and specular terms (in the point light only), to within 0.016 of the tolerance at every sample
hint: multiply the light&#39;s ambient term by the attenuation too
1024 of 1024 samples failed; max error 0.0121
worst sample: probe normal_transform.nonuniform_scale, under the directional light behind the surface; at 5.409 units from the point light, behind the surface; and one more light: expected (0.02539, 0.01837, 0.00831), got (0.0375, 0.03, 0.018), 4748 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="sum" time="0"><failure message="Sum of the lights: 1024 of 1024 samples failed; max error 0.0121 (mistake ambient_not_attenuated)" type="ambient_not_attenuated">every light on at once: the lights&#39; terms add up
points: fails because of `ambient_not_attenuated`, charged under Attenuation: keeps its 1 point
mistake ambient_not_attenuated: your ambient term does not fall off with distance; the spec attenuates it with the diffuse and specular terms (in the point light only), to within 0.02 of the tolerance at every sample
hint: multiply the light&#39;s ambient term by the attenuation too
1024 of 1024 samples failed; max error 0.0121
worst sample: probe sum.all_lights, under the directional light behind the surface; at 5.409 units from the point light, behind the surface; and one more light: expected (0.02539, 0.01837, 0.00831), got (0.0375, 0.03, 0.018), 4748 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="interpolation" time="0"><failure message="Per-pixel lighting: 1788 of 3658 samples failed; max error 0.0106 (mistake ambient_not_attenuated)" type="ambient_not_attenuated">lighting evaluated per pixel on real triangles, the interpolated normal renormalised
points: fails because of `ambient_not_attenuated`, charged under Attenuation: keeps its 1 point
mistake ambient_not_attenuated: your ambient term does not fall off with distance; the spec attenuates it with the diffuse and specular terms (in the point light only), to within 0.058 of the tolerance at every sample
hint: multiply the light&#39;s ambient term by the attenuation too
1788 of 3658 samples failed; max error 0.0106
worst sample: probe interpolation.plane, at 2.309 units from the point light, at 74° from the normal: expected (0.01523, 0.01813, 0.008846), got (0.02587, 0.02452, 0.0131), 5619 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="elements" time="0"><failure message="Arrays of lights: 4096 of 4096 samples failed; max error 0.0632 (mistake ambient_not_attenuated)" type="ambient_not_attenuated">each element of an array of lights alone, then all of them at once
points: fails because of `ambient_not_attenuated`, charged under Attenuation: keeps its 1 point
mistake ambient_not_attenuated: your ambient term does not fall off with distance; the spec attenuates it with the diffuse and specular terms (in the point light only), to within 0.015 of the tolerance at every sample
hint: multiply the light&#39;s ambient term by the attenuation too
4096 of 4096 samples failed; max error 0.0632
worst sample: probe elements.all, under the directional light behind the surface; at 4.802 units from the point light, behind the surface; and 4 more lights: expected (0.02688, 0.0198, 0.009502), got (0.09, 0.0804, 0.06), 2.125e+04 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="position" time="0"/>
  </testsuite>
</testsuites>
