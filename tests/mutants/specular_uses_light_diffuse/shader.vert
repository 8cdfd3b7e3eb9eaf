#version 330 core
layout (location = 0) in vec3 position;
layout (location = 1) in vec3 normal;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
out VertexOut { vec3 pos; vec3 nrm; } vo;
void main()
{
    vo.pos = vec3(model * vec4(position, 1.0));
    vo.nrm = mat3(transpose(inverse(model))) * normal;
    gl_Position = projection * view * vec4(vo.pos, 1.0);
}
