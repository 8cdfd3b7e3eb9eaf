#version 330 core
// fiatlux-correct: one generic light function selected by a type id, called in a loop over the three lights, contributions summed from an array
// Student E (software-engineering minded): one generic light function selected by a type id,
// called in a loop over the three lights, the contributions stored in an array and summed.
in vec3 FragPos;
in vec3 Normal;

out vec4 FragColor;

#define LIGHT_DIRECTIONAL 0
#define LIGHT_POINT       1
#define LIGHT_SPOT        2

struct Material { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; };
struct DirLight { bool on; vec3 dir; vec3 ambient; vec3 diffuse; vec3 specular; };
struct PointLight { bool on; vec3 pos; vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; };
struct SpotLight { bool on; vec3 pos; vec3 dir; float cutoff; float exponent;
                   vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; };

uniform Material material;
uniform DirLight dirLight;
uniform PointLight pointLight;
uniform SpotLight spotLight;
uniform vec3 eye;

// A light flattened into one shape, whatever its type.
struct GenericLight {
    int type;
    bool on;
    vec3 position;
    vec3 direction;
    float cutoff;
    float exponent;
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    float attenuation;
};

GenericLight fetchLight(int type)
{
    GenericLight g;
    g.type = type;
    g.position = vec3(0.0); g.direction = vec3(0.0);
    g.cutoff = 0.0; g.exponent = 0.0; g.attenuation = 1.0;
    if (type == LIGHT_DIRECTIONAL) {
        g.on = dirLight.on; g.direction = dirLight.dir;
        g.ambient = dirLight.ambient; g.diffuse = dirLight.diffuse; g.specular = dirLight.specular;
    } else if (type == LIGHT_POINT) {
        g.on = pointLight.on; g.position = pointLight.pos; g.attenuation = pointLight.attenuation;
        g.ambient = pointLight.ambient; g.diffuse = pointLight.diffuse; g.specular = pointLight.specular;
    } else {
        g.on = spotLight.on; g.position = spotLight.pos; g.direction = spotLight.dir;
        g.cutoff = spotLight.cutoff; g.exponent = spotLight.exponent; g.attenuation = spotLight.attenuation;
        g.ambient = spotLight.ambient; g.diffuse = spotLight.diffuse; g.specular = spotLight.specular;
    }
    return g;
}

vec3 computeLight(GenericLight g, vec3 p, vec3 n, vec3 v)
{
    if (!g.on)
        return vec3(0.0);

    vec3 ambient = material.ambient * g.ambient;
    vec3 l;
    float factor = 1.0;

    if (g.type == LIGHT_DIRECTIONAL) {
        l = normalize(-g.direction);
    } else {
        vec3 toLight = g.position - p;
        float d = length(toLight);
        l = toLight / d;
        factor = 1.0 / (g.attenuation * d * d);
        if (g.type == LIGHT_SPOT) {
            float c = dot(normalize(g.direction), -l);
            if (acos(clamp(c, -1.0, 1.0)) > g.cutoff)
                return ambient;
            factor *= pow(max(c, 0.0), g.exponent);
        }
    }

    vec3 r = reflect(-l, n);
    vec3 diffuse = material.diffuse * g.diffuse * max(dot(n, l), 0.0);
    vec3 specular = material.specular * g.specular * pow(max(dot(r, v), 0.0), material.shininess);
    return ambient + factor * (diffuse + specular);
}

void main()
{
    vec3 n = normalize(Normal);
    vec3 v = normalize(eye - FragPos);

    vec3 contrib[3];
    for (int i = 0; i < 3; ++i)
        contrib[i] = computeLight(fetchLight(i), FragPos, n, v);

    vec3 sum = vec3(0.0);
    for (int i = 0; i < 3; ++i)
        sum += contrib[i];
    FragColor = vec4(sum, 1.0);
}
