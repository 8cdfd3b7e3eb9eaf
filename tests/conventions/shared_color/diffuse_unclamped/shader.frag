#version 330 core
// fiatlux-mutant: term=diffuse mistake=diffuse_unclamped
in vec3 FragPos;
in vec3 Normal;
out vec4 FragColor;

struct Material {
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    float shininess;
};
struct Light {
    vec3 position;
    vec3 color;
    float attenuation;
};

uniform Material material;
uniform Light light;
uniform vec3 ambientLight;
uniform vec3 sunDirection;
uniform vec3 sunColor;
uniform float sunIntensity;
uniform vec3 cameraPos;

vec3 shade(vec3 n, vec3 l, vec3 v, vec3 radiance)
{
    float diff = dot(n, l);
    vec3 r = reflect(-l, n);
    float spec = pow(max(dot(r, v), 0.0), material.shininess);
    return radiance * (material.diffuse * diff + material.specular * spec);
}

void main()
{
    vec3 n = normalize(Normal);
    vec3 v = normalize(cameraPos - FragPos);
    vec3 result = material.ambient * ambientLight;
    result += shade(n, normalize(-sunDirection), v, sunIntensity * sunColor);
    vec3 toLight = light.position - FragPos;
    float dist = length(toLight);
    result += shade(n, toLight / dist, v, light.color) / (light.attenuation * dist * dist);
    FragColor = vec4(result, 1.0);
}
