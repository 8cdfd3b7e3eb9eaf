#version 330 core
layout (location = 0) in vec3 position;
layout (location = 1) in vec3 normal;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform vec3 eye;
out vec3 P;
out vec3 N;
out vec3 V;   // already unit length: saves a normalize per pixel
void main()
{
    P = (model * vec4(position, 1.0)).xyz;
    N = mat3(transpose(inverse(model))) * normal;
    V = normalize(eye - P);
    gl_Position = projection * view * vec4(P, 1.0);
}
