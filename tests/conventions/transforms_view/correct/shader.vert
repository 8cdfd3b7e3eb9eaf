#version 330 core
// Lit in view space: the host gives the modelview, the projection and the normal matrix.
layout (location = 0) in vec3 position;
layout (location = 1) in vec3 normal;

uniform mat4 modelView;
uniform mat4 projection;
uniform mat3 normalMatrix;  // transpose(inverse(mat3(modelView)))

out vec3 fragPos;     // view space
out vec3 fragNormal;  // view space, not yet renormalised

void main()
{
    vec4 eyeSpace = modelView * vec4(position, 1.0);
    fragPos = eyeSpace.xyz;
    fragNormal = normalMatrix * normal;
    gl_Position = projection * eyeSpace;
}
