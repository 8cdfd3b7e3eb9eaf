<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="fiatlux" tests="12" failures="0" errors="0" skipped="1" time="0">
  <testsuite name="fiatlux check shaders/reference/shader.vert shaders/reference/shader.frag" tests="12" failures="0" errors="0" skipped="1" time="0">
    <testcase classname="fiatlux.lint" name="lint" time="0"/>
    <testcase classname="fiatlux.terms" name="ambient" time="0"/>
    <testcase classname="fiatlux.terms" name="diffuse" time="0"/>
    <testcase classname="fiatlux.terms" name="specular" time="0"/>
    <testcase classname="fiatlux.terms" name="attenuation" time="0"/>
    <testcase classname="fiatlux.terms" name="spot" time="0"/>
    <testcase classname="fiatlux.terms" name="on_flags" time="0"/>
    <testcase classname="fiatlux.terms" name="normal_transform" time="0"/>
    <testcase classname="fiatlux.terms" name="sum" time="0"/>
    <testcase classname="fiatlux.terms" name="interpolation" time="0"/>
    <testcase classname="fiatlux.terms" name="elements" time="0"><skipped message="the spec has no array of lights"/></testcase>
    <testcase classname="fiatlux.terms" name="position" time="0"/>
  </testsuite>
</testsuites>
