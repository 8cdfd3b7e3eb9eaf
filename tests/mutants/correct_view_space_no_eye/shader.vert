#version 410 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

// Everything the fragment stage needs, in eye (view) space.
out VS_OUT {
    vec3 posEye;
    vec3 normalEye;
} vs_out;

void main()
{
    mat4 modelView = view * model;
    vec4 p = modelView * vec4(position, 1.0);
    vs_out.posEye = p.xyz;
    vs_out.normalEye = transpose(inverse(mat3(modelView))) * normal;
    gl_Position = projection * p;
}
