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
struct DirLight {
    bool on;
    vec3 dir;
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
};
struct PointLight {
    bool on;
    vec3 pos;
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    float attenuation;
};
struct SpotLight {
    bool on;
    vec3 pos;
    vec3 dir;
    float cutoff;
    float exponent;
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    float attenuation;
};

uniform Material material;
uniform DirLight dirLight;
uniform PointLight pointLight;
uniform SpotLight spotLight;
uniform vec3 eye;
uniform int mode;          // 0 normals, 1 flat, 2 diffuse only, 3 Phong
uniform bool useLighting;
uniform vec3 tint;

vec3 calcDirLight(DirLight light, vec3 normal, vec3 viewDir)
{
    vec3 lightDir = normalize(-light.dir);
    float diff = dot(normal, lightDir);
    vec3 reflectDir = reflect(-lightDir, normal);
    float spec = pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
    vec3 ambient = light.ambient * material.ambient;
    vec3 diffuse = light.diffuse * diff * material.diffuse;
    vec3 specular = light.specular * spec * material.specular;
    return ambient + diffuse + specular;
}

vec3 calcPointLight(PointLight light, vec3 normal, vec3 fragPos, vec3 viewDir)
{
    vec3 lightDir = normalize(light.pos - fragPos);
    float diff = max(dot(normal, lightDir), 0.0);
    vec3 reflectDir = reflect(-lightDir, normal);
    float spec = pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
    float distance = length(light.pos - fragPos);
    float atten = 1.0 / (light.attenuation * distance * distance);
    vec3 ambient = light.ambient * material.ambient;
    vec3 diffuse = light.diffuse * diff * material.diffuse;
    vec3 specular = light.specular * spec * material.specular;
    return ambient + atten * (diffuse + specular);
}

vec3 calcSpotLight(SpotLight light, vec3 normal, vec3 fragPos, vec3 viewDir)
{
    vec3 lightDir = normalize(light.pos - fragPos);
    vec3 ambient = light.ambient * material.ambient;
    float theta = dot(normalize(light.dir), -lightDir);
    if (acos(theta) > light.cutoff)
        return ambient;
    float diff = max(dot(normal, lightDir), 0.0);
    vec3 reflectDir = reflect(-lightDir, normal);
    float spec = pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
    float distance = length(light.pos - fragPos);
    float intensity = pow(theta, light.exponent) / (light.attenuation * distance * distance);
    vec3 diffuse = light.diffuse * diff * material.diffuse;
    vec3 specular = light.specular * spec * material.specular;
    return ambient + intensity * (diffuse + specular);
}

void main()
{
    vec3 norm = normalize(Normal);
    if (!useLighting) {
        FragColor = vec4(material.diffuse, 1.0);
        return;
    }
    if (mode == 0) {
        FragColor = vec4(norm * 0.5 + 0.5, 1.0);
        return;
    }
    vec3 viewDir = normalize(eye - FragPos);
    vec3 result = vec3(0.0);
    if (dirLight.on)
        result += calcDirLight(dirLight, norm, viewDir);
    if (pointLight.on)
        result += calcPointLight(pointLight, norm, FragPos, viewDir);
    if (spotLight.on)
        result += calcSpotLight(spotLight, norm, FragPos, viewDir);
    FragColor = vec4(tint * (mode == 3 ? result : material.diffuse), 1.0);
}
