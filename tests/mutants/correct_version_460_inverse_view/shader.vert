#version 460 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

layout(location = 0) out vec3 vWorldPos;
layout(location = 1) out vec3 vWorldNormal;

void main()
{
    vec4 w = model * vec4(position, 1.0);
    vWorldPos = w.xyz;
    vWorldNormal = mat3(transpose(inverse(model))) * normal;
    gl_Position = projection * view * w;
}
