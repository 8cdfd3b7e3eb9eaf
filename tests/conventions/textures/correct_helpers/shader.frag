#version 410 core
// fiatlux-correct: the maps sampled once into locals, r built by hand, the lights summed inline
struct Material { sampler2D diffuse; sampler2D specular; float shininess; };
struct DirLight { vec3 direction; vec3 ambient; vec3 diffuse; vec3 specular; };
struct PointLight { vec3 position; vec3 ambient; vec3 diffuse; vec3 specular;
                    float constant; float linear; float quadratic; };

uniform Material material;
uniform DirLight dirLight;
uniform PointLight pointLight;
uniform vec3 viewPos;
uniform sampler2DShadow shadowMap;
uniform sampler2D decal;

in VS_OUT {
    vec3 worldPos;
    vec3 worldNormal;
    vec2 uv;
} fs_in;

layout(location = 0) out vec4 outColor;

void main() {
    vec3 kd = texture(material.diffuse, fs_in.uv).rgb;
    vec3 ks = texture(material.specular, fs_in.uv).rgb;
    vec3 n = normalize(fs_in.worldNormal);
    vec3 v = normalize(viewPos - fs_in.worldPos);

    // sun
    vec3 l = -normalize(dirLight.direction);
    float ndl = max(dot(n, l), 0.0);
    vec3 r = 2.0 * dot(n, l) * n - l;
    vec3 color = dirLight.ambient * kd + dirLight.diffuse * kd * ndl
               + dirLight.specular * ks * pow(max(dot(r, v), 0.0), material.shininess);

    // lamp
    vec3 toLight = pointLight.position - fs_in.worldPos;
    float d = length(toLight);
    l = toLight / d;
    ndl = max(dot(n, l), 0.0);
    r = 2.0 * dot(n, l) * n - l;
    float att = 1.0 / (pointLight.constant + pointLight.linear * d + pointLight.quadratic * d * d);
    float shadow = texture(shadowMap, vec3(fs_in.uv, 0.25));
    color += pointLight.ambient * kd
           + shadow * att * (pointLight.diffuse * kd * ndl
                             + pointLight.specular * ks * pow(max(dot(r, v), 0.0), material.shininess));

    outColor = vec4(color, 1.0) * texture(decal, fs_in.uv);
}
