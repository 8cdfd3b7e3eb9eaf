#version 330 core
// fiatlux-correct: per-light laws, structs and helper functions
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

// The point light falls off with distance.
struct PointLight {
  vec3 position;
  float constant;
  float linear;
  float quadratic;
  vec3 ambient;
  vec3 diffuse;
  vec3 specular;
};

// The spot light does not fall off: only its cone (cosines) limits it.
struct SpotLight {
  vec3 position;
  vec3 direction;
  float cutOff;
  float outerCutOff;
  vec3 ambient;
  vec3 diffuse;
  vec3 specular;
};

in vec3 FragPos;
in vec3 Normal;

uniform vec3 viewPos;
uniform DirLight dirLight;
uniform PointLight pointLight;
uniform SpotLight spotLight;
uniform Material material;

vec3 diffuseSpecular(vec3 L, vec3 N, vec3 V, vec3 ld, vec3 ls) {
  float diff = max(dot(N, L), 0.0);
  vec3 R = reflect(-L, N);
  float spec = pow(max(dot(V, R), 0.0), material.shininess);
  return ld * diff * material.diffuse + ls * spec * material.specular;
}

float falloff(PointLight light, float d) {
  return 1.0 / (light.constant + light.linear * d + light.quadratic * (d * d));
}

vec3 directional(DirLight light, vec3 N, vec3 V) {
  vec3 L = normalize(-light.direction);
  return light.ambient * material.ambient + diffuseSpecular(L, N, V, light.diffuse, light.specular);
}

vec3 point(PointLight light, vec3 N, vec3 V) {
  vec3 L = normalize(light.position - FragPos);
  float att = falloff(light, length(light.position - FragPos));
  vec3 ambient = light.ambient * material.ambient;
  return (ambient + diffuseSpecular(L, N, V, light.diffuse, light.specular)) * att;
}

vec3 spot(SpotLight light, vec3 N, vec3 V) {
  vec3 L = normalize(light.position - FragPos);
  float theta = dot(L, normalize(-light.direction));
  float intensity = clamp((theta - light.outerCutOff) / (light.cutOff - light.outerCutOff), 0.0, 1.0);
  vec3 ambient = light.ambient * material.ambient;
  return ambient + diffuseSpecular(L, N, V, light.diffuse, light.specular) * intensity;
}

void main() {
  vec3 N = normalize(Normal);
  vec3 V = normalize(viewPos - FragPos);
  vec3 color = directional(dirLight, N, V) + point(pointLight, N, V) + spot(spotLight, N, V);
  FragColor = vec4(color, 1.0);
}
