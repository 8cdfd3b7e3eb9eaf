<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="fiatlux" tests="12" failures="5" errors="0" skipped="1" time="0">
  <testsuite name="fiatlux check tests/conventions/learnopengl/spot_edge_hard/shader.vert tests/conventions/learnopengl/spot_edge_hard/shader.frag" tests="12" failures="5" errors="0" skipped="1" time="0">
    <testcase classname="fiatlux.lint" name="lint" time="0"/>
    <testcase classname="fiatlux.terms" name="ambient" time="0"><failure message="Ambient: 230 of 1024 samples failed; max error 3.79e-05 (mistake spot_edge_hard)" type="spot_edge_hard">k_a·L_a from every light, attenuated like the diffuse and specular and cut by the spot cone
points: fails because of `spot_edge_hard`, charged under Spot cone: keeps its 1 point
mistake spot_edge_hard: your spot light stops sharply at the inner cutoff: the smooth falloff to the outer cutoff is missing, to within 0.0027 of the tolerance at every sample
hint: intensity = clamp((theta - spotLight.outerCutOff) / (spotLight.cutOff - spotLight.outerCutOff), 0.0, 1.0) with theta = dot(normalize(spotLight.direction), -l), then multiply by it
230 of 1024 samples failed; max error 3.79e-05
worst sample: probe ambient.far_and_outside, under the directional light behind the surface; at 28.77 units from the point light, at a grazing angle; and one more light: expected (0.02505, 0.01803, 0.008031), got (0.02501, 0.01801, 0.008012), 18.5 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="diffuse" time="0"/>
    <testcase classname="fiatlux.terms" name="specular" time="0"/>
    <testcase classname="fiatlux.terms" name="attenuation" time="0"/>
    <testcase classname="fiatlux.terms" name="spot" time="0"><failure message="Spot cone: 1086 of 6144 samples failed; max error 0.633 (mistake spot_edge_hard)" type="spot_edge_hard">a smooth cone: scaled by clamp((ŝ·(-l) - outer)/(inner - outer), 0, 1), 1 inside the inner cutoff and 0 beyond the outer one, the cutoffs given as cosines
points: mistake `spot_edge_hard` charged here: 0 of 2 points
mistake spot_edge_hard: your spot light stops sharply at the inner cutoff: the smooth falloff to the outer cutoff is missing, to within 0.021 of the tolerance at every sample; your cone ends at about 0.3024 rad, the probe&#39;s outer cutoff is 0.42 rad (sent as its cosine, 0.9131)
hint: intensity = clamp((theta - spotLight.outerCutOff) / (spotLight.cutOff - spotLight.outerCutOff), 0.0, 1.0) with theta = dot(normalize(spotLight.direction), -l), then multiply by it
1086 of 6144 samples failed; max error 0.633
worst sample: probe spot.behind_the_light, at 3.231 units from the spot light, 34.4° from its axis, at 23° from the normal: expected (0.07772, 0.08663, 0.05607), got (0, 0, 0), 94.79 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="on_flags" time="0"><skipped message="the spec&#39;s lights have no `on` flags"/></testcase>
    <testcase classname="fiatlux.terms" name="normal_transform" time="0"><failure message="Normal transform: 238 of 1024 samples failed; max error 0.188 (mistake spot_edge_hard)" type="spot_edge_hard">normals mapped by the inverse transpose of the model matrix, then renormalised
points: fails because of `spot_edge_hard`, charged under Spot cone: keeps its 1 point
mistake spot_edge_hard: your spot light stops sharply at the inner cutoff: the smooth falloff to the outer cutoff is missing, to within 0.017 of the tolerance at every sample
hint: intensity = clamp((theta - spotLight.outerCutOff) / (spotLight.cutOff - spotLight.outerCutOff), 0.0, 1.0) with theta = dot(normalize(spotLight.direction), -l), then multiply by it
238 of 1024 samples failed; max error 0.188
worst sample: probe normal_transform.nonuniform_scale, under the directional light at 60° from the normal; at 4.59 units from the point light, at 40° from the normal; and one more light: expected (0.304, 0.3259, 0.1793), got (0.2329, 0.2365, 0.1363), 38.89 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="sum" time="0"><failure message="Sum of the lights: 238 of 1024 samples failed; max error 0.188 (mistake spot_edge_hard)" type="spot_edge_hard">every light on at once: the lights&#39; terms add up
points: fails because of `spot_edge_hard`, charged under Spot cone: keeps its 1 point
mistake spot_edge_hard: your spot light stops sharply at the inner cutoff: the smooth falloff to the outer cutoff is missing, to within 0.02 of the tolerance at every sample
hint: intensity = clamp((theta - spotLight.outerCutOff) / (spotLight.cutOff - spotLight.outerCutOff), 0.0, 1.0) with theta = dot(normalize(spotLight.direction), -l), then multiply by it
238 of 1024 samples failed; max error 0.188
worst sample: probe sum.all_lights, under the directional light at 60° from the normal; at 4.59 units from the point light, at 40° from the normal; and one more light: expected (0.304, 0.3259, 0.1793), got (0.2329, 0.2365, 0.1363), 38.89 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="interpolation" time="0"/>
    <testcase classname="fiatlux.terms" name="elements" time="0"><failure message="Arrays of lights: 364 of 4096 samples failed; max error 0.248 (mistake spot_edge_hard)" type="spot_edge_hard">each element of an array of lights alone, then all of them at once
points: fails because of `spot_edge_hard`, charged under Spot cone: keeps its 1 point
mistake spot_edge_hard: your spot light stops sharply at the inner cutoff: the smooth falloff to the outer cutoff is missing, to within 0.014 of the tolerance at every sample
hint: intensity = clamp((theta - spotLight.outerCutOff) / (spotLight.cutOff - spotLight.outerCutOff), 0.0, 1.0) with theta = dot(normalize(spotLight.direction), -l), then multiply by it
364 of 4096 samples failed; max error 0.248
worst sample: probe elements.all, under the directional light at 19° from the normal; at 3.999 units from the point light, at 16° from the normal; and 4 more lights: expected (0.7156, 0.766, 0.4239), got (0.5202, 0.5184, 0.3056), 46.5 times the tolerance
</failure></testcase>
    <testcase classname="fiatlux.terms" name="position" time="0"/>
  </testsuite>
</testsuites>
