#version 120
// A legacy (GLSL 1.20) vertex stage: the position, the normal and the matrices are OpenGL's
// fixed-function state; lighting happens in eye space.
varying vec3 eyePos;
varying vec3 eyeNormal;

void main()
{
    eyePos = vec3(gl_ModelViewMatrix * gl_Vertex);
    eyeNormal = mat3(gl_ModelViewMatrix) * gl_Normal;  // the modelview, not its normal matrix
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
