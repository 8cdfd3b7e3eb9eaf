#version 330 core
// fiatlux-mutant: term=interpolation mistake=gouraud
in vec3 vertexColor;
out vec4 fragColor;

void main()
{
    fragColor = vec4(vertexColor, 1.0);
}
