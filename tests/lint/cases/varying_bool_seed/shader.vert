#version 330 core
// The CSE 167 discussion slides' directional-light example, as a student would copy it:
// the light struct is forwarded to the fragment stage as a varying.
layout (location = 0) in vec3 position;
layout (location = 1) in vec3 normal;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

uniform struct DirLight {
    bool on;
    vec3 dir;
} dirLight;

out DirLight fragDirLight;
out vec3 fragNormal;

void main()
{
    fragDirLight = dirLight;
    fragNormal = mat3(transpose(inverse(model))) * normal;
    gl_Position = projection * view * model * vec4(position, 1.0);
}
