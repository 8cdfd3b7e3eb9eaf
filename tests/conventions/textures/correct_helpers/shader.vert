#version 410 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexCoords;

uniform mat4 model, view, projection;

out VS_OUT {
    vec3 worldPos;
    vec3 worldNormal;
    vec2 uv;
} vs_out;

void main() {
    vec4 world = model * vec4(aPos, 1.0);
    vs_out.worldPos = world.xyz;
    vs_out.worldNormal = transpose(inverse(mat3(model))) * aNormal;
    vs_out.uv = aTexCoords;
    gl_Position = projection * view * world;
}
