#version 330 core
// Student B (taught "always light in eye space"): position and normal go out in view space.
layout (location = 0) in vec3 position;
layout (location = 1) in vec3 normal;

uniform mat4 model, view, projection;

out vec3 esPos;
out vec3 esNormal;

void main()
{
    mat4 mv = view * model;
    vec4 p = mv * vec4(position, 1.0);
    esPos = p.xyz;
    esNormal = mat3(transpose(inverse(mv))) * normal;
    gl_Position = projection * p;
}
