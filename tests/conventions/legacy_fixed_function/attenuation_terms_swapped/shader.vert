#version 110
// A GLSL 1.10 vertex stage: ftransform() for the position, the eye-space position and normal
// passed on for per-fragment lighting.
varying vec3 P;
varying vec3 N;

void main()
{
    P = vec3(gl_ModelViewMatrix * gl_Vertex);
    N = gl_NormalMatrix * gl_Normal;
    gl_Position = ftransform();
}
