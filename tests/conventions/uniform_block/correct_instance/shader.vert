#version 410 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(std140) uniform Camera {
    mat4 view;
    mat4 projection;
    vec3 eye;
} camera;
uniform mat4 uModel;
out vec3 vPos;
out vec3 vNormal;
void main() {
    vPos = (uModel * vec4(aPos, 1.0)).xyz;
    vNormal = transpose(inverse(mat3(uModel))) * aNormal;
    gl_Position = camera.projection * camera.view * vec4(vPos, 1.0);
}
