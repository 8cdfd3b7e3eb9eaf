#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(std140) uniform Camera {
    mat4 view;
    mat4 projection;
    vec3 eye;
};
uniform mat4 uModel;
out vec3 vPos;
out vec3 vNormal;
void main() {
    vec4 world = uModel * vec4(aPos, 1.0);
    vPos = world.xyz;
    vNormal = mat3(uModel) * aNormal;
    gl_Position = projection * view * world;
}
