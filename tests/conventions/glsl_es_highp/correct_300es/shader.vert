#version 300 es
// A WebGL 2 student's vertex stage: GLSL ES 3.00, the normal by inverse(transpose).
// Passes the world-space position and normal to the fragment stage, which lights per pixel.
layout (location = 0) in vec3 position;
layout (location = 1) in vec3 normal;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

out vec3 fragPos;     // world space
out vec3 fragNormal;  // world space, not yet renormalised

void main()
{
    vec4 world = model * vec4(position, 1.0);
    fragPos = world.xyz;
    // Normals transform by the inverse transpose, so non-uniform scale keeps them perpendicular.
    fragNormal = mat3(transpose(inverse(model))) * normal;
    gl_Position = projection * view * world;
}
