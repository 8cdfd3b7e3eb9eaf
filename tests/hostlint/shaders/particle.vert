#version 330 core
// The particles' program of tests/hostlint/projects: a point sprite per particle.
layout (location = 0) in vec3 position;
uniform mat4 projection;
uniform float pointSize;
void main()
{
    gl_Position = projection * vec4(position, 1.0);
    gl_PointSize = pointSize;
}
