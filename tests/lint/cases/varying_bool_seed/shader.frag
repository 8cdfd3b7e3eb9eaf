#version 330 core
in struct DirLight {
    bool on;
    vec3 dir;
} fragDirLight;
in vec3 fragNormal;

out vec4 color;

void main()
{
    vec3 c = vec3(0.0);
    if (fragDirLight.on)
    {
        // Do directional light calculation
        c = vec3(max(0.0, dot(normalize(fragNormal), normalize(-fragDirLight.dir))));
    }
    color = vec4(c, 1.0);
}
