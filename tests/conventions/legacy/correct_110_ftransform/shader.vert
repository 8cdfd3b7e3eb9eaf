#version 110
// A GLSL 1.10 vertex stage as older tutorials write it: ftransform() for the position, the
// eye-space vectors passed on unnormalised.
varying vec3 P;
varying vec3 N;

void main()
{
    P = (gl_ModelViewMatrix * gl_Vertex).xyz;
    N = gl_NormalMatrix * gl_Normal;
    gl_Position = ftransform();
}
