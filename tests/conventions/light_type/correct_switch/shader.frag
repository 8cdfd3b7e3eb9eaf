#version 330 core
// fiatlux-correct: the kind chosen by a switch, one helper per kind
#define DIRECTIONAL 0
#define POINT 1
#define SPOT 2
struct Material { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; };
struct Light { int type; vec3 position; vec3 direction; float cosCutoff; float exponent;
               float attenuation; vec3 ambient; vec3 diffuse; vec3 specular; };
uniform Material material;
uniform Light light;
uniform vec3 viewPos;
in vec3 FragPos;
in vec3 Normal;
out vec4 FragColor;

vec3 shade(vec3 n, vec3 v, vec3 l) {
    vec3 r = 2.0 * dot(n, l) * n - l;
    return light.diffuse * material.diffuse * max(0.0, dot(n, l))
         + light.specular * material.specular * pow(max(0.0, dot(r, v)), material.shininess);
}

vec3 directional(vec3 n, vec3 v) { return shade(n, v, -normalize(light.direction)); }

vec3 point(vec3 n, vec3 v) {
    vec3 L = light.position - FragPos;
    float d2 = dot(L, L);
    return shade(n, v, normalize(L)) / (light.attenuation * d2);
}

vec3 spot(vec3 n, vec3 v) {
    vec3 l = normalize(light.position - FragPos);
    float c = dot(normalize(light.direction), -l);
    if (c < light.cosCutoff) return vec3(0.0);
    return pow(c, light.exponent) * point(n, v);
}

void main() {
    vec3 n = normalize(Normal);
    vec3 v = normalize(viewPos - FragPos);
    vec3 lit = vec3(0.0);
    switch (light.type) {
        case DIRECTIONAL: lit = directional(n, v); break;
        case POINT: lit = point(n, v); break;
        case SPOT: lit = spot(n, v); break;
    }
    FragColor = vec4(light.ambient * material.ambient + lit, 1.0);
}
