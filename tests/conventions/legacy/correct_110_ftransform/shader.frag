#version 110
// fiatlux-correct: GLSL 1.10 with ftransform(), one function per light type, lit in eye space
varying vec3 P;
varying vec3 N;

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

float phong(vec3 n, vec3 l, vec3 v)
{
    vec3 r = 2.0 * dot(n, l) * n - l;  // reflect(-l, n) by hand
    return pow(max(dot(r, v), 0.0), material.shininess);
}

vec3 directional(vec3 n, vec3 v)
{
    vec3 l = normalize(-dirLight.dir);
    return material.ambient * dirLight.ambient
         + material.diffuse * dirLight.diffuse * max(dot(n, l), 0.0)
         + material.specular * dirLight.specular * phong(n, l, v);
}

vec3 point(vec3 n, vec3 v)
{
    vec3 toLight = pointLight.pos - P;
    float dist2 = dot(toLight, toLight);
    vec3 l = toLight * inversesqrt(dist2);
    vec3 lit = material.diffuse * pointLight.diffuse * max(dot(n, l), 0.0)
             + material.specular * pointLight.specular * phong(n, l, v);
    return material.ambient * pointLight.ambient + lit / (pointLight.attenuation * dist2);
}

vec3 spot(vec3 n, vec3 v)
{
    vec3 toLight = spotLight.pos - P;
    float dist2 = dot(toLight, toLight);
    vec3 l = toLight * inversesqrt(dist2);
    vec3 color = material.ambient * spotLight.ambient;
    float c = dot(normalize(spotLight.dir), -l);
    if (acos(clamp(c, -1.0, 1.0)) > spotLight.cutoff) return color;
    vec3 lit = material.diffuse * spotLight.diffuse * max(dot(n, l), 0.0)
             + material.specular * spotLight.specular * phong(n, l, v);
    return color + pow(max(c, 0.0), spotLight.exponent) * lit / (spotLight.attenuation * dist2);
}

void main()
{
    vec3 n = normalize(N);
    vec3 v = normalize(-P);
    vec3 c = vec3(0.0);
    if (dirLight.on) c += directional(n, v);
    if (pointLight.on) c += point(n, v);
    if (spotLight.on) c += spot(n, v);
    gl_FragColor = vec4(c, 1.0);
}
