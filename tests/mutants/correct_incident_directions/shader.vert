#version 330 core
layout (location = 0) in vec3 position;
layout (location = 1) in vec3 normal;
uniform mat4 projection;
uniform mat4 view;
uniform mat4 model;
out vec3 pos_w;
out vec3 nrm_w;
void main()
{
    mat4 invT = transpose(inverse(model));
    pos_w = (model * vec4(position, 1.0)).xyz;
    nrm_w = (invT * vec4(normal, 0.0)).xyz;
    gl_Position = projection * view * vec4(pos_w, 1.0);
}
