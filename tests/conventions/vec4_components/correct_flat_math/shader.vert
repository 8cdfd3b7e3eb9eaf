#version 330 core
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;

out vec4 vPosition;
out vec3 vNormal;

void main() {
    vPosition = uModel * vec4(inPosition, 1.0);
    vNormal = mat3(transpose(inverse(uModel))) * inNormal;
    gl_Position = uProjection * uView * vPosition;
}
