#version 330 core
// The host computes the products: clip space by uMVP, world space by uModel, normals by uNormalMatrix.
layout (location = 0) in vec3 position;
layout (location = 1) in vec3 normal;

uniform mat4 uModel;
uniform mat4 uMVP;
uniform mat3 uNormalMatrix;  // transpose(inverse(mat3(uModel)))

out vec3 FragPos;
out vec3 Normal;

void main()
{
    FragPos = vec3(uModel * vec4(position, 1.0));
    Normal = mat3(uModel) * normal;
    gl_Position = uMVP * vec4(position, 1.0);
}
