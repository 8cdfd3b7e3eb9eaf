#version 120
// A legacy (GLSL 1.20) vertex stage: the position, the normal and the matrices are OpenGL's
// fixed-function state; lighting happens in eye space.
varying vec3 eyePos;
varying vec3 eyeNormal;

void main()
{
    eyePos = vec3(gl_ModelViewMatrix * gl_Vertex);
    eyeNormal = gl_NormalMatrix * gl_Normal;
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
