#version 330 core
uniform vec4 color;
uniform vec3 eyeTint;
uniform struct Material {
    vec4 tint;
} material;
out vec4 fragColor;
void main()
{
    fragColor = color * vec4(eyeTint, 1.0) * material.tint;
}
