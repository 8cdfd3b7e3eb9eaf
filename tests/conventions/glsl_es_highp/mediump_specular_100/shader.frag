#version 100
// fiatlux-mutant: term=specular mistake=mediump_precision
precision mediump float;

varying vec3 vPos;
varying vec3 vNormal;

struct Material { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; };
struct DirLight { bool on; vec3 dir; vec3 ambient; vec3 diffuse; vec3 specular; };
struct PointLight { bool on; vec3 pos; vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; };
struct SpotLight {
  bool on; vec3 pos; vec3 dir; float cutoff; float exponent;
  vec3 ambient; vec3 diffuse; vec3 specular; float attenuation;
};

uniform Material material;
uniform DirLight dirLight;
uniform PointLight pointLight;
uniform SpotLight spotLight;
uniform vec3 eye;

vec3 shade(vec3 N, vec3 L, vec3 V, vec3 Ld, vec3 Ls) {
  float lambert = max(dot(N, L), 0.0);
  vec3 R = reflect(-L, N);
  float phong = pow(max(dot(R, V), 0.0), material.shininess);
  return material.diffuse * Ld * lambert + material.specular * Ls * phong;
}

void main() {
  vec3 N = normalize(vNormal);
  vec3 V = normalize(eye - vPos);
  vec3 color = vec3(0.0);
  if (dirLight.on) {
    color += material.ambient * dirLight.ambient;
    color += shade(N, normalize(-dirLight.dir), V, dirLight.diffuse, dirLight.specular);
  }
  if (pointLight.on) {
    vec3 toLight = pointLight.pos - vPos;
    float dist = length(toLight);
    color += material.ambient * pointLight.ambient;
    color += shade(N, toLight / dist, V, pointLight.diffuse, pointLight.specular) /
             (pointLight.attenuation * dist * dist);
  }
  if (spotLight.on) {
    vec3 toLight = spotLight.pos - vPos;
    float dist = length(toLight);
    vec3 L = toLight / dist;
    color += material.ambient * spotLight.ambient;
    float cosTheta = dot(normalize(spotLight.dir), -L);
    if (acos(clamp(cosTheta, -1.0, 1.0)) <= spotLight.cutoff) {
      float falloff = pow(max(cosTheta, 0.0), spotLight.exponent);
      color += falloff * shade(N, L, V, spotLight.diffuse, spotLight.specular) /
               (spotLight.attenuation * dist * dist);
    }
  }
  gl_FragColor = vec4(color, 1.0);
}
