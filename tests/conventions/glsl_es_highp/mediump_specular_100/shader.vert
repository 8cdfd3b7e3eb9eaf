#version 100
// A WebGL 1 student's vertex stage: attributes and varyings, and the normal matrix from the host
// (GLSL ES 1.00 has no inverse()).
attribute vec3 position;
attribute vec3 normal;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform mat3 normalMatrix;

varying vec3 vPos;
varying vec3 vNormal;

void main() {
  vec4 world = model * vec4(position, 1.0);
  vPos = world.xyz;
  vNormal = normalMatrix * normal;
  gl_Position = projection * view * world;
}
