#version 330 core
// Per-vertex ("Gouraud") lighting: the whole model evaluated in the vertex shader.
layout (location = 0) in vec3 position;
layout (location = 1) in vec3 normal;

uniform mat4 model, view, projection;
uniform vec3 eye;
uniform struct Material { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; } material;
uniform struct DirLight { bool on; vec3 dir; vec3 ambient; vec3 diffuse; vec3 specular; } dirLight;
uniform struct PointLight { bool on; vec3 pos; vec3 ambient; vec3 diffuse; vec3 specular;
                            float attenuation; } pointLight;
uniform struct SpotLight { bool on; vec3 pos; vec3 dir; float cutoff; float exponent;
                           vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; } spotLight;

out vec3 vertexColor;

vec3 shade(vec3 n, vec3 l, vec3 v, vec3 Ld, vec3 Ls)
{
    vec3 r = reflect(-l, n);
    return material.diffuse * Ld * max(dot(n, l), 0.0)
         + material.specular * Ls * pow(max(dot(r, v), 0.0), material.shininess);
}

void main()
{
    vec3 p = vec3(model * vec4(position, 1.0));
    vec3 n = normalize(mat3(transpose(inverse(model))) * normal);
    vec3 v = normalize(eye - p);
    vec3 c = vec3(0.0);
    if (dirLight.on) {
        c += material.ambient * dirLight.ambient;
        c += shade(n, normalize(-dirLight.dir), v, dirLight.diffuse, dirLight.specular);
    }
    if (pointLight.on) {
        float d = length(pointLight.pos - p);
        c += material.ambient * pointLight.ambient;
        c += shade(n, (pointLight.pos - p) / d, v, pointLight.diffuse, pointLight.specular)
             / (pointLight.attenuation * d * d);
    }
    if (spotLight.on) {
        float d = length(spotLight.pos - p);
        vec3 l = (spotLight.pos - p) / d;
        float c0 = dot(normalize(spotLight.dir), -l);
        c += material.ambient * spotLight.ambient;
        if (acos(clamp(c0, -1.0, 1.0)) <= spotLight.cutoff)
            c += pow(c0, spotLight.exponent) * shade(n, l, v, spotLight.diffuse, spotLight.specular)
                 / (spotLight.attenuation * d * d);
    }
    vertexColor = c;
    gl_Position = projection * view * vec4(p, 1.0);
}
