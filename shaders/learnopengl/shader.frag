#version 330 core
// Reference solution for specs/learnopengl.json: Phong with one directional light, four point
// lights attenuated by 1/(constant + linear d + quadratic d^2) (ambient included), and a spot
// light with a smooth edge between cutOff and outerCutOff (cosines), which also scales its ambient.
out vec4 FragColor;

struct Material {
  vec3 ambient;
  vec3 diffuse;
  vec3 specular;
  float shininess;
};

struct DirLight {
  vec3 direction;
  vec3 ambient;
  vec3 diffuse;
  vec3 specular;
};

struct PointLight {
  vec3 position;
  float constant;
  float linear;
  float quadratic;
  vec3 ambient;
  vec3 diffuse;
  vec3 specular;
};

struct SpotLight {
  vec3 position;
  vec3 direction;
  float cutOff;
  float outerCutOff;
  float constant;
  float linear;
  float quadratic;
  vec3 ambient;
  vec3 diffuse;
  vec3 specular;
};

#define NR_POINT_LIGHTS 4

in vec3 FragPos;
in vec3 Normal;

uniform vec3 viewPos;
uniform DirLight dirLight;
uniform PointLight pointLights[NR_POINT_LIGHTS];
uniform SpotLight spotLight;
uniform Material material;

vec3 shade(vec3 lightDir, vec3 normal, vec3 viewDir, vec3 la, vec3 ld, vec3 ls,
           out vec3 ambient) {
  float diff = max(dot(normal, lightDir), 0.0);
  vec3 reflectDir = reflect(-lightDir, normal);
  float spec = pow(max(dot(viewDir, reflectDir), 0.0), material.shininess);
  ambient = la * material.ambient;
  return ld * diff * material.diffuse + ls * spec * material.specular;
}

vec3 calcDirLight(DirLight light, vec3 normal, vec3 viewDir) {
  vec3 ambient;
  vec3 lit = shade(normalize(-light.direction), normal, viewDir, light.ambient, light.diffuse,
                   light.specular, ambient);
  return ambient + lit;
}

vec3 calcPointLight(PointLight light, vec3 normal, vec3 fragPos, vec3 viewDir) {
  vec3 lightDir = normalize(light.position - fragPos);
  float distance = length(light.position - fragPos);
  float attenuation =
      1.0 / (light.constant + light.linear * distance + light.quadratic * (distance * distance));
  vec3 ambient;
  vec3 lit = shade(lightDir, normal, viewDir, light.ambient, light.diffuse, light.specular, ambient);
  return (ambient + lit) * attenuation;
}

vec3 calcSpotLight(SpotLight light, vec3 normal, vec3 fragPos, vec3 viewDir) {
  vec3 lightDir = normalize(light.position - fragPos);
  float distance = length(light.position - fragPos);
  float attenuation =
      1.0 / (light.constant + light.linear * distance + light.quadratic * (distance * distance));
  float theta = dot(lightDir, normalize(-light.direction));
  float epsilon = light.cutOff - light.outerCutOff;
  float intensity = clamp((theta - light.outerCutOff) / epsilon, 0.0, 1.0);
  vec3 ambient;
  vec3 lit = shade(lightDir, normal, viewDir, light.ambient, light.diffuse, light.specular, ambient);
  return (ambient + lit) * attenuation * intensity;
}

void main() {
  vec3 norm = normalize(Normal);
  vec3 viewDir = normalize(viewPos - FragPos);
  vec3 result = calcDirLight(dirLight, norm, viewDir);
  for (int i = 0; i < NR_POINT_LIGHTS; i++)
    result += calcPointLight(pointLights[i], norm, FragPos, viewDir);
  result += calcSpotLight(spotLight, norm, FragPos, viewDir);
  FragColor = vec4(result, 1.0);
}
