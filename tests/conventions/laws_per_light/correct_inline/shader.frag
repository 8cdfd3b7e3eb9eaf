#version 330 core
// fiatlux-correct: per-light laws, everything inline in main
in vec3 FragPos;
in vec3 Normal;
out vec4 FragColor;

struct Material { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; };
struct DirLight { vec3 direction; vec3 ambient; vec3 diffuse; vec3 specular; };
struct PointLight {
  vec3 position; float constant; float linear; float quadratic;
  vec3 ambient; vec3 diffuse; vec3 specular;
};
struct SpotLight {
  vec3 position; vec3 direction; float cutOff; float outerCutOff;
  vec3 ambient; vec3 diffuse; vec3 specular;
};

uniform Material material;
uniform DirLight dirLight;
uniform PointLight pointLight;
uniform SpotLight spotLight;
uniform vec3 viewPos;

void main() {
  vec3 n = normalize(Normal);
  vec3 v = normalize(viewPos - FragPos);
  vec3 result = vec3(0.0);

  // directional
  vec3 l = normalize(-dirLight.direction);
  vec3 r = 2.0 * dot(n, l) * n - l;
  result += material.ambient * dirLight.ambient;
  result += material.diffuse * dirLight.diffuse * max(dot(n, l), 0.0);
  result += material.specular * dirLight.specular * pow(max(dot(r, v), 0.0), material.shininess);

  // point: 1 / (k_c + d (k_l + k_q d)), ambient included
  vec3 toPoint = pointLight.position - FragPos;
  float d = length(toPoint);
  l = toPoint / d;
  r = 2.0 * dot(n, l) * n - l;
  float att = 1.0 / (pointLight.constant + d * (pointLight.linear + pointLight.quadratic * d));
  vec3 p = material.ambient * pointLight.ambient;
  p += material.diffuse * pointLight.diffuse * max(dot(n, l), 0.0);
  p += material.specular * pointLight.specular * pow(max(dot(r, v), 0.0), material.shininess);
  result += att * p;

  // spot: no falloff with distance, a smooth edge between the two cosines
  l = normalize(spotLight.position - FragPos);
  r = 2.0 * dot(n, l) * n - l;
  float cosAngle = dot(normalize(spotLight.direction), -l);
  float edge = clamp((cosAngle - spotLight.outerCutOff) / (spotLight.cutOff - spotLight.outerCutOff),
                     0.0, 1.0);
  result += material.ambient * spotLight.ambient;
  result += edge * material.diffuse * spotLight.diffuse * max(dot(n, l), 0.0);
  result += edge * material.specular * spotLight.specular *
            pow(max(dot(r, v), 0.0), material.shininess);

  FragColor = vec4(result, 1.0);
}
