#version 330 core
// fiatlux-correct: one light struct, its kind chosen by an int member, an if-else chain
struct Material { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; };
struct Light {
    int type;  // 0 directional, 1 point, 2 spot
    vec3 position;
    vec3 direction;
    float cosCutoff;
    float exponent;
    float attenuation;
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
};
uniform Material material;
uniform Light light;
uniform vec3 viewPos;
in vec3 FragPos;
in vec3 Normal;
out vec4 FragColor;

void main() {
    vec3 n = normalize(Normal);
    vec3 v = normalize(viewPos - FragPos);
    vec3 l;
    float factor = 1.0;
    if (light.type == 0) {
        l = normalize(-light.direction);
    } else {
        vec3 toLight = light.position - FragPos;
        float d = length(toLight);
        l = toLight / d;
        factor = 1.0 / (light.attenuation * d * d);
        if (light.type == 2) {
            float c = dot(normalize(light.direction), -l);
            factor *= c >= light.cosCutoff ? pow(c, light.exponent) : 0.0;
        }
    }
    vec3 r = reflect(-l, n);
    vec3 color = light.ambient * material.ambient
               + factor * (light.diffuse * material.diffuse * max(dot(n, l), 0.0)
                           + light.specular * material.specular * pow(max(dot(r, v), 0.0), material.shininess));
    FragColor = vec4(color, 1.0);
}
